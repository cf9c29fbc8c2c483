/*
 * test_seakeeping.c — what the sea does to a vessel (shipsim/seakeeping.h, wind.h), on the
 * 100 m test vessel of test_support.c, through the session as the server runs it:
 *   - heave follows long waves (amplitude -> a) and ignores short ones (-> 0);
 *   - head seas raise and following seas lower the encounter frequency of the reported
 *     motion as the Doppler formula says;
 *   - a calm-water roll decay has the analytic natural period 2 pi sqrt(M44 / (Delta GM))
 *     within 2 %, for the hull model and for the nonlinear roll model of a `roll:` block;
 *   - the steady heel in a beam wind balances the heeling moment
 *     rho_a V^2 A_L C_Y (H_w + H_yd) / 2 against the restoring moment within 5 %;
 *   - the mean drift force points down-wave, a vessel left alone drifts down-wave, and
 *     Newman's slowly varying drift keeps the mean;
 *   - Blendermann's wind loads have the signs and symmetry of the wind;
 *   - the same scenario and seed give bit-identical motion; another seed, another motion.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "shipsim/session.h"
#include "shipsim/wind.h"
#include "test_assert.h"
#include "test_support.h"

#define G SHIPSIM_GRAVITY

/* A scenario of the test vessel alone (no actuators), at rest at the origin, heading north. */
static void scenario_at_rest(test_scenario *s)
{
  test_scenario_init(s);
  test_vessel_init(&s->vessel, false);
  s->vessels[0].config = &s->vessel.config;
  s->vessels[0].initial = (shipsim_initial_state){0};
  s->scenario.environment = (shipsim_environment_config){0};
}

static shipsim_sea_system_config regular(double height, double period, double from_deg)
{
  shipsim_sea_system_config sea;
  memset(&sea, 0, sizeof sea);
  sea.spectrum = SHIPSIM_SPECTRUM_REGULAR;
  sea.hs = height;
  sea.tp = period;
  sea.direction_deg = from_deg;
  return sea;
}

static shipsim_session *start(const test_scenario *s)
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_session *session = shipsim_session_create(&s->scenario, &diag);
  if (session == NULL)
    fail_msg("session refused: %s: %s", diag.field, diag.message);
  return session;
}

static void step(shipsim_session *session, long ticks)
{
  for (long i = 0; i < ticks; i++) {
    assert_int_equal(shipsim_session_step(session), SHIPSIM_OK);
    test_drain_events(session);
  }
}

static shipsim_vessel_motion motion_of(const shipsim_session *session)
{
  shipsim_vessel_motion m;
  shipsim_session_vessel_motion(session, 0, &m);
  return m;
}

/* ---- heave in long and short waves ---------------------------------------------------- */

static double heave_amplitude_in(double period, double from_deg)
{
  test_scenario s;
  scenario_at_rest(&s);
  s.scenario.environment.sea_count = 1;
  s.scenario.environment.sea[0] = regular(1.0, period, from_deg);
  shipsim_session *session = start(&s);
  double largest = 0.0;
  const long ticks = lround(3.0 * period * 50.0);
  for (long i = 0; i < ticks; i++) {
    step(session, 1);
    largest = fmax(largest, fabs(motion_of(session).wave.eta[2]));
  }
  shipsim_session_destroy(&session);
  return largest;
}

