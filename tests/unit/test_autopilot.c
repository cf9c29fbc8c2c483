/*
 * test_autopilot.c — the heading autopilot and the steering modes, on the S-175 of
 * config/vessels/s175.yaml in the default scenario, without DDS:
 *   - the vessel's defaults, and refusals of settings it cannot take;
 *   - a 60 deg change of heading at the default and at a set rate-of-turn limit: the
 *     ship gets there, never turns faster than the limit, never puts the rudder beyond
 *     the rudder limit, overshoots little and settles;
 *   - bumpless switching: into the autopilot from a rudder order in force, out of it
 *     into non-follow-up, a new heading while engaged.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/authority.h"
#include "shipsim/autopilot.h"
#include "shipsim/config.h"
#include "shipsim/scalar_math.h"
#include "shipsim/session.h"
#include "shipsim/steering.h"
#include "test_assert.h"
#include "test_support.h"

#define TICKS_PER_S 50

typedef struct fixture {
  shipsim_scenario *scenario;
  shipsim_session *session;
  uint64_t command_id;
} fixture;

static int setup(void **state)
{
  static fixture f;
  memset(&f, 0, sizeof f);
  char path[4096];
  snprintf(path, sizeof path, "%s/scenarios/default.yaml", getenv("SHIPSIM_CONFIG_DIR"));
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_config_load_scenario(path, &f.scenario, &diag), SHIPSIM_OK);
  f.scenario->environment.wind_speed = 0.0;
  f.scenario->environment.current_speed = 0.0;
  f.session = shipsim_session_create(f.scenario, &diag);
  assert_non_null(f.session);
  test_station_join(f.session, "helm", "helm", "test", 0.0);
  shipsim_control_request r = {.vessel_id = "ownship", .station_id = "helm",
                               .command_id = ++f.command_id, .action = SHIPSIM_CONTROL_REQUEST,
                               .group = "steering"};
  assert_int_equal(shipsim_session_control(f.session, &r, "ControlRequest", NULL), SHIPSIM_OK);
  *state = &f;
  return 0;
}

static int teardown(void **state)
{
  fixture *f = *state;
  shipsim_session_destroy(&f->session);
  shipsim_config_free_scenario(&f->scenario);
  return 0;
}

static const shipsim_vessel_config *s175(const fixture *f)
{
  return shipsim_vessel_config_of(shipsim_session_vessel(f->session, 0));
}

static shipsim_vessel_state state_of(const fixture *f)
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(shipsim_session_vessel(f->session, 0), &st);
  return st;
}

static void run(fixture *f, double seconds)
{
  for (int k = 0; k < (int)lround(seconds * TICKS_PER_S); k++)
    assert_int_equal(shipsim_session_step(f->session), SHIPSIM_OK);
  test_drain_events(f->session);
}

static int order(fixture *f, shipsim_steering_mode mode, double value, double rot_limit,
                 double rudder_limit, shipsim_refusal *why)
{
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = "ownship";
  o.station_id = "helm";
  o.command_id = ++f->command_id;
  o.steering_valid = true;
  o.steering_mode = mode;
  o.rudder_order = mode == SHIPSIM_STEERING_FOLLOW_UP ? value : 0.0;
  o.nfu_tiller = mode == SHIPSIM_STEERING_NON_FOLLOW_UP ? (int)value : 0;
  o.heading_order = mode == SHIPSIM_STEERING_AUTOPILOT ? value : 0.0;
  o.rot_limit = rot_limit;
  o.rudder_limit = rudder_limit;
  return shipsim_session_apply_helm(f->session, &o, "HelmCommand", why);
}

static double wrap_pi(double a)
{
  return atan2(sin(a), cos(a));
}

static void test_defaults_and_refusals(void **state)
{
  fixture *f = *state;
  double rot = 0.0, rudder = 0.0;
  shipsim_autopilot_defaults(s175(f), &rot, &rudder);
  assert_near(rot, 0.04 * sqrt(9.81 / 175.0), 1e-12);
  assert_near(rot / SHIPSIM_DEG, 0.5426, 1e-3);
  assert_near(rudder, 35.0 * SHIPSIM_DEG, 1e-12);

  shipsim_refusal why;
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, NAN, 0, 0, &why), SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NOT_FINITE);
  assert_string_equal(why.field, "heading_order");
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, 400 * SHIPSIM_DEG, 0, 0, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_OUT_OF_RANGE);
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, 90 * SHIPSIM_DEG, -0.01, 0, &why),
                   SHIPSIM_E_REFUSED);
  assert_string_equal(why.field, "rot_limit");
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, 90 * SHIPSIM_DEG, INFINITY, 0, &why),
                   SHIPSIM_E_REFUSED);
  assert_int_equal(why.code, SHIPSIM_REFUSAL_NOT_FINITE);
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, 90 * SHIPSIM_DEG, 0, 36 * SHIPSIM_DEG,
                         &why),
                   SHIPSIM_E_REFUSED);
  assert_string_equal(why.field, "rudder_limit");
  /* nothing of that changed the steering */
  shipsim_steering_state steering;
  shipsim_session_steering(f->session, 0, &steering);
  assert_int_equal(steering.mode, SHIPSIM_STEERING_FOLLOW_UP);
  /* negative headings are taken, wrapped */
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, -90 * SHIPSIM_DEG, 0, 0, NULL), SHIPSIM_OK);
  shipsim_session_steering(f->session, 0, &steering);
  assert_int_equal(steering.mode, SHIPSIM_STEERING_AUTOPILOT);
  assert_near(steering.heading_order, 270 * SHIPSIM_DEG, 1e-12);
  assert_near(steering.rot_limit, rot, 1e-15);
}

