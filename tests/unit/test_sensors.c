/*
 * test_sensors.c — the server's sensor models (shipsim/sensors.h), without DDS:
 *   - the generator is reproducible and its normals have mean 0 and variance 1;
 *   - each sensor outputs at its rate, GNSS readings leave after their latency;
 *   - readings are the truth plus noise of the configured size; same seed, same noise;
 *   - the wind sensor's apparent and true wind on a moving ship; the MRU's specific force;
 *   - every fault shows as docs/sensors.md says (dropout INVALID, freeze repeats, drift
 *     grows, jump DEGRADED) and clearing it restores the sensor;
 *   - the session queues readings every tick, and the instructor's sensor faults (the
 *     session's fault table) reach the sensors; a sensor the vessel lacks is refused;
 *   - each FaultKind added later (GNSS drift, gyro dropout and jump, MRU freeze, drift and
 *     jump, wind-sensor freeze, drift and jump) does what docs/sensors.md says against a
 *     twin session without it, and clearing it gives the twin's readings again; with
 *     noise, the same seed and faults give the same readings.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/scalar_math.h"
#include "shipsim/sensor_random.h"
#include "shipsim/faults.h"
#include "shipsim/sensors.h"
#include "shipsim/session.h"
#include "test_support.h"

#define TICK_NS 20000000LL

typedef struct truth_state {
  double eta[6], nu[6], nu_dot[6];
  double wind_speed, wind_direction;
} truth_state;

static shipsim_sensor_truth truth_at(const truth_state *s, int64_t t)
{
  shipsim_sensor_truth truth = {.time_ns = t, .eta = s->eta, .nu = s->nu, .nu_dot = s->nu_dot,
                                .wind_speed = s->wind_speed,
                                .wind_direction = s->wind_direction,
                                .origin_latitude = 60.0 * SHIPSIM_DEG,
                                .origin_longitude = 5.0 * SHIPSIM_DEG};
  return truth;
}

static void test_rng(void **state)
{
  (void)state;
  shipsim_sensor_rng a, b;
  shipsim_sensor_rng_seed(&a, 42);
  shipsim_sensor_rng_seed(&b, 42);
  for (int i = 0; i < 100; i++)
    assert_true(shipsim_sensor_rng_next(&a) == shipsim_sensor_rng_next(&b));
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; i++) {
    double g = shipsim_sensor_rng_gaussian(&a);
    sum += g;
    sum2 += g * g;
  }
  assert_true(fabs(sum / n) < 0.01);
  assert_true(fabs(sum2 / n - 1.0) < 0.02);
  assert_true(shipsim_sensor_rng_derive(1, 0, 0, 0) != shipsim_sensor_rng_derive(1, 0, 0, 1));
}

static void test_rates_and_latency(void **state)
{
  (void)state;
  test_vessel v;
  test_vessel_init(&v, false);
  shipsim_sensor_suite *suite = shipsim_sensor_suite_create(NULL, &v.config, 1, 0);
  assert_non_null(suite);
  truth_state ts = {.eta = {10.0, 20.0, 0, 0, 0, 0.5}};
  unsigned counts[SHIPSIM_SENSOR_KIND_COUNT] = {0};
  for (int64_t t = 0; t <= 10000000000LL - TICK_NS; t += TICK_NS) {
    shipsim_sensor_truth truth = truth_at(&ts, t);
    shipsim_sensor_suite_step(suite, &truth);
    shipsim_sensor_sample s;
    while (shipsim_sensor_suite_take(suite, &s)) {
      counts[s.kind]++;
      if (s.kind == SHIPSIM_SENSOR_GNSS) {
        /* released 0.1 s after its time of validity */
        assert_true(t - s.time_ns == 100000000LL);
        assert_int_equal(s.quality, SHIPSIM_QUALITY_DIFFERENTIAL);
      } else {
        assert_true(t == s.time_ns);
      }
    }
  }
  /* 10 s: GNSS 2 Hz (the reading of 9.5 s... released at 9.6), gyro 10, MRU 25, wind 2 */
  assert_int_equal(counts[SHIPSIM_SENSOR_GNSS], 20);
  assert_int_equal(counts[SHIPSIM_SENSOR_GYRO], 100);
  assert_int_equal(counts[SHIPSIM_SENSOR_MRU], 250);
  assert_int_equal(counts[SHIPSIM_SENSOR_WIND], 20);
  shipsim_sensor_suite_destroy(&suite);
  assert_null(suite);
}