static void test_heave_long_and_short_waves(void **state)
{
  (void)state;
  /* L = 100 m. Long: lambda = 12 L (T = 27.7 s); short: lambda = L / 5 (T = 3.6 s). */
  const double long_period = sqrt(2.0 * SHIPSIM_PI * 1200.0 / G);
  const double short_period = sqrt(2.0 * SHIPSIM_PI * 20.0 / G);
  const double head_long = heave_amplitude_in(long_period, 0.0);
  const double beam_long = heave_amplitude_in(long_period, 90.0);
  const double head_short = heave_amplitude_in(short_period, 0.0);
  const double beam_short = heave_amplitude_in(short_period, 90.0);
  print_message("      heave / a: head long %.3f, beam long %.3f, head short %.4f, beam "
                "short %.4f\n", head_long / 0.5, beam_long / 0.5, head_short / 0.5,
                beam_short / 0.5);
  assert_near(head_long, 0.5, 0.03 * 0.5);   /* amplitude 0.5 m */
  assert_near(beam_long, 0.5, 0.03 * 0.5);
  assert_true(head_short < 0.05 * 0.5);
  assert_true(beam_short < 0.1 * 0.5);
  /* And the transfer function approaches 1 and 0 monotonically at the two ends. */
  test_vessel tv;
  test_vessel_init(&tv, false);
  double mass[36];
  shipsim_rigid_body_mass(&tv.config.particulars, mass);
  for (int i = 0; i < 6; i++)
    mass[7 * i] += tv.fossen.added_mass[i][i];
  shipsim_diagnostic diag;
  shipsim_seakeeping *sk = shipsim_seakeeping_create(&tv.config, mass, &diag);
  double previous = 0.0;
  for (double ratio = 5.0; ratio <= 100.0; ratio *= 1.5) {   /* lambda / L */
    const double k = 2.0 * SHIPSIM_PI / (ratio * 100.0), w = sqrt(G * k);
    shipsim_wave_response r;
    shipsim_seakeeping_response(sk, w, k, SHIPSIM_PI, w, &r);
    const double h = hypot(r.re[2], r.im[2]);
    assert_true(h >= previous && h <= 1.0 + 1e-6);
    previous = h;
  }
  assert_true(previous > 0.99);
  shipsim_seakeeping_destroy(&sk);
}

/* ---- encounter frequency of a moving ship --------------------------------------------- */

/* Zero up-crossings of x over the record: the mean frequency, rad/s. */
static double crossing_frequency(const double *x, long n, double dt)
{
  long first = -1, last = -1, count = 0;
  for (long i = 1; i < n; i++) {
    if (x[i - 1] < 0.0 && x[i] >= 0.0) {
      if (first < 0)
        first = i;
      else
        count++;
      last = i;
    }
  }
  assert_true(count >= 5);
  return 2.0 * SHIPSIM_PI * (double)count / ((double)(last - first) * dt);
}

static double encounter_in(double from_deg, double speed)
{
  test_scenario s;
  scenario_at_rest(&s);
  s.vessels[0].initial.speed = speed;
  s.scenario.environment.sea_count = 1;
  s.scenario.environment.sea[0] = regular(0.5, 8.0, from_deg);
  shipsim_session *session = start(&s);
  /* Hold the speed with the calm-water resistance as a constant thrust. */
  const double d1 = s.vessel.fossen.linear_damping[0][0], d2 = s.vessel.fossen.quadratic_damping[0];
  const double thrust[6] = {d1 * speed + d2 * speed * speed, 0, 0, 0, 0, 0};
  shipsim_vessel_set_external_force((shipsim_vessel *)shipsim_session_vessel(session, 0), thrust);
  const long n = 300 * 50;
  double *heave = malloc((size_t)n * sizeof *heave);
  assert_non_null(heave);
  for (long i = 0; i < n; i++) {
    step(session, 1);
    heave[i] = motion_of(session).wave.eta[2];
  }
  const double w = crossing_frequency(heave, n, 0.02);
  assert_near(motion_of(session).low_frequency.nu[0], speed, 0.02 * speed + 0.01);
  free(heave);
  shipsim_session_destroy(&session);
  return w;
}

static void test_encounter_frequency_doppler(void **state)
{
  (void)state;
  const double w = 2.0 * SHIPSIM_PI / 8.0, k = w * w / G, u = 6.0;
  const double at_rest = encounter_in(0.0, 0.0);
  const double head = encounter_in(0.0, u);          /* waves from ahead (north) */
  const double following = encounter_in(180.0, u);   /* from astern */
  const double bow = encounter_in(45.0, u);          /* 45 deg off the starboard bow */
  print_message("      omega %.4f: at rest %.4f, head %.4f (Doppler %.4f), following %.4f "
                "(%.4f), 45 deg %.4f (%.4f)\n", w, at_rest, head, w + k * u, following, w - k * u,
                bow, w + k * u * cos(45.0 * SHIPSIM_DEG));
  assert_near(at_rest, w, 0.01 * w);
  assert_near(head, w + k * u, 0.01 * (w + k * u));
  assert_near(following, w - k * u, 0.01 * (w - k * u));
  assert_near(bow, w + k * u * cos(45.0 * SHIPSIM_DEG), 0.01 * w);
  assert_true(head > at_rest && following < at_rest);
}

