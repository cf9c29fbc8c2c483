/*
 * test_propulsion.c — propellers and thrusters (shipsim/propulsion.h):
 *   - the four-quadrant Fourier series (Roddy, Hess & Faller 2006) give the first-quadrant
 *     K_T and K_Q of the Oosterveld & van Oossanen (1975) polynomials for the same screw,
 *   - the open-water characteristic is the published K_T(J) where it was measured and is
 *     continuous in shaft speed and advance speed through all four quadrants,
 *   - a controllable-pitch propeller scales with pitch; tunnels lose thrust with speed,
 *   - the engine's torque limit (shipsim_actuators_step with max_power) holds the shaft
 *     at the speed that absorbs Q_max, from hand-computed states.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/actuators.h"
#include "shipsim/propulsion.h"
#include "shipsim/scalar_math.h"
#include "test_assert.h"

#define RHO 1025.0

/* K_T = C_T* (pi/8)(J^2 + (0.7 pi)^2), beta = atan(J / (0.7 pi)) */
static void series_kt_kq(shipsim_four_quadrant_series series, double j, double *kt, double *kq)
{
  double ct, cq;
  assert_int_equal(shipsim_four_quadrant_coefficients(series, atan2(j, 0.7 * SHIPSIM_PI), &ct, &cq),
                   SHIPSIM_OK);
  const double f = SHIPSIM_PI / 8.0 * (j * j + 0.49 * SHIPSIM_PI * SHIPSIM_PI);
  *kt = ct * f;
  *kq = cq * f;
}

/*
 * The B4-70 P/D 1.0 first-quadrant values of the Wageningen polynomials (Oosterveld &
 * van Oossanen 1975, Z = 4, A_E/A_0 = 0.70, P/D = 1.0, Rn 2e6), evaluated term by term:
 *   J      0       0.3     0.6     0.9
 *   K_T    0.4547  0.3547  0.2256  0.0804
 *   10 K_Q 0.6754  0.5456  0.3727  0.1693
 * The series were fitted to the same tests (plus the other quadrants): within 5 % on
 * K_T up to J = 0.6 and 7 % on K_Q. A wrong scale (1/100, -1/1000) or sign would miss by
 * far more.
 */
static void test_series_matches_polynomials(void **state)
{
  (void)state;
  const double j[4] = {0.0, 0.3, 0.6, 0.9};
  const double kt[4] = {0.4547, 0.3547, 0.2256, 0.0804};
  const double kq[4] = {0.06754, 0.05456, 0.03727, 0.01693};
  for (int i = 0; i < 3; i++) {
    double t, q;
    series_kt_kq(SHIPSIM_FOUR_QUADRANT_B4_70_PD10, j[i], &t, &q);
    assert_near(t, kt[i], 0.05 * kt[i]);
    assert_near(q, kq[i], 0.07 * kq[i]);
  }
  double t, q;
  series_kt_kq(SHIPSIM_FOUR_QUADRANT_B4_70_PD10, j[3], &t, &q);
  assert_near(t, kt[3], 0.01); /* near zero thrust: absolute */
  assert_near(q, kq[3], 0.003);
  double ct, cq;
  assert_int_equal(shipsim_four_quadrant_coefficients(SHIPSIM_FOUR_QUADRANT_NONE, 0.0, &ct, &cq),
                   SHIPSIM_E_INVALID);
}

/* Astern at bollard (beta = 180 deg) a B-series screw gives between half and all of its
 * ahead thrust (the four tables here: 74-96 %), negative; locked in a flow from ahead
 * (beta = 90 deg) it is a drag. */
static void test_series_other_quadrants(void **state)
{
  (void)state;
  const shipsim_four_quadrant_series all[] = {
      SHIPSIM_FOUR_QUADRANT_B3_65_PD10, SHIPSIM_FOUR_QUADRANT_B4_70_PD08,
      SHIPSIM_FOUR_QUADRANT_B4_70_PD10, SHIPSIM_FOUR_QUADRANT_B5_75_PD10};
  for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
    double ahead, astern, locked, q;
    assert_int_equal(shipsim_four_quadrant_coefficients(all[i], 0.0, &ahead, &q), SHIPSIM_OK);
    assert_true(q > 0.0);
    assert_int_equal(shipsim_four_quadrant_coefficients(all[i], SHIPSIM_PI, &astern, &q),
                     SHIPSIM_OK);
    assert_true(q < 0.0); /* the shaft drives it astern */
    assert_int_equal(shipsim_four_quadrant_coefficients(all[i], 0.5 * SHIPSIM_PI, &locked, &q),
                     SHIPSIM_OK);
    assert_true(ahead > 0.0 && astern < 0.0 && locked < 0.0);
    assert_true(-astern > 0.5 * ahead && -astern < 1.0 * ahead);
  }
}

