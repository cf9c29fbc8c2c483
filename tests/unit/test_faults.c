/*
 * test_faults.c — injected faults acting on the actuators, without DDS (shipsim/faults.h),
 * on the test vessel (rudder 35 deg at 2.32 deg/s, shaft -120..150 rpm at 10 rpm/s):
 *   - rudder jam: the rudder stays, orders are kept, cleared it moves on at full rate;
 *   - steering-gear pump: half rate (or the factor given);
 *   - engine trip: the shaft runs down at its rate whatever is ordered;
 *   - thruster failure: no thrust at once;
 *   - sensor faults are stored for the sensor models; bad orders are refused;
 *   - a reset clears them all.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/authority.h"
#include "shipsim/faults.h"
#include "shipsim/scalar_math.h"
#include "shipsim/session.h"
#include "test_assert.h"
#include "test_support.h"

#define TICKS_PER_S 50

typedef struct fixture {
  test_scenario scenario;
  shipsim_session *session;
} fixture;

static int setup(void **state)
{
  static fixture f;
  memset(&f, 0, sizeof f);
  f.session = test_session_start(&f.scenario);
  *state = &f;
  return 0;
}

static int teardown(void **state)
{
  fixture *f = *state;
  shipsim_session_destroy(&f->session);
  return 0;
}

static shipsim_vessel_state now(const fixture *f)
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  return st;
}

static void run(fixture *f, double seconds)
{
  for (int k = 0; k < (int)lround(seconds * TICKS_PER_S); k++)
    assert_int_equal(shipsim_session_step(f->session), SHIPSIM_OK);
}

/* Orders from the timeline, which needs no control. */
static void rudder(fixture *f, double angle)
{
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = "timeline";
  o.steering_valid = true;
  o.rudder_order = angle;
  assert_int_equal(shipsim_session_apply_helm(f->session, &o, "test", NULL), SHIPSIM_OK);
}

static void rpm(fixture *f, double value)
{
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = "timeline";
  o.engine_count = 1;
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .rpm = value};
  assert_int_equal(shipsim_session_apply_helm(f->session, &o, "test", NULL), SHIPSIM_OK);
}

static int fault(fixture *f, bool inject, shipsim_fault_kind kind, unsigned target, double value,
                 shipsim_refusal *why)
{
  shipsim_fault_order o = {.vessel_id = "", .kind = kind, .target = target, .value = value};
  char text[256];
  return inject ? shipsim_session_inject_fault(f->session, &o, text, sizeof text, why)
                : shipsim_session_clear_fault(f->session, &o, text, sizeof text, why);
}

static bool has_event(fixture *f, shipsim_event_kind kind, const char *code)
{
  shipsim_event e;
  bool found = false;
  while (shipsim_session_pop_event(f->session, &e))
    found |= e.kind == kind && strcmp(e.code, code) == 0;
  return found;
}

static void test_rudder_jam(void **state)
{
  fixture *f = *state;
  rudder(f, 20 * SHIPSIM_DEG);
  run(f, 2.0);
  const double jammed_at = now(f).actuators.rudders[0].angle;
  assert_near(jammed_at, 4.64 * SHIPSIM_DEG, 1e-9);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_RUDDER_JAM, 0, 0.0, NULL), SHIPSIM_OK);
  assert_true(has_event(f, SHIPSIM_EVENT_ALARM, "fault"));
  run(f, 3.0);
  rudder(f, -10 * SHIPSIM_DEG);
  run(f, 3.0);
  shipsim_vessel_state st = now(f);
  assert_near(st.actuators.rudders[0].angle, jammed_at, 0.0);
  assert_true(st.actuators.rudders[0].failed);
  assert_near(st.actuators.rudders[0].order, -10 * SHIPSIM_DEG, 1e-15); /* the order is kept */
  assert_int_equal(fault(f, false, SHIPSIM_FAULT_RUDDER_JAM, 0, 0.0, NULL), SHIPSIM_OK);
  assert_true(has_event(f, SHIPSIM_EVENT_ALARM_CLEARED, "fault"));
  assert_false(now(f).actuators.rudders[0].failed);
  run(f, 1.0);
  assert_near(now(f).actuators.rudders[0].angle, jammed_at - 2.32 * SHIPSIM_DEG, 1e-9);
}

