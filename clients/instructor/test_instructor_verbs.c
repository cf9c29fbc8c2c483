/* test_instructor_verbs.c — shipsim-instructor's command line as verbs, without DDS. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "instructor.h"
#include "shipsim/scalar_math.h"

static int parse(instructor_verb *v, char *error, const char *a, const char *b, const char *c,
                 const char *d, const char *e)
{
  char *argv[5] = {(char *)a, (char *)b, (char *)c, (char *)d, (char *)e};
  int argc = 0;
  while (argc < 5 && argv[argc] != NULL)
    argc++;
  return instructor_parse(argc, argv, v, error, 256);
}

static void test_verbs(void **state)
{
  (void)state;
  instructor_verb v;
  char error[256];
  assert_int_equal(parse(&v, error, "pause", NULL, NULL, NULL, NULL), 0);
  assert_int_equal(v.action, INSTRUCTOR_SIM_PAUSE);
  assert_int_equal(parse(&v, error, "step", NULL, NULL, NULL, NULL), 0);
  assert_int_equal(v.step_count, 1);
  assert_int_equal(parse(&v, error, "step", "50", NULL, NULL, NULL), 0);
  assert_int_equal(v.step_count, 50);
  assert_int_equal(parse(&v, error, "time-scale", "4", NULL, NULL, NULL), 0);
  assert_true(v.time_scale == 4.0);
  assert_int_equal(parse(&v, error, "load", "harbour", NULL, NULL, NULL), 0);
  assert_string_equal(v.scenario, "harbour");
  assert_int_equal(parse(&v, error, "wind", "25kn", "300", "20", NULL), 0);
  assert_true(v.set_wind && !v.set_current);
  assert_true(fabs(v.wind_speed - 25 * 1852.0 / 3600.0) < 1e-12);
  assert_true(fabs(v.wind_direction - 300 * SHIPSIM_DEG) < 1e-12);
  assert_true(v.ramp_time == 20.0);
  assert_int_equal(parse(&v, error, "current", "1.5", "90", NULL, NULL), 0);
  assert_true(v.set_current && v.current_speed == 1.5 && v.ramp_time == 0.0);
  assert_int_equal(parse(&v, error, "sea", "2.5", "8", "270", NULL), 0);
  assert_true(v.set_sea && v.sea_hs == 2.5);
  assert_int_equal(parse(&v, error, "fault", "inject", "steering-pump", "0", "0.3"), 0);
  assert_int_equal(v.action, INSTRUCTOR_SIM_INJECT_FAULT);
  assert_int_equal(v.fault_kind, 1);
  assert_true(v.fault_value == 0.3);
  assert_int_equal(parse(&v, error, "fault", "inject", "gyro_drift", "1", "0.01"), 0);
  assert_true(fabs(v.fault_value - 0.01 * SHIPSIM_DEG) < 1e-15);
  /* the kinds appended to FaultKind later: their IDL values, angles typed in degrees */
  assert_int_equal(parse(&v, error, "fault", "inject", "gnss_drift", "0", "0.5"), 0);
  assert_int_equal(v.fault_kind, 11);
  assert_true(v.fault_value == 0.5);
  assert_int_equal(parse(&v, error, "fault", "inject", "gyro-dropout", "0", NULL), 0);
  assert_int_equal(v.fault_kind, 12);
  assert_int_equal(parse(&v, error, "fault", "inject", "gyro_jump", "0", "10"), 0);
  assert_int_equal(v.fault_kind, 13);
  assert_true(fabs(v.fault_value - 10 * SHIPSIM_DEG) < 1e-15);
  assert_int_equal(parse(&v, error, "fault", "inject", "mru_freeze", "0", NULL), 0);
  assert_int_equal(v.fault_kind, 14);
  assert_int_equal(parse(&v, error, "fault", "inject", "mru_drift", "0", "0.1"), 0);
  assert_int_equal(v.fault_kind, 15);
  assert_true(fabs(v.fault_value - 0.1 * SHIPSIM_DEG) < 1e-15);
  assert_int_equal(parse(&v, error, "fault", "inject", "mru_jump", "0", "2"), 0);
  assert_int_equal(v.fault_kind, 16);
  assert_true(fabs(v.fault_value - 2 * SHIPSIM_DEG) < 1e-15);
  assert_int_equal(parse(&v, error, "fault", "inject", "wind_sensor_freeze", "0", NULL), 0);
  assert_int_equal(v.fault_kind, 17);
  assert_int_equal(parse(&v, error, "fault", "inject", "wind_sensor_drift", "0", "1"), 0);
  assert_int_equal(v.fault_kind, 18);
  assert_true(fabs(v.fault_value - 1 * SHIPSIM_DEG) < 1e-15);
  assert_int_equal(parse(&v, error, "fault", "inject", "wind_sensor_jump", "0", "-20"), 0);
  assert_int_equal(v.fault_kind, 19);
  assert_true(fabs(v.fault_value + 20 * SHIPSIM_DEG) < 1e-15);
  assert_string_equal(instructor_fault_name(19), "wind_sensor_jump");
  assert_string_equal(instructor_fault_name(20), "?");
  assert_false(instructor_fault_in_degrees(6)); /* gnss_jump: metres */
  assert_int_equal(parse(&v, error, "fault", "clear", "engine_trip", "0", NULL), 0);
  assert_int_equal(v.action, INSTRUCTOR_SIM_CLEAR_FAULT);
  assert_int_equal(parse(&v, error, "grant", "steering", "helm-2", NULL, NULL), 0);
  assert_int_equal(v.kind, INSTRUCTOR_CONTROL);
  assert_int_equal(v.control_action, INSTRUCTOR_CONTROL_GRANT);
  assert_string_equal(v.target_station, "helm-2");
  assert_int_equal(parse(&v, error, "override", "all", NULL, NULL, NULL), 0);
  assert_int_equal(v.control_action, INSTRUCTOR_CONTROL_OVERRIDE);
  assert_int_equal(parse(&v, error, "stations", NULL, NULL, NULL, NULL), 0);
  assert_int_equal(v.kind, INSTRUCTOR_STATIONS);
  assert_int_equal(parse(&v, error, "watch", "--once", NULL, NULL, NULL), 0);
  assert_true(v.once);
}

