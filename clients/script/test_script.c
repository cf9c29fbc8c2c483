/*
 * test_script.c — unit tests of the script model without DDS: the comparators
 * (script_compare.c) and the loader's checks of meaning (script_load.c). The loader's
 * schema errors and the runner are covered by the scripted tests (tests/scripts/runner_*).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "script.h"
#include "shipsim/scalar_math.h"

/* ---- comparators ------------------------------------------------------------------------- */

static void test_equals_reads_the_value_kind(void **state)
{
  (void)state;
  json_t *integer = json_integer(70), *real = json_real(70.0), *yes = json_true(),
         *text = json_string("ownship"), *null = json_null();
  assert_true(script_value_equals(integer, "70"));
  assert_true(script_value_equals(integer, "70.0"));
  assert_false(script_value_equals(integer, "71"));
  assert_true(script_value_equals(real, "70"));
  assert_true(script_value_equals(real, "7e1"));
  assert_false(script_value_equals(real, "70 rpm"));
  assert_true(script_value_equals(yes, "true"));
  assert_false(script_value_equals(yes, "false"));
  assert_false(script_value_equals(yes, "1"));
  assert_true(script_value_equals(text, "ownship"));
  assert_false(script_value_equals(text, "Ownship"));
  assert_true(script_value_equals(null, "null"));
  assert_false(script_value_equals(null, "0"));
  json_decref(integer);
  json_decref(real);
  json_decref(yes);
  json_decref(text);
  json_decref(null);
}

static void test_equals_matches_enum_literals_without_their_prefix(void **state)
{
  (void)state;
  json_t *paused = json_string("RUN_PAUSED"), *nfu = json_string("STEERING_NON_FOLLOW_UP"),
         *lower = json_string("run_paused");
  assert_true(script_value_equals(paused, "RUN_PAUSED"));
  assert_true(script_value_equals(paused, "paused"));
  assert_true(script_value_equals(paused, "Paused"));
  assert_true(script_value_equals(paused, "run-paused"));
  assert_false(script_value_equals(paused, "aused"));
  assert_false(script_value_equals(paused, "running"));
  assert_true(script_value_equals(nfu, "non-follow-up"));
  assert_true(script_value_equals(nfu, "NON_FOLLOW_UP"));
  assert_false(script_value_equals(nfu, "follow-up"));
  assert_false(script_value_equals(nfu, "up"));
  /* not an enum literal: only the exact string */
  assert_false(script_value_equals(lower, "paused"));
  json_decref(paused);
  json_decref(nfu);
  json_decref(lower);
}

static script_expect numeric(script_comparator comparator, bool degrees, double a, double b)
{
  script_expect e;
  memset(&e, 0, sizeof e);
  e.comparator = comparator;
  e.degrees = degrees;
  e.a = a;
  e.b = b;
  return e;
}

static bool holds(const script_expect *e, json_t *value, char *seen, char *target)
{
  bool ok = script_compare(e, value, seen, 128, target, 128);
  json_decref(value);
  return ok;
}

static void test_numeric_comparators(void **state)
{
  (void)state;
  char seen[128], target[128];
  script_expect near = numeric(SCRIPT_NEAR, false, 9.28, 0.05);
  assert_true(holds(&near, json_real(9.3), seen, target));
  assert_string_equal(target, "near 9.28 +/- 0.05");
  assert_false(holds(&near, json_real(9.4), seen, target));
  assert_string_equal(seen, "9.4");
  script_expect least = numeric(SCRIPT_AT_LEAST, false, 3.0, 0.0);
  assert_true(holds(&least, json_integer(3), seen, target));
  assert_false(holds(&least, json_real(2.999), seen, target));
  script_expect most = numeric(SCRIPT_AT_MOST, false, 3.0, 0.0);
  assert_true(holds(&most, json_real(-1e9), seen, target));
  script_expect between = numeric(SCRIPT_BETWEEN, false, 1.0, 2.0);
  assert_true(holds(&between, json_real(1.0), seen, target));
  assert_true(holds(&between, json_real(2.0), seen, target));
  assert_false(holds(&between, json_real(2.0000001), seen, target));
  assert_string_equal(target, "between 1 and 2");
}