/* Run a suite for `seconds` and collect GNSS north errors and gyro heading errors. */
static void collect(uint64_t seed, double seconds, double *gnss_mean, double *gnss_std,
                    double *gyro_std, double *first_north)
{
  test_vessel v;
  test_vessel_init(&v, false);
  shipsim_sensor_suite *suite = shipsim_sensor_suite_create(NULL, &v.config, seed, 0);
  truth_state ts = {.eta = {0.0, 0.0, 0, 0, 0, 1.0}};
  const shipsim_sensors_config *c = shipsim_sensor_suite_config(suite);
  const double *antenna = c->sensors[SHIPSIM_SENSOR_GNSS][0].position;
  const double true_north = cos(1.0) * antenna[0] - sin(1.0) * antenna[1];
  double n = 0, s1 = 0, s2 = 0, gn = 0, g2 = 0;
  *first_north = NAN;
  for (int64_t t = 0; t < (int64_t)(seconds * 1e9); t += TICK_NS) {
    shipsim_sensor_truth truth = truth_at(&ts, t);
    shipsim_sensor_suite_step(suite, &truth);
    shipsim_sensor_sample s;
    while (shipsim_sensor_suite_take(suite, &s)) {
      if (s.kind == SHIPSIM_SENSOR_GNSS) {
        double e = s.value.gnss.north - true_north;
        if (isnan(*first_north))
          *first_north = s.value.gnss.north;
        n++;
        s1 += e;
        s2 += e * e;
      } else if (s.kind == SHIPSIM_SENSOR_GYRO) {
        double e = remainder(s.value.gyro.heading - 1.0, 2.0 * SHIPSIM_PI);
        gn++;
        g2 += e * e;
      }
    }
  }
  *gnss_mean = s1 / n;
  *gnss_std = sqrt(s2 / n - (s1 / n) * (s1 / n));
  *gyro_std = sqrt(g2 / gn);
  shipsim_sensor_suite_destroy(&suite);
}

static void test_noise_and_determinism(void **state)
{
  (void)state;
  double mean, std, gyro, first_a, first_b, first_c;
  collect(5, 3600.0, &mean, &std, &gyro, &first_a);
  /* white 0.15 m on top of a 0.35 m / 300 s bias: the total 1-sigma is about
   * sqrt(0.15^2 + 0.35^2) = 0.38 m; over an hour the bias averages out to within ~0.2 m */
  assert_true(fabs(mean) < 0.25);
  assert_true(std > 0.2 && std < 0.55);
  assert_true(gyro > 0.03 * SHIPSIM_DEG && gyro < 0.15 * SHIPSIM_DEG);
  collect(5, 10.0, &mean, &std, &gyro, &first_b);
  collect(6, 10.0, &mean, &std, &gyro, &first_c);
  assert_true(first_a == first_b);
  assert_true(first_a != first_c);
}

static void test_wind_and_mru(void **state)
{
  (void)state;
  test_vessel v;
  test_vessel_init(&v, false);
  shipsim_sensors_config c;
  shipsim_sensors_config_defaults(&c, &v.config);
  c.sensors[SHIPSIM_SENSOR_WIND][0].noise = 0.0;
  c.sensors[SHIPSIM_SENSOR_WIND][0].rate_noise = 0.0;
  c.sensors[SHIPSIM_SENSOR_MRU][0].noise = 0.0;
  c.sensors[SHIPSIM_SENSOR_MRU][0].rate_noise = 0.0;
  assert_int_equal(shipsim_sensors_config_check(&c, NULL), SHIPSIM_OK);
  shipsim_sensor_suite *suite = shipsim_sensor_suite_create(&c, &v.config, 1, 0);
  /* heading north at 5 m/s, wind 10 m/s from the east (090) */
  truth_state ts = {.eta = {0, 0, 0, 0, 0, 0}, .nu = {5.0, 0, 0, 0, 0, 0},
                    .wind_speed = 10.0, .wind_direction = 90.0 * SHIPSIM_DEG};
  shipsim_sensor_truth truth = truth_at(&ts, 0);
  shipsim_sensor_suite_step(suite, &truth);
  shipsim_sensor_sample s;
  bool seen_wind = false, seen_mru = false;
  while (shipsim_sensor_suite_take(suite, &s)) {
    if (s.kind == SHIPSIM_SENSOR_WIND) {
      seen_wind = true;
      /* apparent: 10 from the east plus 5 from ahead = sqrt(125) from atan2(10, 5) */
      assert_true(fabs(s.value.wind.apparent_speed - sqrt(125.0)) < 1e-9);
      assert_true(fabs(s.value.wind.apparent_direction - atan2(10.0, 5.0)) < 1e-9);
      assert_true(fabs(s.value.wind.true_speed - 10.0) < 1e-9);
      assert_true(fabs(s.value.wind.true_direction - 90.0 * SHIPSIM_DEG) < 1e-9);
    }
    if (s.kind == SHIPSIM_SENSOR_MRU) {
      seen_mru = true;
      assert_true(fabs(s.value.mru.acceleration[2] + 9.81) < 1e-12);
      assert_true(fabs(s.value.mru.heave) < 1e-12);
    }
  }
  assert_true(seen_wind && seen_mru);
  shipsim_sensor_suite_destroy(&suite);
}