static void test_bad_usage(void **state)
{
  (void)state;
  instructor_verb v;
  char error[256];
  assert_int_equal(parse(&v, error, "frobnicate", NULL, NULL, NULL, NULL), -1);
  assert_non_null(strstr(error, "unknown verb"));
  assert_int_equal(parse(&v, error, "step", "0", NULL, NULL, NULL), -1);
  assert_int_equal(parse(&v, error, "step", "1.5", NULL, NULL, NULL), -1);
  assert_int_equal(parse(&v, error, "time-scale", "fast", NULL, NULL, NULL), -1);
  assert_int_equal(parse(&v, error, "wind", "10", NULL, NULL, NULL), -1);
  assert_non_null(strstr(error, "usage"));
  assert_int_equal(parse(&v, error, "wind", "nan", "10", NULL, NULL), -1);
  assert_int_equal(parse(&v, error, "wind", "10", "400", NULL, NULL), -1);
  assert_int_equal(parse(&v, error, "fault", "inject", "rudder_melt", "0", NULL), -1);
  assert_int_equal(parse(&v, error, "fault", "clear", "rudder_jam", "0", "1"), -1);
  assert_int_equal(parse(&v, error, "grant", "steering", NULL, NULL, NULL), -1);
  assert_int_equal(parse(&v, error, "pause", "now", NULL, NULL, NULL), -1);
  assert_int_equal(instructor_parse(0, NULL, &v, error, sizeof error), -1);
}

int main(void)
{
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_verbs), cmocka_unit_test(test_bad_usage)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
