/*
 * test_session.c — the session's intake and clock, without DDS:
 *   - every kind of bad command is refused with its own code and field, counted, answered
 *     with a REFUSED event, and changes nothing;
 *   - a good command is applied and acknowledged;
 *   - stations: join notice, impersonation refused, silence expires them; one process may
 *     not fill the table (16 live stations per participant); refusals of unknown stations
 *     are counted but announced at most 16 per simulated second;
 *   - determinism: same scenario + same commands => bit-identical state; different
 *     commands => different state.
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
} fixture;

/* Give station `id` every actuator group of the own ship (commands need control). */
static void take_control(shipsim_session *s, const char *id)
{
  shipsim_control_request r = {.vessel_id = "ownship", .station_id = id, .command_id = 1,
                               .action = SHIPSIM_CONTROL_REQUEST, .group = "all"};
  assert_int_equal(shipsim_session_control(s, &r, "ControlRequest", NULL), SHIPSIM_OK);
}

static int setup(void **state)
{
  static fixture f;
  memset(&f, 0, sizeof f);
  f.session = test_session_start(&f.scenario);
  test_station_join(f.session, "helm-1", "helm", "hostA:1", 0.0);
  take_control(f.session, "helm-1");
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

static shipsim_helm_order rudder_order(double angle)
{
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = "helm-1";
  o.command_id = 1;
  o.steering_valid = true;
  o.steering_mode = SHIPSIM_STEERING_FOLLOW_UP;
  o.rudder_order = angle;
  return o;
}

static double rudder_order_in_force(const fixture *f)
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  return st.actuators.rudders[0].order;
}

static void expect_refused(fixture *f, const shipsim_helm_order *o, shipsim_refusal_code code,
                           const char *field)
{
  shipsim_session_counters before, after;
  shipsim_session_counters_get(f->session, &before);
  double order_before = rudder_order_in_force(f);
  shipsim_refusal why;
  assert_int_equal(shipsim_session_apply_helm(f->session, o, "HelmCommand", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, code);
  assert_string_equal(why.field, field);
  assert_true(strlen(why.text) > 10);
  shipsim_session_counters_get(f->session, &after);
  assert_int_equal(after.commands_refused, before.commands_refused + 1);
  assert_int_equal(after.refused_by_code[code], before.refused_by_code[code] + 1);
  assert_near(rudder_order_in_force(f), order_before, 0.0);
  shipsim_event e;
  assert_true(shipsim_session_pop_event(f->session, &e));
  assert_int_equal(e.kind, SHIPSIM_EVENT_REFUSED);
  assert_string_equal(e.code, shipsim_refusal_code_name(code));
  assert_string_equal(e.field, field);
  assert_string_equal(e.topic, "HelmCommand");
  assert_int_equal(e.command_id, o->command_id);
}

static void test_not_finite(void **state)
{
  fixture *f = *state;
  shipsim_helm_order o = rudder_order(NAN);
  expect_refused(f, &o, SHIPSIM_REFUSAL_NOT_FINITE, "rudder_order");
  o = rudder_order(INFINITY);
  expect_refused(f, &o, SHIPSIM_REFUSAL_NOT_FINITE, "rudder_order");
  o = rudder_order(0.0);
  o.engine_count = 1;
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .rpm = -INFINITY};
  expect_refused(f, &o, SHIPSIM_REFUSAL_NOT_FINITE, "engines[0].rpm");
}