/* Step to time t and return the last GNSS and gyro readings released. */
static void step_until(shipsim_sensor_suite *suite, truth_state *ts, int64_t *t, int64_t until,
                       shipsim_sensor_sample *gnss, shipsim_sensor_sample *gyro)
{
  for (; *t <= until; *t += TICK_NS) {
    shipsim_sensor_truth truth = truth_at(ts, *t);
    shipsim_sensor_suite_step(suite, &truth);
    shipsim_sensor_sample s;
    while (shipsim_sensor_suite_take(suite, &s)) {
      if (s.kind == SHIPSIM_SENSOR_GNSS)
        *gnss = s;
      if (s.kind == SHIPSIM_SENSOR_GYRO)
        *gyro = s;
    }
  }
}

static void test_faults(void **state)
{
  (void)state;
  test_vessel v;
  test_vessel_init(&v, false);
  shipsim_sensors_config c;
  shipsim_sensors_config_defaults(&c, &v.config);
  c.sensors[SHIPSIM_SENSOR_GNSS][0].noise = 0.0;
  c.sensors[SHIPSIM_SENSOR_GNSS][0].bias = 0.0;
  c.sensors[SHIPSIM_SENSOR_GYRO][0].noise = 0.0;
  c.sensors[SHIPSIM_SENSOR_GYRO][0].bias = 0.0;
  shipsim_sensor_suite *suite = shipsim_sensor_suite_create(&c, &v.config, 3, 0);
  truth_state ts = {.eta = {0, 0, 0, 0, 0, 0}, .nu = {1.0, 0, 0, 0, 0, 0}};
  const double ax = c.sensors[SHIPSIM_SENSOR_GNSS][0].position[0];
  shipsim_sensor_sample g, y;
  int64_t t = 0;
  step_until(suite, &ts, &t, 1000000000LL, &g, &y);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_DIFFERENTIAL);
  assert_int_equal(g.fault, SHIPSIM_SENSOR_FAULT_NONE);

  assert_int_equal(shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 0,
                                                  SHIPSIM_SENSOR_FAULT_DROPOUT, 0.0, t),
                   SHIPSIM_OK);
  step_until(suite, &ts, &t, 3000000000LL, &g, &y);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_INVALID);
  assert_int_equal(g.fault, SHIPSIM_SENSOR_FAULT_DROPOUT);
  assert_true(isnan(g.value.gnss.north));
  assert_int_equal(g.value.gnss.satellites, 0);

  /* freeze: the vessel moves on, the reading does not */
  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_NONE, 0, t);
  step_until(suite, &ts, &t, 4000000000LL, &g, &y);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_DIFFERENTIAL);
  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_FREEZE, 0, t);
  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GYRO, 0, SHIPSIM_SENSOR_FAULT_FREEZE, 0, t);
  step_until(suite, &ts, &t, 4500000000LL, &g, &y);
  double frozen = g.value.gnss.north;
  ts.eta[0] = 50.0;
  ts.eta[5] = 0.3;
  step_until(suite, &ts, &t, 8000000000LL, &g, &y);
  assert_true(g.value.gnss.north == frozen);
  assert_int_equal(g.fault, SHIPSIM_SENSOR_FAULT_FREEZE);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_DIFFERENTIAL);
  assert_true(fabs(y.value.gyro.heading) < 1e-12);

  /* drift 0.1 m/s for 10 s: 1 m off the truth; quality falls to NORMAL */
  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_DRIFT, 0.1, t);
  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GYRO, 0, SHIPSIM_SENSOR_FAULT_DRIFT,
                                 0.01 * SHIPSIM_DEG, t);
  const int64_t drift_start = t;
  step_until(suite, &ts, &t, drift_start + 10000000000LL, &g, &y);
  const double true_north = 50.0 + cos(0.3) * ax, true_east = sin(0.3) * ax;
  double off = hypot(g.value.gnss.north - true_north, g.value.gnss.east - true_east);
  double expected = 0.1 * (double)(g.time_ns - drift_start) * 1e-9;
  assert_true(fabs(off - expected) < 1e-6);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_NORMAL);
  assert_true(fabs(y.value.gyro.heading - 0.3 -
                   0.01 * SHIPSIM_DEG * (double)(y.time_ns - drift_start) * 1e-9) < 1e-9);

  /* jump 20 m: DEGRADED */
  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_JUMP, 20.0, t);
  step_until(suite, &ts, &t, t + 2000000000LL, &g, &y);
  off = hypot(g.value.gnss.north - true_north, g.value.gnss.east - true_east);
  assert_true(fabs(off - 20.0) < 1e-6);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_DEGRADED);
  assert_int_equal(g.fault, SHIPSIM_SENSOR_FAULT_JUMP);

  shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_NONE, 0, t);
  step_until(suite, &ts, &t, t + 2000000000LL, &g, &y);
  assert_true(fabs(g.value.gnss.north - true_north) < 1e-9);
  assert_int_equal(g.quality, SHIPSIM_QUALITY_DIFFERENTIAL);

  assert_int_equal(shipsim_sensor_suite_set_fault(suite, SHIPSIM_SENSOR_GNSS, 3,
                                                  SHIPSIM_SENSOR_FAULT_DROPOUT, 0, t),
                   SHIPSIM_E_NOT_FOUND);
  shipsim_sensor_suite_destroy(&suite);
}