/* ---- roll decay ----------------------------------------------------------------------- */

static double roll_period(test_scenario *s, double roll0_deg, double *analytic)
{
  shipsim_session *session = start(s);
  shipsim_vessel *v = (shipsim_vessel *)shipsim_session_vessel(session, 0);
  const double eta[6] = {0, 0, 0, roll0_deg * SHIPSIM_DEG, 0, 0};
  assert_int_equal(shipsim_vessel_set_state(v, 0.0, eta, NULL, NULL), SHIPSIM_OK);
  double mass[36];
  shipsim_vessel_mass_matrix(v, mass);
  const shipsim_particulars *p = &s->vessel.config.particulars;
  *analytic = 2.0 * SHIPSIM_PI * sqrt(mass[6 * 3 + 3] / (p->mass * G * p->gm_transverse));
  const long n = lround(8.0 * *analytic * 50.0);
  double *roll = malloc((size_t)n * sizeof *roll);
  assert_non_null(roll);
  for (long i = 0; i < n; i++) {
    assert_int_equal(shipsim_vessel_step(v, 0.02, NULL), SHIPSIM_OK);
    shipsim_vessel_state st;
    shipsim_vessel_get_state(v, &st);
    roll[i] = st.eta[3];
  }
  const double period = 2.0 * SHIPSIM_PI / crossing_frequency(roll, n, 0.02);
  free(roll);
  shipsim_session_destroy(&session);
  return period;
}

static void test_roll_decay_period(void **state)
{
  (void)state;
  test_scenario s;
  scenario_at_rest(&s);
  double analytic;
  const double hull = roll_period(&s, 5.0, &analytic);
  print_message("      hull model: T_phi %.3f s, analytic %.3f s\n", hull, analytic);
  assert_near(hull, analytic, 0.02 * analytic);

  /* The separated nonlinear roll model: cubic damping and a GZ with phi^3 and phi^5. */
  const double delta_gm = s.vessel.config.particulars.mass * G * s.vessel.config.particulars.gm_transverse;
  s.vessel.roll = (shipsim_roll_config){.cubic_damping = 5.0e7,
                                        .restoring_cubic = 0.9 * delta_gm,
                                        .restoring_quintic = -0.6 * delta_gm};
  s.vessel.config.roll = &s.vessel.roll;
  const double nonlinear = roll_period(&s, 3.0, &analytic);
  print_message("      roll block: T_phi %.3f s, analytic %.3f s\n", nonlinear, analytic);
  assert_near(nonlinear, analytic, 0.02 * analytic);
  /* At 30 deg (undamped) the stiffer GZ shortens the period: the phi^3 term is felt. */
  s.vessel.roll.cubic_damping = 0.0;
  const double large = roll_period(&s, 30.0, &analytic);
  print_message("      roll block at 30 deg: T_phi %.3f s\n", large);
  assert_true(large < 0.97 * analytic);
}

/* ---- steady heel in a beam wind ------------------------------------------------------- */