static void test_degrees_are_shown_and_wrapped(void **state)
{
  (void)state;
  char seen[128], target[128];
  script_expect near = numeric(SCRIPT_NEAR, true, 0.1 * SHIPSIM_DEG, 0.3 * SHIPSIM_DEG);
  assert_true(holds(&near, json_real(359.9 * SHIPSIM_DEG), seen, target));
  assert_string_equal(seen, "359.9 deg");
  assert_string_equal(target, "near 0.1 +/- 0.3 deg");
  assert_false(holds(&near, json_real(359.7 * SHIPSIM_DEG), seen, target));
  /* at_least does not wrap */
  script_expect least = numeric(SCRIPT_AT_LEAST, true, 350.0 * SHIPSIM_DEG, 0.0);
  assert_false(holds(&least, json_real(1.0 * SHIPSIM_DEG), seen, target));
  assert_string_equal(target, "at least 350 deg");
}

static void test_a_value_of_the_wrong_kind_does_not_hold(void **state)
{
  (void)state;
  char seen[128], target[128];
  script_expect least = numeric(SCRIPT_AT_LEAST, false, 0.0, 0.0);
  assert_false(holds(&least, json_null(), seen, target));
  assert_non_null(strstr(seen, "null"));
  assert_false(holds(&least, json_string("RUN_RUNNING"), seen, target));
  assert_string_equal(seen, "'RUN_RUNNING'");
  assert_false(script_compare(&least, NULL, seen, sizeof seen, target, sizeof target));
}

/* ---- loader ---------------------------------------------------------------------------- */

static int load_text(const char *text, script **out, shipsim_diagnostic *diag)
{
  char path[] = "/tmp/test_script_XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  size_t length = strlen(text);
  assert_int_equal(write(fd, text, length), (ssize_t)length);
  close(fd);
  int result = script_load(path, out, diag);
  unlink(path);
  return result;
}

static void test_a_valid_script_is_converted(void **state)
{
  (void)state;
  script *s = NULL;
  shipsim_diagnostic diag;
  int rc = load_text("name: ok\n"
                     "scenario: default\n"
                     "steps:\n"
                     "  - at: 10\n"
                     "    helm: {rudder_deg: 20, telegraph: 3}\n"
                     "  - expect_event: {code: applied, within: 0.5}\n"
                     "  - within: [10, 30]\n"
                     "    expect: {topic: VesselState, field: \"rudders[0].angle\",\n"
                     "             at_least_deg: 19.99, where: {vessel_id: ownship}}\n"
                     "  - at: 30\n"
                     "    expect: {topic: SimulationStatus, field: state,\n"
                     "             one_of: [running, waiting]}\n",
                     &s, &diag);
  assert_int_equal(rc, SHIPSIM_OK);
  assert_int_equal(s->step_count, 4);
  assert_true(s->timeout_s == SCRIPT_DEFAULT_TIMEOUT_S);
  const script_helm *h = &s->steps[0].u.helm;
  assert_true(h->steering_valid);
  assert_true(fabs(h->rudder_order - 20.0 * SHIPSIM_DEG) <= 1e-15);
  assert_int_equal(h->engine_count, 1);
  assert_true(h->engines[0].use_telegraph);
  assert_int_equal(h->engines[0].telegraph_step, 3);
  assert_int_equal(s->steps[1].u.answer.command_step, 0);
  assert_true(s->steps[1].start_ns == 10000000000LL);
  assert_true(s->steps[1].end_ns == 10500000000LL);
  assert_int_equal(s->steps[2].timing, SCRIPT_WITHIN);
  assert_true(s->steps[2].u.expect.degrees);
  assert_true(fabs(s->steps[2].u.expect.a - 19.99 * SHIPSIM_DEG) <= 1e-15);
  assert_int_equal(s->steps[2].u.expect.where_count, 1);
  assert_string_equal(s->steps[2].u.expect.where[0].field, "vessel_id");
  assert_string_equal(s->steps[2].u.expect.where[0].value, "ownship");
  assert_int_equal(s->steps[2].line, 7);
  assert_int_equal(s->steps[3].u.expect.text_count, 2);
  assert_true(script_end_ns(s) == 30000000000LL);
  script_free(&s);
  assert_null(s);
}