static void test_out_of_range(void **state)
{
  fixture *f = *state;
  shipsim_helm_order o = rudder_order(36.0 * SHIPSIM_DEG);
  expect_refused(f, &o, SHIPSIM_REFUSAL_OUT_OF_RANGE, "rudder_order");
  o = rudder_order(0.0);
  o.engine_count = 1;
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .rpm = 151.0};
  expect_refused(f, &o, SHIPSIM_REFUSAL_OUT_OF_RANGE, "engines[0].rpm");
  o.engines[0] = (shipsim_engine_order){.propulsor = 3, .rpm = 10.0};
  expect_refused(f, &o, SHIPSIM_REFUSAL_OUT_OF_RANGE, "engines[0].propulsor");
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .use_telegraph = true, .telegraph_step = 7};
  expect_refused(f, &o, SHIPSIM_REFUSAL_OUT_OF_RANGE, "engines[0].telegraph_step");
  o = rudder_order(0.0);
  o.steering_mode = SHIPSIM_STEERING_NON_FOLLOW_UP;
  o.nfu_tiller = 2;
  expect_refused(f, &o, SHIPSIM_REFUSAL_OUT_OF_RANGE, "nfu_tiller");
  o = rudder_order(0.0);
  o.steering_mode = (shipsim_steering_mode)42;
  expect_refused(f, &o, SHIPSIM_REFUSAL_OUT_OF_RANGE, "steering_mode");
}

static void test_unknown_vessel_and_station(void **state)
{
  fixture *f = *state;
  shipsim_helm_order o = rudder_order(5.0 * SHIPSIM_DEG);
  o.vessel_id = "ghost";
  expect_refused(f, &o, SHIPSIM_REFUSAL_UNKNOWN_VESSEL, "vessel_id");
  o = rudder_order(5.0 * SHIPSIM_DEG);
  o.station_id = "nobody";
  expect_refused(f, &o, SHIPSIM_REFUSAL_UNKNOWN_STATION, "station_id");
  o.station_id = "";
  expect_refused(f, &o, SHIPSIM_REFUSAL_MALFORMED, "station_id");
}

static void test_all_or_nothing(void **state)
{
  fixture *f = *state;
  /* A good rudder order with a bad engine order: neither is applied. */
  shipsim_helm_order o = rudder_order(10.0 * SHIPSIM_DEG);
  o.engine_count = 1;
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .rpm = NAN};
  expect_refused(f, &o, SHIPSIM_REFUSAL_NOT_FINITE, "engines[0].rpm");
  assert_near(rudder_order_in_force(f), 0.0, 0.0);
}

static void test_good_command_applied(void **state)
{
  fixture *f = *state;
  shipsim_helm_order o = rudder_order(-15.0 * SHIPSIM_DEG);
  o.command_id = 42;
  o.engine_count = 1;
  o.engines[0] = (shipsim_engine_order){.propulsor = 0, .use_telegraph = true, .telegraph_step = -1};
  assert_int_equal(shipsim_session_apply_helm(f->session, &o, "HelmCommand", NULL), SHIPSIM_OK);
  assert_near(rudder_order_in_force(f), -15.0 * SHIPSIM_DEG, 1e-15);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  assert_near(st.actuators.propulsors[0].rpm_order, -60.0, 0.0);
  shipsim_event e;
  assert_true(shipsim_session_pop_event(f->session, &e));
  assert_int_equal(e.kind, SHIPSIM_EVENT_ACK);
  assert_int_equal(e.command_id, 42);
  assert_string_equal(e.station_id, "helm-1");
}