static void test_steady_heel_in_beam_wind(void **state)
{
  (void)state;
  test_scenario s;
  scenario_at_rest(&s);
  test_vessel *tv = &s.vessel;
  tv->wind = (shipsim_wind_config){.type = SHIPSIM_WIND_OFFSHORE_SUPPLY, .frontal_area = 250.0,
                                   .lateral_area = 900.0, .lateral_centroid = {0.0, 6.0},
                                   .length_overall = 105.0};
  tv->config.wind = &tv->wind;
  /* Lateral resistance linear and acting at H_yd = T/2 below the waterline. */
  const double h_yd = 0.5 * tv->config.particulars.draught;
  tv->fossen.linear_damping[1][1] = 3.0e6;
  tv->fossen.quadratic_damping[1] = 0.0;
  tv->fossen.linear_damping[3][1] = -h_yd * tv->fossen.linear_damping[1][1];
  tv->fossen.linear_damping[3][3] = 5.0e7;   /* 20 % of critical: the heel settles */
  const double wind = 25.0;
  s.scenario.environment.wind_speed = wind;
  s.scenario.environment.wind_direction_deg = 270.0;   /* from the west: on the port beam */
  shipsim_session *session = start(&s);
  step(session, 600 * 50);
  const shipsim_vessel_motion m = motion_of(session);
  const double drift = m.low_frequency.nu[1];
  const double heel = m.low_frequency.eta[3];
  assert_true(drift > 0.0 && heel > 0.0);   /* blown to starboard, heeling to starboard */
  assert_near(m.low_frequency.nu_dot[3], 0.0, 1e-6);
  /* The reference's heeling moment at the relative wind the drifting ship feels. */
  double c[4];
  shipsim_wind_coefficients(&tv->wind, 90.0 * SHIPSIM_DEG, c);
  const double v_rw = wind - drift;
  const double h_w = 1.2 * tv->wind.lateral_centroid[1];   /* kappa s_H, OSV kappa 1.2 */
  const double moment = 0.5 * SHIPSIM_AIR_DENSITY * v_rw * v_rw * tv->wind.lateral_area * c[1] *
                        (h_w + h_yd);
  const double delta_gm = tv->config.particulars.mass * G * tv->config.particulars.gm_transverse;
  const double expected = 0.5 * asin(2.0 * moment / delta_gm);   /* Delta GM sin cos = M */
  print_message("      beam wind %.0f m/s: heel %.3f deg, expected %.3f deg (M %.3g N m)\n", wind,
                heel / SHIPSIM_DEG, expected / SHIPSIM_DEG, moment);
  assert_near(heel, expected, 0.05 * expected);
  shipsim_session_destroy(&session);
}

/* ---- drift ---------------------------------------------------------------------------- */

static void test_mean_drift_points_down_wave(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  double mass[36];
  shipsim_rigid_body_mass(&tv.config.particulars, mass);
  shipsim_diagnostic diag;
  shipsim_seakeeping *sk = shipsim_seakeeping_create(&tv.config, mass, &diag);
  for (double period = 4.0; period <= 14.0; period += 2.0) {
    const double w = 2.0 * SHIPSIM_PI / period, k = w * w / G;
    for (int deg = -180; deg < 180; deg += 5) {
      const double chi = deg * SHIPSIM_DEG;
      shipsim_wave_response r;
      shipsim_seakeeping_response(sk, w, k, chi, w, &r);
      const double along = r.drift[0] * cos(chi) + r.drift[1] * sin(chi);
      const double magnitude = hypot(r.drift[0], r.drift[1]);
      assert_true(along > 0.0);
      assert_true(along >= 0.3 * magnitude);   /* mostly down-wave, never across it */
      if (deg == -180 || deg == 0)
        assert_near(r.drift[1], 0.0, 1e-6 * magnitude);
      if (deg == -90 || deg == 90)
        assert_near(r.drift[0], 0.0, 1e-6 * magnitude);
    }
  }
  shipsim_seakeeping_destroy(&sk);

  /* A vessel left alone drifts down-wave (head seas from north: south; from east: west). */
  static const double from[2] = {0.0, 90.0};
  for (int i = 0; i < 2; i++) {
    test_scenario s;
    scenario_at_rest(&s);
    s.scenario.environment.sea_count = 1;
    s.scenario.environment.sea[0] = regular(2.0, 6.0, from[i]);
    shipsim_session *session = start(&s);
    step(session, 300 * 50);
    const shipsim_vessel_motion m = motion_of(session);
    const double down_wave_n = -cos(from[i] * SHIPSIM_DEG);
    const double down_wave_e = -sin(from[i] * SHIPSIM_DEG);
    const double along = m.low_frequency.eta[0] * down_wave_n + m.low_frequency.eta[1] * down_wave_e;
    const double across = -m.low_frequency.eta[0] * down_wave_e + m.low_frequency.eta[1] * down_wave_n;
    print_message("      waves from %03.0f: drifted %.2f m down-wave, %.2f m across\n", from[i],
                  along, across);
    assert_true(along > 1.0);
    assert_true(fabs(across) < 0.1 * along);
    shipsim_session_destroy(&session);
  }
}