/* The script must be refused with this field and a message containing `words`. */
static void refused(const char *text, const char *field, unsigned line, const char *words)
{
  script *s = NULL;
  shipsim_diagnostic diag;
  int rc = load_text(text, &s, &diag);
  if (rc == SHIPSIM_OK)
    script_free(&s);
  assert_int_equal(rc, SHIPSIM_E_CONFIG);
  char message[1024];
  shipsim_diagnostic_format(&diag, message, sizeof message);
  if (strcmp(diag.field, field) != 0 || diag.line != line || strstr(diag.message, words) == NULL)
    fail_msg("got \"%s\", expected field '%s', line %u and '%s'", message, field, line, words);
}

static void test_steps_that_make_no_sense_are_refused(void **state)
{
  (void)state;
  refused("name: x\nsteps:\n  - helm: {rudder_deg: 5}\n", "steps[0]", 3, "when?");
  refused("name: x\nsteps:\n  - at: 1\n    helm: {rudder_deg: 5}\n    expect: {topic: A, "
          "field: b, equals: 1}\n",
          "steps[0].expect", 5, "a step does one thing");
  refused("name: x\nsteps:\n  - expect_event: {code: applied}\n", "steps[0].expect_event", 3,
          "no command step");
  refused("name: x\nsteps:\n  - at: 1\n    expect: {topic: A, field: b, near: 1}\n",
          "steps[0].expect", 4, "needs tolerance");
  refused("name: x\nsteps:\n  - at: 1\n    expect: {topic: A, field: b, near: 1, "
          "tolerance_deg: 1}\n",
          "steps[0].expect.tolerance_deg", 4, "goes with near_deg");
  refused("name: x\nsteps:\n  - during: [5, 1]\n    expect: {topic: A, field: b, equals: 1}\n",
          "steps[0].during", 3, "FROM <= TO");
  refused("name: x\nsteps:\n  - within: [0, 1]\n    helm: {rudder_deg: 1}\n", "steps[0].within",
          3, "at an instant");
  refused("name: x\nsteps:\n  - at: 1\n    helm: {rudder_deg: 1, heading_deg: 5}\n",
          "steps[0].helm.heading_deg", 4, "different steering modes");
  refused("name: x\nsteps:\n  - at: 1\n    helm: {steering: autopilot}\n",
          "steps[0].helm.steering", 4, "needs its order: heading_deg");
  refused("name: x\nsteps:\n  - at: 1\n    helm: {telegraph: 1, rpm: 50}\n", "steps[0].helm", 4,
          "one or the other");
  refused("name: x\nsteps:\n  - at: 1\n    simulation: {action: step}\n", "steps[0].simulation",
          4, "needs steps");
  refused("name: x\nsteps:\n  - at: 1\n    simulation: {action: pause, steps: 3}\n",
          "steps[0].simulation.steps", 4, "does not go with action pause");
  refused("name: x\nsteps:\n  - at: 1\n    expect:\n      topic: A\n      field: b\n"
          "      equals: 1\n      where: {x: [1, 2]}\n",
          "steps[0].expect.where", 8, "single value");
}