/* A change of heading from 045: returns the largest |r| and rudder order seen. */
static void turn(fixture *f, double heading, double rot_limit, double rudder_limit,
                 double *max_rate, double *max_rudder, double *overshoot)
{
  run(f, 10.0);
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, heading, rot_limit, rudder_limit, NULL),
                   SHIPSIM_OK);
  const double start = state_of(f).eta[5];
  const double sign = wrap_pi(heading - start) > 0.0 ? 1.0 : -1.0;
  *max_rate = *max_rudder = *overshoot = 0.0;
  for (int k = 0; k < 600 * TICKS_PER_S; k++) {
    assert_int_equal(shipsim_session_step(f->session), SHIPSIM_OK);
    shipsim_vessel_state st = state_of(f);
    *max_rate = fmax(*max_rate, fabs(st.nu[5]));
    *max_rudder = fmax(*max_rudder, fabs(st.actuators.rudders[0].order));
    *overshoot = fmax(*overshoot, -sign * wrap_pi(heading - st.eta[5]));
  }
}

static void test_turn_at_default_limit(void **state)
{
  fixture *f = *state;
  double limit = 0.0, max_rate, max_rudder, overshoot;
  shipsim_autopilot_defaults(s175(f), &limit, NULL);
  turn(f, 105 * SHIPSIM_DEG, 0.0, 0.0, &max_rate, &max_rudder, &overshoot);
  shipsim_vessel_state st = state_of(f);
  assert_near(wrap_pi(st.eta[5] - 105 * SHIPSIM_DEG) / SHIPSIM_DEG, 0.0, 0.05);
  assert_near(st.nu[5] / SHIPSIM_DEG, 0.0, 0.005);
  assert_true(max_rate <= limit);
  assert_true(max_rate >= 0.8 * limit);     /* it does use the limit */
  assert_true(max_rudder <= 35 * SHIPSIM_DEG);
  assert_true(overshoot < 1.0 * SHIPSIM_DEG);
}

static void test_turn_at_set_limits(void **state)
{
  fixture *f = *state;
  double max_rate, max_rudder, overshoot;
  turn(f, 345 * SHIPSIM_DEG, 0.3 * SHIPSIM_DEG, 10 * SHIPSIM_DEG, &max_rate, &max_rudder,
       &overshoot);
  shipsim_vessel_state st = state_of(f);
  assert_near(wrap_pi(st.eta[5] - 345 * SHIPSIM_DEG) / SHIPSIM_DEG, 0.0, 0.05);
  assert_true(max_rate <= 0.3 * SHIPSIM_DEG);
  assert_true(max_rudder <= 10 * SHIPSIM_DEG + 1e-12);
  assert_true(overshoot < 1.0 * SHIPSIM_DEG);
}

static void test_bumpless_switching(void **state)
{
  fixture *f = *state;
  /* follow-up 5 deg, turning; the autopilot takes over holding the present heading */
  assert_int_equal(order(f, SHIPSIM_STEERING_FOLLOW_UP, 5 * SHIPSIM_DEG, 0, 0, NULL), SHIPSIM_OK);
  run(f, 30.0);
  shipsim_vessel_state before = state_of(f);
  assert_near(before.actuators.rudders[0].order, 5 * SHIPSIM_DEG, 1e-12);
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, before.eta[5], 0, 0, NULL), SHIPSIM_OK);
  shipsim_vessel_state now = state_of(f);
  assert_near(now.actuators.rudders[0].order, 5 * SHIPSIM_DEG, 1e-12); /* no jump on engaging */
  double previous = now.actuators.rudders[0].order, largest_step = 0.0;
  for (int k = 0; k < 20 * TICKS_PER_S; k++) {
    run(f, 1.0 / TICKS_PER_S);
    double o = state_of(f).actuators.rudders[0].order;
    largest_step = fmax(largest_step, fabs(o - previous));
    previous = o;
  }
  assert_true(largest_step < 0.1 * SHIPSIM_DEG); /* the order moves smoothly, tick by tick */
  /* a new heading while engaged: the turn in progress carries on, no jump either */
  double order_before = state_of(f).actuators.rudders[0].order;
  assert_int_equal(order(f, SHIPSIM_STEERING_AUTOPILOT, before.eta[5] + 30 * SHIPSIM_DEG,
                         0.2 * SHIPSIM_DEG, 0, NULL),
                   SHIPSIM_OK);
  run(f, 1.0 / TICKS_PER_S);
  assert_near(state_of(f).actuators.rudders[0].order, order_before, 0.1 * SHIPSIM_DEG);
  /* out of the autopilot into non-follow-up: the order stops where the rudder is */
  run(f, 30.0);
  assert_int_equal(order(f, SHIPSIM_STEERING_NON_FOLLOW_UP, 0, 0, 0, NULL), SHIPSIM_OK);
  shipsim_vessel_state held = state_of(f);
  assert_near(held.actuators.rudders[0].order, held.actuators.rudders[0].angle, 1e-15);
  run(f, 5.0);
  assert_near(state_of(f).actuators.rudders[0].order, held.actuators.rudders[0].angle, 1e-15);
  shipsim_steering_state steering;
  shipsim_session_steering(f->session, 0, &steering);
  assert_int_equal(steering.mode, SHIPSIM_STEERING_NON_FOLLOW_UP);
  assert_near(steering.heading_order, 0.0, 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_defaults_and_refusals, setup, teardown),
      cmocka_unit_test_setup_teardown(test_turn_at_default_limit, setup, teardown),
      cmocka_unit_test_setup_teardown(test_turn_at_set_limits, setup, teardown),
      cmocka_unit_test_setup_teardown(test_bumpless_switching, setup, teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