static void test_slowly_varying_drift_keeps_the_mean(void **state)
{
  (void)state;
  shipsim_environment_config c = {.sea_count = 1};
  c.sea[0] = (shipsim_sea_system_config){.spectrum = SHIPSIM_SPECTRUM_JONSWAP, .hs = 3.0,
                                         .tp = 7.0, .direction_deg = 90.0};
  shipsim_diagnostic diag;
  shipsim_environment *env = shipsim_environment_create(&c, 8, &diag);
  test_vessel tv;
  test_vessel_init(&tv, false);
  double mass[36];
  shipsim_rigid_body_mass(&tv.config.particulars, mass);
  shipsim_seakeeping *sk = shipsim_seakeeping_create(&tv.config, mass, &diag);
  /* The mean of Newman's approximation: sum a^2 T over the components. */
  const unsigned n = shipsim_environment_wave_count(env);
  const shipsim_wave_component *w = shipsim_environment_wave_components(env);
  double mean = 0.0;
  for (unsigned i = 0; i < n; i++) {
    shipsim_wave_response r;
    shipsim_seakeeping_response(sk, w[i].omega, w[i].wavenumber, w[i].direction, w[i].omega, &r);
    mean += w[i].amplitude * w[i].amplitude * r.drift[1];
  }
  shipsim_vessel_state st;
  memset(&st, 0, sizeof st);
  double sum = 0.0, sum2 = 0.0;
  const int samples = 3 * 3600;
  for (int i = 0; i < samples; i++) {
    shipsim_wave_motion motion;
    shipsim_environment_loads loads;
    shipsim_environment_sample sample;
    shipsim_environment_sample_at(env, (double)i, &sample);
    assert_int_equal(shipsim_seakeeping_update(sk, env, &sample, (double)i, &st, &motion, &loads),
                     SHIPSIM_OK);
    sum += loads.drift[1];
    sum2 += loads.drift[1] * loads.drift[1];
  }
  const double measured = sum / samples, sigma = sqrt(sum2 / samples - measured * measured);
  print_message("      beam sea drift: mean %.4g N (sum a^2 T %.4g N), slowly varying sigma %.3g N\n",
                measured, mean, sigma);
  assert_true(mean < 0.0);                  /* waves from the east push west: to port */
  assert_near(measured, mean, 0.05 * fabs(mean));
  assert_true(sigma > 0.3 * fabs(mean));    /* it varies: wave groups */
  shipsim_seakeeping_destroy(&sk);
  shipsim_environment_destroy(&env);
}

/* ---- wind load signs ------------------------------------------------------------------ */

static void test_wind_load_signs(void **state)
{
  (void)state;
  const shipsim_wind_config w = {.type = SHIPSIM_WIND_CONTAINER_SHIP, .frontal_area = 500.0,
                                 .lateral_area = 2500.0, .lateral_centroid = {5.0, 12.0},
                                 .length_overall = 180.0};
  const double eta[6] = {0, 0, 0, 0, 0, 0}, nu[6] = {0};
  double ahead[6], port[6], starboard[6], bow[6], bow_mirror[6];
  shipsim_wind_load(&w, 20.0, 0.0, eta, nu, ahead);           /* from north, heading north */
  shipsim_wind_load(&w, 20.0, 270.0 * SHIPSIM_DEG, eta, nu, port);
  shipsim_wind_load(&w, 20.0, 90.0 * SHIPSIM_DEG, eta, nu, starboard);
  shipsim_wind_load(&w, 20.0, 315.0 * SHIPSIM_DEG, eta, nu, bow);     /* port bow */
  shipsim_wind_load(&w, 20.0, 45.0 * SHIPSIM_DEG, eta, nu, bow_mirror);
  assert_true(ahead[0] < 0.0);
  assert_near(ahead[1], 0.0, 1e-6);
  assert_true(port[1] > 0.0 && port[3] > 0.0);                /* pushed and heeled to starboard */
  assert_near(starboard[1], -port[1], 1e-6 * port[1]);
  assert_near(starboard[3], -port[3], 1e-6 * port[3]);
  assert_true(bow[5] > 0.0);                                  /* bow blown off to starboard */
  assert_near(bow_mirror[5], -bow[5], 1e-6 * fabs(bow[5]));
  assert_near(bow_mirror[0], bow[0], 1e-6 * fabs(bow[0]));
  /* Moving into still air is a head wind of the ship's speed. */
  const double moving[6] = {10.0, 0, 0, 0, 0, 0};
  double own[6];
  shipsim_wind_load(&w, 0.0, 0.0, eta, moving, own);
  double same[6];
  shipsim_wind_load(&w, 10.0, 0.0, eta, nu, same);
  assert_near(own[0], same[0], 1e-9 * fabs(same[0]));
  /* C_Y at the beam is CD_t (container ship 0.90). */
  double c[4];
  shipsim_wind_coefficients(&w, 90.0 * SHIPSIM_DEG, c);
  assert_near(c[1], 0.90, 1e-12);
}