static void test_steering_pump(void **state)
{
  fixture *f = *state;
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_STEERING_PUMP, 0, 0.0, NULL), SHIPSIM_OK);
  assert_int_equal(shipsim_session_fault_count(f->session), 1);
  assert_near(shipsim_session_fault(f->session, 0)->value, 0.5, 0.0);
  rudder(f, 20 * SHIPSIM_DEG);
  run(f, 2.0);
  assert_near(now(f).actuators.rudders[0].angle, 2.32 * SHIPSIM_DEG, 1e-9); /* half of 4.64 */
  assert_true(now(f).actuators.rudders[0].failed);
  /* a second injection updates the factor */
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_STEERING_PUMP, 0, 0.25, NULL), SHIPSIM_OK);
  assert_int_equal(shipsim_session_fault_count(f->session), 1);
  run(f, 2.0);
  assert_near(now(f).actuators.rudders[0].angle, (2.32 + 1.16) * SHIPSIM_DEG, 1e-9);
  assert_int_equal(fault(f, false, SHIPSIM_FAULT_STEERING_PUMP, 0, 0.0, NULL), SHIPSIM_OK);
  run(f, 1.0);
  assert_near(now(f).actuators.rudders[0].angle, (2.32 + 1.16 + 2.32) * SHIPSIM_DEG, 1e-9);
}

static void test_engine_trip(void **state)
{
  fixture *f = *state;
  assert_near(now(f).actuators.propulsors[0].rpm, 120.0, 1e-12);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_ENGINE_TRIP, 0, 0.0, NULL), SHIPSIM_OK);
  run(f, 1.0);
  assert_near(now(f).actuators.propulsors[0].rpm, 110.0, 1e-9); /* runs down at 10 rpm/s */
  rpm(f, 150.0);                                                 /* the order does nothing */
  run(f, 2.0);
  shipsim_vessel_state st = now(f);
  assert_near(st.actuators.propulsors[0].rpm, 90.0, 1e-9);
  assert_near(st.actuators.propulsors[0].rpm_order, 150.0, 0.0);
  assert_true(st.actuators.propulsors[0].failed);
  run(f, 20.0);
  assert_near(now(f).actuators.propulsors[0].rpm, 0.0, 0.0);
  assert_int_equal(fault(f, false, SHIPSIM_FAULT_ENGINE_TRIP, 0, 0.0, NULL), SHIPSIM_OK);
  run(f, 1.0);
  assert_near(now(f).actuators.propulsors[0].rpm, 10.0, 1e-9); /* back up towards 150 */
}

static void test_thruster_failure(void **state)
{
  fixture *f = *state;
  assert_true(fabs(now(f).actuators.propulsors[0].thrust) > 1e4);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_THRUSTER_FAILURE, 0, 0.0, NULL), SHIPSIM_OK);
  run(f, 1.0 / TICKS_PER_S);
  shipsim_vessel_state st = now(f);
  assert_near(st.actuators.propulsors[0].rpm, 0.0, 0.0);
  assert_near(st.actuators.propulsors[0].thrust, 0.0, 0.0);
  run(f, 5.0);
  assert_near(now(f).actuators.propulsors[0].thrust, 0.0, 0.0);
}