static void test_a_reset_splits_the_script(void **state)
{
  (void)state;
  script *s = NULL;
  shipsim_diagnostic diag;
  int rc = load_text("name: x\nsteps:\n"
                     "  - at: 10\n    simulation: {action: reset}\n"
                     "  - expect_event: {code: applied}\n"
                     "  - at: 5\n    expect: {topic: A, field: b, equals: 1}\n",
                     &s, &diag);
  assert_int_equal(rc, SHIPSIM_OK);
  assert_int_equal(s->steps[0].segment, 0);
  assert_int_equal(s->steps[1].segment, 0); /* the answer goes with its command */
  assert_int_equal(s->steps[2].segment, 1);
  script_free(&s);
  refused("name: x\nsteps:\n"
          "  - during: [0, 20]\n    expect: {topic: A, field: b, equals: 1}\n"
          "  - at: 10\n    simulation: {action: reset}\n",
          "steps[0].during", 3, "after the reset at line 5");
}

static void test_stations_and_actions(void **state)
{
  (void)state;
  script *s = NULL;
  shipsim_diagnostic diag;
  int rc = load_text("name: x\ntake_control: false\n"
                     "stations: [{id: helm-a}, {id: teacher, role: instructor}]\n"
                     "steps:\n"
                     "  - at: 1\n    station: helm-a\n    control: {action: request, group: all}\n"
                     "  - at: 2\n    impostor: true\n    helm: {rudder_deg: 5}\n"
                     "  - at: 3\n    silence: helm-a\n"
                     "  - at: 3\n    hold: 4.5\n"
                     "  - at: 4\n    expect: {topic: Event, field: text, contains: lost}\n"
                     "  - at: 5\n    simulation: {action: load_scenario, scenario: nope}\n"
                     "  - expect_refusal: {code: malformed}\n"
                     "  - at: 6\n    simulation: {action: load_scenario, scenario: other}\n"
                     "  - at: 1\n    expect: {topic: A, field: b, equals: 1}\n",
                     &s, &diag);
  assert_int_equal(rc, SHIPSIM_OK);
  assert_false(s->take_control);
  assert_int_equal(s->station_count, 2);
  assert_string_equal(s->stations[0].role, "helm");
  assert_string_equal(s->stations[1].role, "instructor");
  assert_string_equal(s->steps[0].station, "helm-a");
  assert_true(s->steps[1].impostor);
  assert_int_equal(s->steps[2].kind, SCRIPT_SILENCE);
  assert_string_equal(s->steps[2].u.silence, "helm-a");
  assert_int_equal(s->steps[3].kind, SCRIPT_HOLD);
  assert_true(s->steps[3].u.hold_s == 4.5);
  assert_int_equal(s->steps[4].u.expect.comparator, SCRIPT_CONTAINS);
  assert_false(s->steps[5].restarts); /* expected to be refused: no restart */
  assert_true(s->steps[7].restarts);
  assert_int_equal(s->steps[8].segment, 1);
  script_free(&s);
  refused("name: x\nsteps:\n  - at: 1\n    silence: helm-z\n", "steps[0].silence", 4,
          "not one of the script's stations");
  refused("name: x\nsteps:\n  - at: 1\n    hold: 600\n", "steps[0].hold", 4, "(0, 60]");
  refused("name: x\nsteps:\n  - at: 1\n    station: a\n    expect: {topic: A, field: b, "
          "equals: 1}\n",
          "steps[0].station", 4, "goes with a command step");
  refused("name: x\nstations: [{id: a}, {id: a}]\nsteps:\n  - at: 1\n    hold: 1\n",
          "stations[1].id", 2, "given twice");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_equals_reads_the_value_kind),
      cmocka_unit_test(test_equals_matches_enum_literals_without_their_prefix),
      cmocka_unit_test(test_numeric_comparators),
      cmocka_unit_test(test_degrees_are_shown_and_wrapped),
      cmocka_unit_test(test_a_value_of_the_wrong_kind_does_not_hold),
      cmocka_unit_test(test_a_valid_script_is_converted),
      cmocka_unit_test(test_steps_that_make_no_sense_are_refused),
      cmocka_unit_test(test_a_reset_splits_the_script),
      cmocka_unit_test(test_stations_and_actions),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