/* ---- determinism ---------------------------------------------------------------------- */

static void lively_scenario(test_scenario *s, uint64_t seed)
{
  test_scenario_init(s);   /* the vessel with its engine and rudder, 5 m/s */
  s->scenario.seed = seed;
  shipsim_environment_config *e = &s->scenario.environment;
  e->wind_speed = 14.0;
  e->wind_direction_deg = 250.0;
  e->gust_spectrum = SHIPSIM_GUST_NORSOK;
  e->current_speed_variation = 0.1;
  e->current_direction_variation_deg = 5.0;
  e->sea_count = 2;
  e->sea[0] = (shipsim_sea_system_config){.spectrum = SHIPSIM_SPECTRUM_JONSWAP, .hs = 3.0,
                                          .tp = 8.0, .direction_deg = 260.0, .spreading_s = 8.0};
  e->sea[1] = (shipsim_sea_system_config){.spectrum = SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ, .hs = 1.5,
                                          .tp = 13.0, .direction_deg = 200.0};
  s->vessel.wind = (shipsim_wind_config){.type = SHIPSIM_WIND_CARGO_LOADED, .frontal_area = 200,
                                         .lateral_area = 700, .lateral_centroid = {-5, 6},
                                         .length_overall = 104};
  s->vessel.config.wind = &s->vessel.wind;
  s->vessels[0].initial.rudder_deg = 10.0;   /* turning: the heading-dependent caches refresh */
}

static void run_lively(uint64_t seed, shipsim_vessel_motion *out)
{
  test_scenario s;
  lively_scenario(&s, seed);
  shipsim_session *session = start(&s);
  step(session, 2000);
  *out = motion_of(session);
  shipsim_session_destroy(&session);
}

static void test_same_seed_same_motion(void **state)
{
  (void)state;
  shipsim_vessel_motion a, b, c;
  run_lively(7, &a);
  run_lively(7, &b);
  run_lively(8, &c);
  assert_memory_equal(&a, &b, sizeof a);
  assert_true(memcmp(a.eta, c.eta, sizeof a.eta) != 0);
  assert_true(a.wave.eta[2] != c.wave.eta[2]);
  /* The total is the low-frequency state plus the wave-frequency motion. */
  const double cpsi = cos(a.low_frequency.eta[5]), spsi = sin(a.low_frequency.eta[5]);
  assert_near(a.eta[0], a.low_frequency.eta[0] + cpsi * a.wave.eta[0] - spsi * a.wave.eta[1], 1e-9);
  assert_near(a.eta[3], a.low_frequency.eta[3] + a.wave.eta[3], 1e-12);
  assert_near(a.nu_dot[2], a.low_frequency.nu_dot[2] + a.wave.nu_dot[2], 1e-12);
  assert_true(fabs(a.wave.eta[2]) > 0.0 && fabs(a.wave.elevation) > 0.0);
  assert_true(fabs(a.loads.wind[1]) > 0.0 && fabs(a.loads.drift[0]) > 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_heave_long_and_short_waves),
    cmocka_unit_test(test_encounter_frequency_doppler),
    cmocka_unit_test(test_roll_decay_period),
    cmocka_unit_test(test_steady_heel_in_beam_wind),
    cmocka_unit_test(test_mean_drift_points_down_wave),
    cmocka_unit_test(test_slowly_varying_drift_keeps_the_mean),
    cmocka_unit_test(test_wind_load_signs),
    cmocka_unit_test(test_same_seed_same_motion),
  };
  return cmocka_run_group_tests_name("seakeeping", tests, NULL, NULL);
}