/* The S-175 screw: published K_T = 0.527 - 0.455 J, B5-75 P/D 1.0 elsewhere. */
static shipsim_propulsor_config s175_screw(void)
{
  return (shipsim_propulsor_config){
      .name = "screw", .kind = SHIPSIM_PROPULSOR_SHAFT, .diameter = 6.533, .min_rpm = -100.0,
      .max_rpm = 120.0, .max_rpm_rate = 2.0, .kt = {0.527, -0.455, 0.0},
      .four_quadrant = SHIPSIM_FOUR_QUADRANT_B5_75_PD10};
}

/* Where the published curve holds (J = 0.5 < 1.158, where K_T reaches 0), thrust is
 * exactly rho n^2 D^4 K_T(J): n = 1.5 rev/s, V_A = 0.5 x 1.5 x 6.533 = 4.89975 m/s,
 * K_T = 0.527 - 0.2275 = 0.2995, T = 1025 x 2.25 x 1821.62 x 0.2995 = 1 258 208 N. */
static void test_first_quadrant_is_published(void **state)
{
  (void)state;
  const shipsim_propulsor_config screw = s175_screw();
  double thrust, torque;
  shipsim_propeller_open_water(&screw, RHO, 1.5, 0.5 * 1.5 * 6.533, 0.0, &thrust, &torque);
  const double d4 = pow(6.533, 4.0);
  assert_near(thrust, RHO * 2.25 * d4 * 0.2995, 1e-6 * thrust);
  assert_true(torque > 0.0);
}

/* Sweeps through every quadrant in small steps: no step changes thrust or torque by more
 * than 0.2 % of the bollard values, which a switch between curves would. */
static void test_four_quadrants_continuous(void **state)
{
  (void)state;
  const shipsim_propulsor_config screw = s175_screw();
  double bollard_t, bollard_q;
  shipsim_propeller_open_water(&screw, RHO, 2.0, 0.0, 0.0, &bollard_t, &bollard_q);
  const double step_t = 0.002 * bollard_t, step_q = 0.002 * bollard_q;
  const double speeds[3] = {-5.0, 2.0, 6.0};
  for (int s = 0; s < 3; s++) { /* shaft from +2 to -2 rev/s at a fixed advance speed */
    double last_t = 0.0, last_q = 0.0;
    for (int i = 0; i <= 4000; i++) {
      const double n = 2.0 - 0.001 * i;
      double t, q;
      shipsim_propeller_open_water(&screw, RHO, n, speeds[s], 0.0, &t, &q);
      if (i > 0) {
        if (fabs(t - last_t) > step_t || fabs(q - last_q) > step_q)
          fail_msg("jump at n = %g, V_A = %g: dT = %g N, dQ = %g N m", n, speeds[s],
                   t - last_t, q - last_q);
      }
      last_t = t;
      last_q = q;
    }
  }
  const double shafts[3] = {-1.5, 0.4, 1.5};
  for (int s = 0; s < 3; s++) { /* advance speed from -6 to +6 m/s at a fixed shaft speed */
    double last_t = 0.0, last_q = 0.0;
    for (int i = 0; i <= 6000; i++) {
      const double va = -6.0 + 0.002 * i;
      double t, q;
      shipsim_propeller_open_water(&screw, RHO, shafts[s], va, 0.0, &t, &q);
      if (i > 0 && (fabs(t - last_t) > step_t || fabs(q - last_q) > step_q))
        fail_msg("jump at n = %g, V_A = %g: dT = %g N, dQ = %g N m", shafts[s], va, t - last_t,
                 q - last_q);
      last_t = t;
      last_q = q;
    }
  }
}

/* Controllable pitch: half the maximum pitch ratio, half the thrust and torque. */
static void test_controllable_pitch(void **state)
{
  (void)state;
  shipsim_propulsor_config cpp = s175_screw();
  cpp.controllable_pitch = true;
  cpp.min_pitch_ratio = -1.0;
  cpp.max_pitch_ratio = 1.0;
  double t1, q1, t2, q2, t3, q3;
  shipsim_propeller_open_water(&cpp, RHO, 2.5, 4.0, 1.0, &t1, &q1);
  shipsim_propeller_open_water(&cpp, RHO, 2.5, 4.0, 0.5, &t2, &q2);
  shipsim_propeller_open_water(&cpp, RHO, 2.5, 4.0, -1.0, &t3, &q3);
  assert_near(t2, 0.5 * t1, 1e-9 * fabs(t1));
  assert_near(q2, 0.5 * q1, 1e-9 * fabs(q1));
  assert_near(t3, -t1, 1e-9 * fabs(t1));
}