static void test_thruster_command_validation(void **state)
{
  fixture *f = *state;
  shipsim_thruster_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = "helm-1";
  o.propulsor_count = 1;
  o.propulsors[0] = (shipsim_propulsor_order){.propulsor = 0, .rpm = 500.0};
  shipsim_refusal why;
  assert_int_equal(shipsim_session_apply_thrusters(f->session, &o, "ThrusterCommand", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_OUT_OF_RANGE);
  assert_string_equal(why.field, "propulsors[0].rpm");
  o.propulsors[0] = (shipsim_propulsor_order){.propulsor = 0, .rpm = 50.0, .azimuth = NAN};
  assert_int_equal(shipsim_session_apply_thrusters(f->session, &o, "ThrusterCommand", &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NOT_FINITE);
  o.propulsors[0].azimuth = 0.0;
  assert_int_equal(shipsim_session_apply_thrusters(f->session, &o, "ThrusterCommand", &why),
                   SHIPSIM_OK);
}

static void test_stations(void **state)
{
  fixture *f = *state;
  shipsim_event e;
  test_station_join(f->session, "dp-1", "helm", "hostB:7", 10.0);
  assert_true(shipsim_session_pop_event(f->session, &e));
  assert_int_equal(e.kind, SHIPSIM_EVENT_NOTICE);
  assert_string_equal(e.code, "joined");
  assert_string_equal(e.station_id, "dp-1");
  /* Another process claiming a live id is refused. */
  shipsim_station st;
  memset(&st, 0, sizeof st);
  snprintf(st.station_id, sizeof st.station_id, "dp-1");
  snprintf(st.origin, sizeof st.origin, "hostC:9");
  shipsim_refusal why;
  assert_int_equal(shipsim_session_heartbeat(f->session, &st, 10.5, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_IMPERSONATION);
  assert_string_equal(shipsim_session_find_station(f->session, "dp-1")->origin, "hostB:7");
  /* Silence expires a station, with an alarm; its commands are then refused. */
  shipsim_session_expire_stations(f->session, 20.0, 3.0);
  assert_false(shipsim_session_find_station(f->session, "dp-1")->alive);
  bool alarm = false;
  while (shipsim_session_pop_event(f->session, &e))
    alarm |= e.kind == SHIPSIM_EVENT_ALARM && strcmp(e.station_id, "dp-1") == 0;
  assert_true(alarm);
  shipsim_helm_order o = rudder_order(1.0 * SHIPSIM_DEG);
  o.station_id = "dp-1";
  expect_refused(f, &o, SHIPSIM_REFUSAL_UNKNOWN_STATION, "station_id");
}

/* A process inventing station ids: 16 are taken in, the rest refused (rate_limited), and
 * another process can still join. */
static void test_stations_per_participant(void **state)
{
  fixture *f = *state;
  shipsim_station st;
  shipsim_refusal why;
  unsigned accepted = 0;
  for (unsigned k = 0; k < 40; k++) {
    memset(&st, 0, sizeof st);
    snprintf(st.station_id, sizeof st.station_id, "junk-%u", k);
    snprintf(st.role, sizeof st.role, "helm");
    snprintf(st.origin, sizeof st.origin, "x:1/0110aaaa");
    snprintf(st.participant, sizeof st.participant, "0110aaaa");
    if (shipsim_session_heartbeat(f->session, &st, 1.0, &why) == SHIPSIM_OK)
      accepted++;
    else
      assert_int_equal(why.code, SHIPSIM_REFUSAL_RATE_LIMITED);
  }
  assert_int_equal(accepted, SHIPSIM_STATIONS_PER_PARTICIPANT);
  memset(&st, 0, sizeof st);
  snprintf(st.station_id, sizeof st.station_id, "helm-2");
  snprintf(st.role, sizeof st.role, "helm");
  snprintf(st.origin, sizeof st.origin, "y:2/0110bbbb");
  snprintf(st.participant, sizeof st.participant, "0110bbbb");
  assert_int_equal(shipsim_session_heartbeat(f->session, &st, 1.0, &why), SHIPSIM_OK);
}

/* 300 commands from unknown stations in one tick: all counted, 16 announced; the next
 * simulated second says how many went unannounced. */
static void test_unknown_station_refusals_announced_sparingly(void **state)
{
  fixture *f = *state;
  shipsim_session_counters before, after;
  shipsim_session_counters_get(f->session, &before);
  char id[32];
  for (unsigned k = 0; k < 300; k++) {
    snprintf(id, sizeof id, "ghost-%u", k);
    shipsim_helm_order o = rudder_order(1.0 * SHIPSIM_DEG);
    o.station_id = id;
    assert_int_equal(shipsim_session_apply_helm(f->session, &o, "HelmCommand", NULL), SHIPSIM_E_REFUSED);
  }
  shipsim_session_counters_get(f->session, &after);
  assert_int_equal(after.refused_by_code[SHIPSIM_REFUSAL_UNKNOWN_STATION] -
                       before.refused_by_code[SHIPSIM_REFUSAL_UNKNOWN_STATION],
                   300);
  unsigned refused = 0;
  shipsim_event e;
  while (shipsim_session_pop_event(f->session, &e))
    refused += e.kind == SHIPSIM_EVENT_REFUSED;
  assert_int_equal(refused, 16);
  for (int k = 0; k < 60; k++)   /* 1.2 s at 50 Hz */
    assert_int_equal(shipsim_session_step(f->session), SHIPSIM_OK);
  shipsim_helm_order o = rudder_order(1.0 * SHIPSIM_DEG);
  o.station_id = "ghost-x";
  assert_int_equal(shipsim_session_apply_helm(f->session, &o, "HelmCommand", NULL), SHIPSIM_E_REFUSED);
  bool summary = false;
  refused = 0;
  while (shipsim_session_pop_event(f->session, &e)) {
    summary |= strcmp(e.code, "refusals_unannounced") == 0 && strstr(e.text, "284") != NULL;
    refused += e.kind == SHIPSIM_EVENT_REFUSED;
  }
  assert_true(summary);
  assert_int_equal(refused, 1);
}

/* Run 200 s with a rudder order at 20 s; return the final state. */
static void scripted_run(double rudder_deg, shipsim_vessel_state *out)
{
  test_scenario sc;
  shipsim_session *s = test_session_start(&sc);
  test_station_join(s, "helm-1", "helm", "hostA:1", 0.0);
  take_control(s, "helm-1");
  for (int k = 0; k < 10000; k++) {
    if (k == 1000) {
      shipsim_helm_order o = rudder_order(rudder_deg * SHIPSIM_DEG);
      assert_int_equal(shipsim_session_apply_helm(s, &o, "HelmCommand", NULL), SHIPSIM_OK);
    }
    assert_int_equal(shipsim_session_step(s), SHIPSIM_OK);
  }
  assert_int_equal(shipsim_session_time_ns(s), 200000000000LL);
  shipsim_vessel_get_state(shipsim_session_vessel(s, 0), out);
  shipsim_session_destroy(&s);
}

static void test_determinism(void **state)
{
  (void)state;
  shipsim_vessel_state a, b, c;
  scripted_run(15.0, &a);
  scripted_run(15.0, &b);
  scripted_run(15.000001, &c);
  assert_memory_equal(a.eta, b.eta, sizeof a.eta);
  assert_memory_equal(a.nu, b.nu, sizeof a.nu);
  assert_memory_equal(&a.actuators, &b.actuators, sizeof a.actuators);
  assert_memory_not_equal(a.eta, c.eta, sizeof a.eta);
}

static void test_reset_returns_to_start(void **state)
{
  fixture *f = *state;
  shipsim_vessel_state start, st;
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &start);
  for (int k = 0; k < 500; k++)
    assert_int_equal(shipsim_session_step(f->session), SHIPSIM_OK);
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  assert_memory_not_equal(start.eta, st.eta, sizeof st.eta);
  assert_int_equal(shipsim_session_reset(f->session), SHIPSIM_OK);
  assert_int_equal(shipsim_session_time_ns(f->session), 0);
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  assert_memory_equal(start.eta, st.eta, sizeof st.eta);
  assert_memory_equal(start.nu, st.nu, sizeof st.nu);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_not_finite, setup, teardown),
      cmocka_unit_test_setup_teardown(test_out_of_range, setup, teardown),
      cmocka_unit_test_setup_teardown(test_unknown_vessel_and_station, setup, teardown),
      cmocka_unit_test_setup_teardown(test_all_or_nothing, setup, teardown),
      cmocka_unit_test_setup_teardown(test_good_command_applied, setup, teardown),
      cmocka_unit_test_setup_teardown(test_thruster_command_validation, setup, teardown),
      cmocka_unit_test_setup_teardown(test_stations, setup, teardown),
      cmocka_unit_test_setup_teardown(test_stations_per_participant, setup, teardown),
      cmocka_unit_test_setup_teardown(test_unknown_station_refusals_announced_sparingly, setup,
                                      teardown),
      cmocka_unit_test(test_determinism),
      cmocka_unit_test_setup_teardown(test_reset_returns_to_start, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