static void test_config_check(void **state)
{
  (void)state;
  shipsim_sensors_config c;
  shipsim_sensors_config_defaults(&c, NULL);
  shipsim_diagnostic d;
  assert_int_equal(shipsim_sensors_config_check(&c, &d), SHIPSIM_OK);
  c.sensors[SHIPSIM_SENSOR_GYRO][0].rate_hz = 0.0;
  assert_int_equal(shipsim_sensors_config_check(&c, &d), SHIPSIM_E_CONFIG);
  assert_string_equal(d.field, "sensors.gyro[0].rate_hz");
}

static void test_session_sensors(void **state)
{
  (void)state;
  test_scenario sc;
  shipsim_session *s = test_session_start(&sc);
  shipsim_sensor_suite *suite = shipsim_session_sensors(s, 0);
  assert_non_null(suite);
  shipsim_sensor_sample sample;
  unsigned at_zero = 0;
  while (shipsim_sensor_suite_take(suite, &sample))
    at_zero++;
  assert_int_equal(at_zero, 3); /* gyro, MRU and wind at t = 0; GNSS after its latency */
  /* the instructor's faults (shipsim/faults.h) reach the sensors at the next step */
  shipsim_refusal why;
  char text[256];
  shipsim_fault_order dropout = {.vessel_id = "ownship", .kind = SHIPSIM_FAULT_GYRO_FREEZE,
                                 .target = 0};
  dropout.kind = SHIPSIM_FAULT_GYRO_FREEZE;
  assert_int_equal(shipsim_session_inject_fault(s, &dropout, text, sizeof text, &why), SHIPSIM_OK);
  shipsim_fault_order missing = dropout;
  missing.target = 2;
  assert_int_equal(shipsim_session_inject_fault(s, &missing, text, sizeof text, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_OUT_OF_RANGE);
  assert_string_equal(why.field, "fault.target");
  shipsim_session_clear_fault(s, &dropout, text, sizeof text, &why);
  shipsim_fault_order mru = {.vessel_id = "ownship", .kind = SHIPSIM_FAULT_MRU_DROPOUT, .target = 0};
  assert_int_equal(shipsim_session_inject_fault(s, &mru, text, sizeof text, &why), SHIPSIM_OK);
  for (int i = 0; i < 10; i++)
    assert_int_equal(shipsim_session_step(s), SHIPSIM_OK);
  bool invalid_mru = false;
  while (shipsim_sensor_suite_take(suite, &sample))
    if (sample.kind == SHIPSIM_SENSOR_MRU && sample.quality == SHIPSIM_QUALITY_INVALID)
      invalid_mru = true;
  assert_true(invalid_mru);
  assert_int_equal(shipsim_sensor_suite_fault(suite, SHIPSIM_SENSOR_MRU, 0),
                   SHIPSIM_SENSOR_FAULT_DROPOUT);
  /* a reset starts the noise over and clears the faults */
  assert_int_equal(shipsim_session_reset(s), SHIPSIM_OK);
  suite = shipsim_session_sensors(s, 0);
  assert_int_equal(shipsim_sensor_suite_fault(suite, SHIPSIM_SENSOR_MRU, 0),
                   SHIPSIM_SENSOR_FAULT_NONE);
  shipsim_session_destroy(&s);
}

/*
 * The instructor's sensor faults through the session, each kind against a twin session
 * without it. The sensors have no noise, so a faulty reading differs from the twin's by
 * exactly the fault; the ship turns (rudder 10 deg) in a 10 m/s wind from 060 so that a
 * frozen reading is seen to stand still.
 */
typedef struct quiet_session {
  test_scenario sc;
  shipsim_sensors_config sensors;
  shipsim_session *s;
  shipsim_sensor_sample last[SHIPSIM_SENSOR_KIND_COUNT];
} quiet_session;

static void quiet_start(quiet_session *q, bool noisy)
{
  memset(q, 0, sizeof *q);
  test_scenario_init(&q->sc);
  shipsim_sensors_config_defaults(&q->sensors, &q->sc.vessel.config);
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT && !noisy; k++)
    for (unsigned i = 0; i < q->sensors.count[k]; i++) {
      q->sensors.sensors[k][i].noise = 0.0;
      q->sensors.sensors[k][i].rate_noise = 0.0;
      q->sensors.sensors[k][i].bias = 0.0;
    }
  q->sc.vessel.config.sensors = &q->sensors;
  q->sc.vessels[0].initial.rudder_deg = 10.0;
  q->sc.scenario.environment.wind_speed = 10.0;
  q->sc.scenario.environment.wind_direction_deg = 60.0;
  shipsim_diagnostic d;
  q->s = shipsim_session_create(&q->sc.scenario, &d);
  assert_non_null(q->s);
}

