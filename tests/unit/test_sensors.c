/*
 * test_sensors.c — the server's sensor models (shipsim/sensors.h), without DDS:
 *   - the generator is reproducible and its normals have mean 0 and variance 1;
 *   - each sensor outputs at its rate, GNSS readings leave after their latency;
 *   - readings are the truth plus noise of the configured size; same seed, same noise;
 *   - the wind sensor's apparent and true wind on a moving ship; the MRU's specific force;
 *   - every fault shows as docs/sensors.md says (dropout INVALID, freeze repeats, drift
 *     grows, jump DEGRADED) and clearing it restores the sensor;
 *   - the session queues readings every tick, and the instructor's sensor faults (the
 *     session's fault table) reach the sensors; a sensor the vessel lacks is refused.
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
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