/* The tunnel-thruster loss curve: 1 at rest, 0.5 at the worst point, back to 1. */
static void test_tunnel_loss(void **state)
{
  (void)state;
  assert_near(shipsim_tunnel_thrust_factor(0.0), 1.0, 1e-12);
  assert_near(shipsim_tunnel_thrust_factor(0.16), 0.75, 1e-12);
  assert_near(shipsim_tunnel_thrust_factor(0.32), 0.5, 1e-12);
  assert_near(shipsim_tunnel_thrust_factor(0.77), 0.75, 1e-12);
  assert_near(shipsim_tunnel_thrust_factor(1.22), 1.0, 1e-12);
  assert_near(shipsim_tunnel_thrust_factor(3.0), 1.0, 1e-12);
  assert_near(shipsim_tunnel_thrust_factor(-0.32), 0.5, 1e-12); /* astern alike */
}

/*
 * The torque limit. Screw D = 6.533 m, max_rpm 120, max_power 2 pi (120/60) x 1e6 W, so
 * Q_max = 1e6 N m; tip factor 0.7 pi D / 60 = 0.239464 m/s per rpm. One tick of 1 s.
 *  a) 100 rpm, V_A = 0, absorbing 1.21e6 N m: n* = 100 / sqrt(1.21) = 90.909 rpm, within
 *     the rate limit (rate 20 rpm/s here), so the shaft goes there in one tick.
 *  b) 100 rpm, V_A = 0, absorbing 0.81e6: n* = 111.11 rpm; ordered 120, it goes to
 *     111.11 (not to 120 and back: no chatter about the limit).
 *  c) Crash stop: -1 rpm against V_A = 8 m/s, absorbing 0.5e6 (Q d > 0, d = -1):
 *     v_r = 0.239464 m/s, (0.7 pi n* D)^2 = 2 (64 + 0.057343) - 64 = 64.114686, so
 *     n* = 8.00716 / 0.239464 = 33.44 rpm: the rate limit (20 rpm/s) decides, -21 rpm.
 *     With the propeller's torque read as ~n^2 (V_A ignored) it would have crept to
 *     -1.41 rpm.
 *  d) Locked-propeller overload: -1 rpm, V_A = 8 m/s, absorbing 2.5e6: (0.7 pi n* D)^2 =
 *     0.4 (64.057343) - 64 < 0, n* = 0: the shaft is brought to rest.
 *  e) Windmilling (Q d < 0) is not limited: the order and the rate limit decide.
 */
static void test_torque_limit(void **state)
{
  (void)state;
  shipsim_propulsor_config screw = s175_screw();
  screw.max_rpm_rate = 20.0;
  screw.min_rpm = -120.0;
  screw.max_power = 2.0 * SHIPSIM_PI * 2.0 * 1e6;
  const shipsim_vessel_config config = {.propulsors = &screw, .propulsor_count = 1};
  const struct {
    double rpm, order, advance_speed, torque, expected;
  } cases[] = {
      {100.0, 100.0, 0.0, 1.21e6, 100.0 / 1.1},
      {100.0, 120.0, 0.0, 0.81e6, 100.0 / 0.9},
      {-1.0, -120.0, 8.0, -0.5e6, -21.0},
      {-1.0, -120.0, 8.0, -2.5e6, 0.0},
      {50.0, -120.0, 8.0, -3.0e6, 30.0},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    shipsim_actuator_state a = {.propulsor_count = 1};
    a.propulsors[0].rpm = cases[i].rpm;
    a.propulsors[0].rpm_order = cases[i].order;
    a.propulsors[0].advance_speed = cases[i].advance_speed;
    a.propulsors[0].torque = cases[i].torque;
    shipsim_actuators_step(&config, &a, 1.0);
    assert_near(a.propulsors[0].rpm, cases[i].expected, 1e-9);
  }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_series_matches_polynomials),
      cmocka_unit_test(test_series_other_quadrants),
      cmocka_unit_test(test_first_quadrant_is_published),
      cmocka_unit_test(test_four_quadrants_continuous),
      cmocka_unit_test(test_controllable_pitch),
      cmocka_unit_test(test_tunnel_loss),
      cmocka_unit_test(test_torque_limit),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