static void quiet_run(quiet_session *q, double seconds)
{
  shipsim_sensor_suite *suite = shipsim_session_sensors(q->s, 0);
  for (long i = lround(seconds * 50.0); i > 0; i--) {
    assert_int_equal(shipsim_session_step(q->s), SHIPSIM_OK);
    shipsim_sensor_sample x;
    while (shipsim_sensor_suite_take(suite, &x))
      q->last[x.kind] = x;
  }
  test_drain_events(q->s);
}

static void quiet_fault(quiet_session *q, shipsim_fault_kind kind, double value, bool inject)
{
  shipsim_fault_order o = {.vessel_id = "", .kind = kind, .target = 0, .value = value};
  shipsim_refusal why;
  char text[256];
  assert_int_equal(inject ? shipsim_session_inject_fault(q->s, &o, text, sizeof text, &why)
                          : shipsim_session_clear_fault(q->s, &o, text, sizeof text, &why),
                   SHIPSIM_OK);
}

#define NEAR(a, b) assert_true(fabs((a) - (b)) < 1e-9)

/* Every measured value of two readings of a kind agrees. */
static void same_reading(const shipsim_sensor_sample *a, const shipsim_sensor_sample *b)
{
  assert_int_equal(a->kind, b->kind);
  switch (a->kind) {
  case SHIPSIM_SENSOR_GNSS:
    NEAR(a->value.gnss.north, b->value.gnss.north);
    NEAR(a->value.gnss.east, b->value.gnss.east);
    NEAR(a->value.gnss.latitude, b->value.gnss.latitude);
    NEAR(a->value.gnss.longitude, b->value.gnss.longitude);
    NEAR(a->value.gnss.speed_over_ground, b->value.gnss.speed_over_ground);
    NEAR(a->value.gnss.hdop, b->value.gnss.hdop);
    break;
  case SHIPSIM_SENSOR_GYRO:
    NEAR(a->value.gyro.heading, b->value.gyro.heading);
    NEAR(a->value.gyro.rate_of_turn, b->value.gyro.rate_of_turn);
    break;
  case SHIPSIM_SENSOR_MRU:
    NEAR(a->value.mru.roll, b->value.mru.roll);
    NEAR(a->value.mru.pitch, b->value.mru.pitch);
    NEAR(a->value.mru.heave, b->value.mru.heave);
    NEAR(a->value.mru.roll_rate, b->value.mru.roll_rate);
    NEAR(a->value.mru.heave_rate, b->value.mru.heave_rate);
    for (int i = 0; i < 3; i++)
      NEAR(a->value.mru.acceleration[i], b->value.mru.acceleration[i]);
    break;
  case SHIPSIM_SENSOR_WIND:
  case SHIPSIM_SENSOR_KIND_COUNT:
    NEAR(a->value.wind.apparent_speed, b->value.wind.apparent_speed);
    NEAR(a->value.wind.apparent_direction, b->value.wind.apparent_direction);
    NEAR(a->value.wind.true_speed, b->value.wind.true_speed);
    NEAR(a->value.wind.true_direction, b->value.wind.true_direction);
    break;
  }
}