static void test_sensor_faults_and_refusals(void **state)
{
  fixture *f = *state;
  shipsim_refusal why;
  /* the test vessel has the default sensors: one of each kind (shipsim/sensors.h) */
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_GYRO_DRIFT, 0, 0.001, NULL), SHIPSIM_OK);
  const shipsim_fault *found =
      shipsim_session_find_fault(f->session, "ownship", SHIPSIM_FAULT_GYRO_DRIFT, 0);
  assert_non_null(found);
  assert_near(found->value, 0.001, 0.0);
  assert_null(shipsim_session_find_fault(f->session, "ownship", SHIPSIM_FAULT_GYRO_DRIFT, 1));
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_GNSS_DROPOUT, 1, 0.0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_OUT_OF_RANGE);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_RUDDER_JAM, 1, 0.0, &why), SHIPSIM_E_REFUSED);
  assert_string_equal(why.field, "fault.target");
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_ENGINE_TRIP, 1, 0.0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_GNSS_JUMP, 0, NAN, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NOT_FINITE);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_STEERING_PUMP, 0, 1.5, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_OUT_OF_RANGE);
  assert_int_equal(fault(f, true, (shipsim_fault_kind)99, 0, 0.0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_MALFORMED);
  assert_int_equal(fault(f, false, SHIPSIM_FAULT_RUDDER_JAM, 0, 0.0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_STATE);
  shipsim_fault_order o = {.vessel_id = "nobody", .kind = SHIPSIM_FAULT_RUDDER_JAM};
  char text[256];
  assert_int_equal(shipsim_session_inject_fault(f->session, &o, text, sizeof text, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_UNKNOWN_VESSEL);
  assert_int_equal(shipsim_session_fault_count(f->session), 1);
  assert_string_equal(shipsim_fault_kind_name(SHIPSIM_FAULT_WIND_SENSOR_DROPOUT),
                      "wind_sensor_dropout");
  /* the kinds appended later keep the first eleven's values, and every kind has a name */
  assert_int_equal(SHIPSIM_FAULT_WIND_SENSOR_DROPOUT, 10);
  assert_int_equal(SHIPSIM_FAULT_GNSS_DRIFT, 11);
  assert_int_equal(SHIPSIM_FAULT_WIND_SENSOR_JUMP, 19);
  for (int k = 0; k < SHIPSIM_FAULT_KIND_COUNT; k++)
    assert_string_not_equal(shipsim_fault_kind_name((shipsim_fault_kind)k), "unknown");
  assert_string_equal(shipsim_fault_kind_name(SHIPSIM_FAULT_GNSS_DRIFT), "gnss_drift");
  assert_string_equal(shipsim_fault_kind_name(SHIPSIM_FAULT_MRU_FREEZE), "mru_freeze");
  assert_string_equal(shipsim_fault_kind_name(SHIPSIM_FAULT_WIND_SENSOR_JUMP),
                      "wind_sensor_jump");
}

static void test_reset_clears(void **state)
{
  fixture *f = *state;
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_RUDDER_JAM, 0, 0.0, NULL), SHIPSIM_OK);
  assert_int_equal(fault(f, true, SHIPSIM_FAULT_GNSS_FREEZE, 0, 0.0, NULL), SHIPSIM_OK);
  run(f, 1.0);
  has_event(f, SHIPSIM_EVENT_ALARM, "fault");
  assert_int_equal(shipsim_session_reset(f->session), SHIPSIM_OK);
  assert_int_equal(shipsim_session_fault_count(f->session), 0);
  assert_true(has_event(f, SHIPSIM_EVENT_ALARM_CLEARED, "fault"));
  assert_false(now(f).actuators.rudders[0].failed);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_rudder_jam, setup, teardown),
      cmocka_unit_test_setup_teardown(test_steering_pump, setup, teardown),
      cmocka_unit_test_setup_teardown(test_engine_trip, setup, teardown),
      cmocka_unit_test_setup_teardown(test_thruster_failure, setup, teardown),
      cmocka_unit_test_setup_teardown(test_sensor_faults_and_refusals, setup, teardown),
      cmocka_unit_test_setup_teardown(test_reset_clears, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
