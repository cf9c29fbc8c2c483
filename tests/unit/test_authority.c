/*
 * test_authority.c — control authority in the session, without DDS (shipsim/authority.h):
 *   - orders from a station that does not hold the group are refused (no_authority),
 *     counted, and change nothing; the timeline needs no control;
 *   - request / release, a group held by another is not taken, a request is whole;
 *   - the instructor grants, revokes and overrides; other stations may not;
 *   - a holder that falls silent loses control with an alarm, cleared on the next take;
 *   - handover keeps the orders in force;
 *   - bad requests: unknown vessel or group, release of what one does not hold, a grant
 *     to nobody or to an unknown station.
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
#include "shipsim/scalar_math.h"
#include "shipsim/session.h"
#include "test_assert.h"
#include "test_support.h"

typedef struct fixture {
  test_scenario scenario;
  shipsim_session *session;
  uint64_t id;
} fixture;

static int setup(void **state)
{
  static fixture f;
  memset(&f, 0, sizeof f);
  f.session = test_session_start(&f.scenario);
  test_station_join(f.session, "helm-1", "helm", "origin-of-helm-1", 0.0);
  test_station_join(f.session, "helm-2", "helm", "origin-of-helm-2", 0.0);
  test_station_join(f.session, "teacher", "instructor", "origin-of-teacher", 0.0);
  test_drain_events(f.session);
  *state = &f;
  return 0;
}

static int teardown(void **state)
{
  fixture *f = *state;
  shipsim_session_destroy(&f->session);
  return 0;
}

static int control(fixture *f, const char *station, shipsim_control_action action,
                   const char *group, const char *target, shipsim_refusal *why)
{
  shipsim_control_request r = {.vessel_id = "ownship", .station_id = station,
                               .command_id = ++f->id, .action = action, .group = group,
                               .target_station = target};
  return shipsim_session_control(f->session, &r, "ControlRequest", why);
}

static int rudder(fixture *f, const char *station, double angle, shipsim_refusal *why)
{
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = station;
  o.command_id = ++f->id;
  o.steering_valid = true;
  o.rudder_order = angle;
  return shipsim_session_apply_helm(f->session, &o, "HelmCommand", why);
}

static const char *holder(const fixture *f, const char *group)
{
  static shipsim_authority_holder holders[SHIPSIM_MAX_GROUPS];
  unsigned n = shipsim_session_authority(f->session, 0, holders);
  for (unsigned i = 0; i < n; i++)
    if (strcmp(holders[i].group, group) == 0)
      return holders[i].station_id;
  fail_msg("no group %s", group);
  return NULL;
}

static double rudder_order_in_force(const fixture *f)
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  return st.actuators.rudders[0].order;
}

/* The next event of `kind` with `code`, skipping others; fails if there is none. */
static shipsim_event expect_event(fixture *f, shipsim_event_kind kind, const char *code)
{
  shipsim_event e;
  while (shipsim_session_pop_event(f->session, &e))
    if (e.kind == kind && strcmp(e.code, code) == 0)
      return e;
  fail_msg("no event of kind %d code %s", (int)kind, code);
  return e;
}

static void test_groups_listed(void **state)
{
  fixture *f = *state;
  shipsim_authority_holder holders[SHIPSIM_MAX_GROUPS];
  assert_int_equal(shipsim_session_authority(f->session, 0, holders), 2);
  assert_string_equal(holders[0].group, "steering");
  assert_string_equal(holders[1].group, "propulsor:0");
  assert_string_equal(holders[0].station_id, "");
  assert_int_equal(shipsim_session_authority(f->session, 7, holders), 0);
}