/* How far the readings of a kind have moved: the largest change of a measured value. */
static double moved(const shipsim_sensor_sample *a, const shipsim_sensor_sample *b)
{
  if (a->kind == SHIPSIM_SENSOR_MRU)
    return fmax(fmax(fabs(a->value.mru.roll - b->value.mru.roll),
                     fabs(a->value.mru.acceleration[0] - b->value.mru.acceleration[0])),
                fabs(a->value.mru.acceleration[1] - b->value.mru.acceleration[1]));
  return fmax(fabs(a->value.wind.apparent_speed - b->value.wind.apparent_speed),
              fabs(shipsim_wrap_pi(a->value.wind.apparent_direction -
                                   b->value.wind.apparent_direction)));
}

typedef struct new_fault_case {
  shipsim_fault_kind kind;
  shipsim_sensor_kind sensor;
  shipsim_sensor_fault fault;
  double value;               /* on the wire: m/s, m, rad/s or rad */
} new_fault_case;

/* The faulty reading f against the twin's r, `since` s after the injection. */
static void check_effect(const new_fault_case *c, const shipsim_sensor_sample *f,
                         const shipsim_sensor_sample *r, const shipsim_sensor_sample *before,
                         double since, double *gnss_direction)
{
  assert_true(f->time_ns == r->time_ns);
  assert_int_equal(f->fault, c->fault);
  const double offset = c->fault == SHIPSIM_SENSOR_FAULT_DRIFT ? c->value * since : c->value;
  switch (c->kind) {
  case SHIPSIM_FAULT_GNSS_DRIFT: {
    /* 0.5 m/s: about 5 m after 10 s (the last fix out is stamped ~9.5 s), always in the
     * direction drawn at the injection; the receiver, its corrections lost, says NORMAL */
    const double dn = f->value.gnss.north - r->value.gnss.north;
    const double de = f->value.gnss.east - r->value.gnss.east;
    assert_true(fabs(hypot(dn, de) - offset) < 1e-6);
    if (since > 9.0)
      assert_true(hypot(dn, de) > 4.5 && hypot(dn, de) <= 5.0);
    if (*gnss_direction > 10.0)
      *gnss_direction = atan2(de, dn);
    else
      assert_true(fabs(shipsim_wrap_pi(atan2(de, dn) - *gnss_direction)) < 1e-6);
    assert_true(fabs(f->value.gnss.latitude - r->value.gnss.latitude) > 0.0);
    NEAR(f->value.gnss.speed_over_ground, r->value.gnss.speed_over_ground);
    assert_int_equal(f->quality, SHIPSIM_QUALITY_NORMAL);
    NEAR(f->value.gnss.age_of_differential, 0.0);
    break;
  }
  case SHIPSIM_FAULT_GYRO_DROPOUT:
    assert_true(isnan(f->value.gyro.heading) && isnan(f->value.gyro.rate_of_turn));
    assert_int_equal(f->quality, SHIPSIM_QUALITY_INVALID);
    break;
  case SHIPSIM_FAULT_GYRO_JUMP:
    NEAR(shipsim_wrap_pi(f->value.gyro.heading - r->value.gyro.heading), offset);
    NEAR(f->value.gyro.rate_of_turn, r->value.gyro.rate_of_turn);
    assert_int_equal(f->quality, SHIPSIM_QUALITY_NORMAL);
    break;
  case SHIPSIM_FAULT_MRU_FREEZE:
  case SHIPSIM_FAULT_WIND_SENSOR_FREEZE:
    /* the last healthy reading, repeated with new stamps while the truth moves on; the
     * sensor does not know */
    same_reading(f, before);
    assert_true(f->time_ns > before->time_ns);
    assert_true(moved(r, before) > 1e-4);
    assert_int_equal(f->quality, SHIPSIM_QUALITY_NORMAL);
    break;
  case SHIPSIM_FAULT_MRU_DRIFT:
  case SHIPSIM_FAULT_MRU_JUMP:
    NEAR(f->value.mru.roll - r->value.mru.roll, offset);
    NEAR(f->value.mru.pitch - r->value.mru.pitch, offset);
    NEAR(f->value.mru.heave, r->value.mru.heave);
    NEAR(f->value.mru.roll_rate, r->value.mru.roll_rate);
    assert_int_equal(f->quality, SHIPSIM_QUALITY_NORMAL);
    break;
  case SHIPSIM_FAULT_WIND_SENSOR_DRIFT:
  case SHIPSIM_FAULT_WIND_SENSOR_JUMP:
    NEAR(shipsim_wrap_pi(f->value.wind.apparent_direction - r->value.wind.apparent_direction),
         offset);
    NEAR(shipsim_wrap_pi(f->value.wind.true_direction - r->value.wind.true_direction), offset);
    NEAR(f->value.wind.apparent_speed, r->value.wind.apparent_speed);
    NEAR(f->value.wind.true_speed, r->value.wind.true_speed);
    assert_int_equal(f->quality, SHIPSIM_QUALITY_NORMAL);
    break;
  default:
    fail();
  }
}