static void test_no_authority(void **state)
{
  fixture *f = *state;
  shipsim_session_counters before, after;
  shipsim_session_counters_get(f->session, &before);
  shipsim_refusal why;
  assert_int_equal(rudder(f, "helm-1", 10 * SHIPSIM_DEG, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NO_AUTHORITY);
  assert_string_equal(why.field, "station_id");
  assert_non_null(strstr(why.text, "nobody holds steering"));
  shipsim_session_counters_get(f->session, &after);
  assert_int_equal(after.refused_by_code[SHIPSIM_REFUSAL_NO_AUTHORITY],
                   before.refused_by_code[SHIPSIM_REFUSAL_NO_AUTHORITY] + 1);
  assert_near(rudder_order_in_force(f), 0.0, 0.0);
  shipsim_event e = expect_event(f, SHIPSIM_EVENT_REFUSED, "no_authority");
  assert_string_equal(e.station_id, "helm-1");
  assert_int_equal(e.command_id, f->id);
  /* the timeline is the exercise's author: it needs no control */
  assert_int_equal(rudder(f, "timeline", 3 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  assert_near(rudder_order_in_force(f), 3 * SHIPSIM_DEG, 1e-15);
  /* holding steering does not give the engine: a mixed order is refused whole */
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, "steering", NULL, NULL),
                   SHIPSIM_OK);
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = "helm-1";
  o.command_id = ++f->id;
  o.steering_valid = true;
  o.rudder_order = 7 * SHIPSIM_DEG;
  o.engine_count = 1;
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .use_telegraph = true, .telegraph_step = 0};
  assert_int_equal(shipsim_session_apply_helm(f->session, &o, "HelmCommand", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NO_AUTHORITY);
  assert_non_null(strstr(why.text, "propulsor:0"));
  assert_near(rudder_order_in_force(f), 3 * SHIPSIM_DEG, 1e-15);
  shipsim_thruster_order t;
  memset(&t, 0, sizeof t);
  t.vessel_id = "ownship";
  t.station_id = "helm-1";
  t.command_id = ++f->id;
  t.propulsor_count = 1;
  t.propulsors[0].rpm = 10.0;
  assert_int_equal(shipsim_session_apply_thrusters(f->session, &t, "ThrusterCommand", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NO_AUTHORITY);
}

static void test_request_and_release(void **state)
{
  fixture *f = *state;
  uint64_t generation = shipsim_session_authority_generation(f->session);
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, "steering", NULL, NULL),
                   SHIPSIM_OK);
  assert_string_equal(holder(f, "steering"), "helm-1");
  assert_string_equal(holder(f, "propulsor:0"), "");
  assert_true(shipsim_session_authority_generation(f->session) > generation);
  shipsim_event e = expect_event(f, SHIPSIM_EVENT_NOTICE, "control");
  assert_string_equal(e.station_id, "helm-1");
  e = expect_event(f, SHIPSIM_EVENT_ACK, "applied");
  assert_int_equal(e.command_id, f->id);
  /* asking again for what one holds is fine */
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, "all", NULL, NULL), SHIPSIM_OK);
  assert_string_equal(holder(f, "propulsor:0"), "helm-1");
  assert_int_equal(rudder(f, "helm-1", 10 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  /* another station does not get a group that is held, not even part of "all" */
  shipsim_refusal why;
  assert_int_equal(control(f, "helm-2", SHIPSIM_CONTROL_REQUEST, "all", NULL, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NO_AUTHORITY);
  assert_string_equal(why.field, "group");
  assert_non_null(strstr(why.text, "helm-1"));
  assert_string_equal(holder(f, "steering"), "helm-1");
  assert_int_equal(rudder(f, "helm-2", -10 * SHIPSIM_DEG, &why), SHIPSIM_E_REFUSED);
  assert_near(rudder_order_in_force(f), 10 * SHIPSIM_DEG, 1e-15);
  /* release: free again, the order in force stays */
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_RELEASE, "steering", NULL, NULL),
                   SHIPSIM_OK);
  assert_string_equal(holder(f, "steering"), "");
  assert_string_equal(holder(f, "propulsor:0"), "helm-1");
  assert_near(rudder_order_in_force(f), 10 * SHIPSIM_DEG, 1e-15);
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_RELEASE, "steering", NULL, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_STATE);
  /* the other station now gets it and starts from the order in force */
  assert_int_equal(control(f, "helm-2", SHIPSIM_CONTROL_REQUEST, "steering", NULL, NULL),
                   SHIPSIM_OK);
  for (int k = 0; k < 100; k++)
    assert_int_equal(shipsim_session_step(f->session), SHIPSIM_OK);
  assert_near(rudder_order_in_force(f), 10 * SHIPSIM_DEG, 1e-15);
  assert_int_equal(rudder(f, "helm-2", -5 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  assert_near(rudder_order_in_force(f), -5 * SHIPSIM_DEG, 1e-15);
}

static void test_instructor(void **state)
{
  fixture *f = *state;
  shipsim_refusal why;
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, "all", NULL, NULL), SHIPSIM_OK);
  assert_int_equal(rudder(f, "helm-1", 10 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  /* a helm may not grant, revoke or override */
  assert_int_equal(control(f, "helm-2", SHIPSIM_CONTROL_GRANT, "steering", "helm-2", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NO_AUTHORITY);
  assert_string_equal(why.field, "action");
  assert_int_equal(control(f, "helm-2", SHIPSIM_CONTROL_OVERRIDE, "steering", NULL, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(control(f, "helm-2", SHIPSIM_CONTROL_REVOKE, "steering", NULL, &why),
                   SHIPSIM_E_REFUSED);
  assert_string_equal(holder(f, "steering"), "helm-1");
  /* the instructor grants steering to helm-2 */
  assert_int_equal(control(f, "teacher", SHIPSIM_CONTROL_GRANT, "steering", "helm-2", NULL),
                   SHIPSIM_OK);
  assert_string_equal(holder(f, "steering"), "helm-2");
  assert_string_equal(holder(f, "propulsor:0"), "helm-1");
  assert_near(rudder_order_in_force(f), 10 * SHIPSIM_DEG, 1e-15);
  assert_int_equal(rudder(f, "helm-1", 0.0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(rudder(f, "helm-2", 2 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  /* grants to nobody or to a stranger are refused */
  assert_int_equal(control(f, "teacher", SHIPSIM_CONTROL_GRANT, "steering", "", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_MALFORMED);
  assert_string_equal(why.field, "target_station");
  assert_int_equal(control(f, "teacher", SHIPSIM_CONTROL_GRANT, "steering", "ghost", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_UNKNOWN_STATION);
  /* override: the instructor takes it; revoke: nobody has it */
  assert_int_equal(control(f, "teacher", SHIPSIM_CONTROL_OVERRIDE, "all", NULL, NULL), SHIPSIM_OK);
  assert_string_equal(holder(f, "steering"), "teacher");
  assert_string_equal(holder(f, "propulsor:0"), "teacher");
  assert_int_equal(rudder(f, "teacher", -3 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  assert_int_equal(control(f, "teacher", SHIPSIM_CONTROL_REVOKE, "propulsors", NULL, NULL),
                   SHIPSIM_OK);
  assert_string_equal(holder(f, "propulsor:0"), "");
  assert_string_equal(holder(f, "steering"), "teacher");
  assert_near(rudder_order_in_force(f), -3 * SHIPSIM_DEG, 1e-15);
}

static void test_station_lost(void **state)
{
  fixture *f = *state;
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, "all", NULL, NULL), SHIPSIM_OK);
  assert_int_equal(rudder(f, "helm-1", 10 * SHIPSIM_DEG, NULL), SHIPSIM_OK);
  test_drain_events(f->session);
  test_station_join(f->session, "helm-2", "helm", "origin-of-helm-2", 2.5);
  test_station_join(f->session, "teacher", "instructor", "origin-of-teacher", 2.5);
  shipsim_session_expire_stations(f->session, 2.9, 3.0);
  assert_string_equal(holder(f, "steering"), "helm-1"); /* not yet */
  shipsim_session_expire_stations(f->session, 3.1, 3.0);
  assert_string_equal(holder(f, "steering"), "");
  assert_string_equal(holder(f, "propulsor:0"), "");
  shipsim_event e = expect_event(f, SHIPSIM_EVENT_ALARM, "control_lost");
  assert_int_equal(e.severity, SHIPSIM_SEVERITY_ALARM);
  assert_string_equal(e.station_id, "helm-1");
  assert_near(rudder_order_in_force(f), 10 * SHIPSIM_DEG, 1e-15);
  /* back with a heartbeat, it has to ask again; the alarm clears when a group is taken */
  test_station_join(f->session, "helm-1", "helm", "origin-of-helm-1", 3.2);
  shipsim_refusal why;
  assert_int_equal(rudder(f, "helm-1", 0.0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NO_AUTHORITY);
  test_drain_events(f->session);
  assert_int_equal(control(f, "helm-2", SHIPSIM_CONTROL_REQUEST, "steering", NULL, NULL),
                   SHIPSIM_OK);
  e = expect_event(f, SHIPSIM_EVENT_ALARM_CLEARED, "control_lost");
  assert_string_equal(e.field, "steering");
}

static void test_station_left(void **state)
{
  fixture *f = *state;
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, "all", NULL, NULL), SHIPSIM_OK);
  test_drain_events(f->session);
  shipsim_session_station_left(f->session, "helm-1");
  assert_false(shipsim_session_find_station(f->session, "helm-1")->alive);
  assert_string_equal(holder(f, "steering"), "");
  shipsim_event e;
  bool left = false, alarm = false;
  while (shipsim_session_pop_event(f->session, &e)) {
    left |= e.kind == SHIPSIM_EVENT_NOTICE && strcmp(e.code, "left") == 0;
    alarm |= e.kind == SHIPSIM_EVENT_ALARM;
  }
  assert_true(left);
  assert_false(alarm);
  /* the id is free for a new process at once */
  test_station_join(f->session, "helm-1", "", "another process", 0.5);
}

static void test_bad_requests(void **state)
{
  fixture *f = *state;
  shipsim_refusal why;
  static const struct {
    const char *group;
    shipsim_refusal_code code;
  } groups[] = {{"", SHIPSIM_REFUSAL_MALFORMED},
                {"rudder", SHIPSIM_REFUSAL_MALFORMED},
                {"propulsor:", SHIPSIM_REFUSAL_MALFORMED},
                {"propulsor:x", SHIPSIM_REFUSAL_MALFORMED},
                {"propulsor:1", SHIPSIM_REFUSAL_OUT_OF_RANGE},
                {"propulsor:99999999999", SHIPSIM_REFUSAL_MALFORMED}};
  for (size_t i = 0; i < sizeof groups / sizeof groups[0]; i++) {
    assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_REQUEST, groups[i].group, NULL, &why),
                     SHIPSIM_E_REFUSED);
    assert_int_equal(why.code, groups[i].code);
    assert_string_equal(why.field, "group");
  }
  shipsim_control_request r = {.vessel_id = "nobody", .station_id = "helm-1", .command_id = 9,
                               .action = SHIPSIM_CONTROL_REQUEST, .group = "all"};
  assert_int_equal(shipsim_session_control(f->session, &r, "ControlRequest", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_UNKNOWN_VESSEL);
  r.vessel_id = "ownship";
  r.station_id = "ghost";
  assert_int_equal(shipsim_session_control(f->session, &r, "ControlRequest", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_UNKNOWN_STATION);
  r.station_id = "timeline";
  assert_int_equal(shipsim_session_control(f->session, &r, "ControlRequest", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_MALFORMED);
  r.station_id = "helm-1";
  r.action = (shipsim_control_action)42;
  assert_int_equal(shipsim_session_control(f->session, &r, "ControlRequest", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_MALFORMED);
  assert_int_equal(control(f, "helm-1", SHIPSIM_CONTROL_RELEASE, "all", NULL, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_STATE);
  /* none of it gave anybody anything */
  assert_string_equal(holder(f, "steering"), "");
  assert_string_equal(holder(f, "propulsor:0"), "");
  shipsim_session_counters c;
  shipsim_session_counters_get(f->session, &c);
  assert_int_equal(c.commands_refused, 11);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_groups_listed, setup, teardown),
      cmocka_unit_test_setup_teardown(test_no_authority, setup, teardown),
      cmocka_unit_test_setup_teardown(test_request_and_release, setup, teardown),
      cmocka_unit_test_setup_teardown(test_instructor, setup, teardown),
      cmocka_unit_test_setup_teardown(test_station_lost, setup, teardown),
      cmocka_unit_test_setup_teardown(test_station_left, setup, teardown),
      cmocka_unit_test_setup_teardown(test_bad_requests, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