static void test_session_new_faults(void **state)
{
  (void)state;
  static const new_fault_case cases[] = {
      {SHIPSIM_FAULT_GNSS_DRIFT, SHIPSIM_SENSOR_GNSS, SHIPSIM_SENSOR_FAULT_DRIFT, 0.5},
      {SHIPSIM_FAULT_GYRO_DROPOUT, SHIPSIM_SENSOR_GYRO, SHIPSIM_SENSOR_FAULT_DROPOUT, 0.0},
      {SHIPSIM_FAULT_GYRO_JUMP, SHIPSIM_SENSOR_GYRO, SHIPSIM_SENSOR_FAULT_JUMP, 10.0 * SHIPSIM_DEG},
      {SHIPSIM_FAULT_MRU_FREEZE, SHIPSIM_SENSOR_MRU, SHIPSIM_SENSOR_FAULT_FREEZE, 0.0},
      {SHIPSIM_FAULT_MRU_DRIFT, SHIPSIM_SENSOR_MRU, SHIPSIM_SENSOR_FAULT_DRIFT, 0.1 * SHIPSIM_DEG},
      {SHIPSIM_FAULT_MRU_JUMP, SHIPSIM_SENSOR_MRU, SHIPSIM_SENSOR_FAULT_JUMP, 2.0 * SHIPSIM_DEG},
      {SHIPSIM_FAULT_WIND_SENSOR_FREEZE, SHIPSIM_SENSOR_WIND, SHIPSIM_SENSOR_FAULT_FREEZE, 0.0},
      {SHIPSIM_FAULT_WIND_SENSOR_DRIFT, SHIPSIM_SENSOR_WIND, SHIPSIM_SENSOR_FAULT_DRIFT,
       1.0 * SHIPSIM_DEG},
      {SHIPSIM_FAULT_WIND_SENSOR_JUMP, SHIPSIM_SENSOR_WIND, SHIPSIM_SENSOR_FAULT_JUMP,
       -20.0 * SHIPSIM_DEG},
  };
  quiet_session f, r;
  quiet_start(&f, false);
  quiet_start(&r, false);
  quiet_run(&f, 2.0);
  quiet_run(&r, 2.0);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const new_fault_case *c = &cases[i];
    const shipsim_sensor_sample before = f.last[c->sensor];
    assert_int_equal(before.fault, SHIPSIM_SENSOR_FAULT_NONE);
    const int64_t t0 = shipsim_session_time_ns(f.s);
    quiet_fault(&f, c->kind, c->value, true);
    assert_int_equal(shipsim_session_fault_count(f.s), 1);
    double direction = 99.0;
    for (int half = 0; half < 2; half++) {
      quiet_run(&f, 5.0);
      quiet_run(&r, 5.0);
      const shipsim_sensor_sample *a = &f.last[c->sensor];
      check_effect(c, a, &r.last[c->sensor], &before, (double)(a->time_ns - t0) * 1e-9,
                   &direction);
    }
    /* cleared, the sensor reads as its twin again at once: a drift's error is back to 0,
     * as after a sensor reset */
    quiet_fault(&f, c->kind, 0.0, false);
    quiet_run(&f, 1.0);
    quiet_run(&r, 1.0);
    same_reading(&f.last[c->sensor], &r.last[c->sensor]);
    assert_int_equal(f.last[c->sensor].quality, r.last[c->sensor].quality);
    assert_int_equal(f.last[c->sensor].fault, SHIPSIM_SENSOR_FAULT_NONE);
  }
  shipsim_session_destroy(&f.s);
  shipsim_session_destroy(&r.s);
}

/* With the default noise: the same seed and faults give the same readings, and a GNSS
 * drift of 0.5 m/s is 5 m +- the noise after 10 s (white 0.15 m per axis on each of the
 * two readings, the 300 s bias nearly common: 1 m is more than 4 sigma). */
static void test_session_fault_noise(void **state)
{
  (void)state;
  quiet_session a, b, healthy;
  quiet_start(&a, true);
  quiet_start(&b, true);
  quiet_start(&healthy, true);
  quiet_run(&a, 1.0);
  quiet_run(&b, 1.0);
  quiet_run(&healthy, 1.0);
  const int64_t t0 = shipsim_session_time_ns(a.s);
  quiet_fault(&a, SHIPSIM_FAULT_GNSS_DRIFT, 0.5, true);
  quiet_fault(&b, SHIPSIM_FAULT_GNSS_DRIFT, 0.5, true);
  quiet_fault(&a, SHIPSIM_FAULT_WIND_SENSOR_JUMP, 30.0 * SHIPSIM_DEG, true);
  quiet_fault(&b, SHIPSIM_FAULT_WIND_SENSOR_JUMP, 30.0 * SHIPSIM_DEG, true);
  quiet_run(&a, 10.0);
  quiet_run(&b, 10.0);
  quiet_run(&healthy, 10.0);
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++) {
    assert_true(a.last[k].time_ns == b.last[k].time_ns);
    same_reading(&a.last[k], &b.last[k]);
  }
  const shipsim_sensor_sample *g = &a.last[SHIPSIM_SENSOR_GNSS];
  const double off = hypot(g->value.gnss.north - healthy.last[SHIPSIM_SENSOR_GNSS].value.gnss.north,
                           g->value.gnss.east - healthy.last[SHIPSIM_SENSOR_GNSS].value.gnss.east);
  assert_true(fabs(off - 0.5 * (double)(g->time_ns - t0) * 1e-9) < 1.0);
  /* wind direction noise 2 deg on each reading: 30 deg +- 12 (more than 4 sigma) */
  const double jump = shipsim_wrap_pi(a.last[SHIPSIM_SENSOR_WIND].value.wind.apparent_direction -
                                      healthy.last[SHIPSIM_SENSOR_WIND].value.wind.apparent_direction);
  assert_true(fabs(jump - 30.0 * SHIPSIM_DEG) < 12.0 * SHIPSIM_DEG);
  shipsim_session_destroy(&a.s);
  shipsim_session_destroy(&b.s);
  shipsim_session_destroy(&healthy.s);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rng),
      cmocka_unit_test(test_rates_and_latency),
      cmocka_unit_test(test_noise_and_determinism),
      cmocka_unit_test(test_wind_and_mru),
      cmocka_unit_test(test_faults),
      cmocka_unit_test(test_config_check),
      cmocka_unit_test(test_session_sensors),
      cmocka_unit_test(test_session_new_faults),
      cmocka_unit_test(test_session_fault_noise),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
