/*
 * test_helm.c — the helm console's pure parts without DDS: the line protocol, and the
 * orders — bumpless mirroring and mode switches, key steps within the limits, the
 * telegraph table, the groups a command needs.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "helm.h"
#include "shipsim/scalar_math.h"

static void vessel(helm_vessel *v)
{
  memset(v, 0, sizeof *v);
  v->known = true;
  v->rudder_count = 1;
  v->max_rudder = 35 * SHIPSIM_DEG;
  v->propulsor_count = 2;
  static const int steps[] = {-2, -1, 0, 1, 2, 3};
  static const double rpm[] = {-60, -30, 0, 30, 60, 90};
  helm_propulsor *p = &v->propulsors[0];
  p->shaft = true;
  p->step_count = 6;
  for (unsigned k = 0; k < 6; k++) {
    p->step[k] = steps[k];
    p->step_rpm[k] = rpm[k];
  }
  strcpy(p->step_name[5], "full ahead");
  v->propulsors[1].step_count = 0; /* a bow thruster: no telegraph */
}

static void actuals(helm_actuals *s)
{
  memset(s, 0, sizeof *s);
  s->known = true;
  s->heading = 45 * SHIPSIM_DEG;
  s->rudder_count = 1;
  s->rudder_order[0] = 7 * SHIPSIM_DEG;
  s->propulsor_count = 2;
  s->rpm_order[0] = 58.0;
  s->mode = HELM_FOLLOW_UP;
  s->rot_limit = 0.5 * SHIPSIM_DEG;
  s->rudder_limit = 35 * SHIPSIM_DEG;
}

static helm_action parse(const char *line)
{
  helm_action a;
  char error[200];
  assert_int_equal(helm_parse_line(line, &a, error, sizeof error), 1);
  return a;
}

static void test_protocol(void **state)
{
  (void)state;
  helm_action a = parse("rudder -12.5");
  assert_int_equal(a.kind, HELM_RUDDER);
  assert_true(fabs(a.value + 12.5 * SHIPSIM_DEG) < 1e-15);
  a = parse("  heading 90 30 20   # a comment");
  assert_int_equal(a.kind, HELM_HEADING);
  assert_true(a.has_rot && a.has_rudder_limit);
  assert_true(fabs(a.rot - 0.5 * SHIPSIM_DEG) < 1e-15); /* 30 deg/min */
  assert_true(fabs(a.rudder_limit - 20 * SHIPSIM_DEG) < 1e-15);
  a = parse("tiller stbd");
  assert_int_equal(a.step, 1);
  a = parse("telegraph -2 0");
  assert_int_equal(a.kind, HELM_TELEGRAPH);
  assert_int_equal(a.step, -2);
  assert_int_equal(a.propulsor, 0);
  a = parse("MODE ap");
  assert_int_equal(a.mode, HELM_AUTOPILOT);
  a = parse("take propulsor:1");
  assert_string_equal(a.group, "propulsor:1");
  char error[200];
  helm_action b;
  assert_int_equal(helm_parse_line("   # nothing", &b, error, sizeof error), 0);
  assert_int_equal(helm_parse_line("", &b, error, sizeof error), 0);
  assert_int_equal(helm_parse_line("rudder", &b, error, sizeof error), -1);
  assert_int_equal(helm_parse_line("rudder ten", &b, error, sizeof error), -1);
  assert_int_equal(helm_parse_line("rudder nan", &b, error, sizeof error), -1);
  assert_int_equal(helm_parse_line("tiller left", &b, error, sizeof error), -1);
  assert_int_equal(helm_parse_line("telegraph 1.5", &b, error, sizeof error), -1);
  assert_int_equal(helm_parse_line("fly", &b, error, sizeof error), -1);
  assert_non_null(strstr(error, "unknown order"));
}

static void test_bumpless_orders(void **state)
{
  (void)state;
  helm_vessel v;
  helm_actuals s;
  helm_orders o;
  helm_command c;
  char error[200];
  vessel(&v);
  actuals(&s);
  helm_orders_init(&o);
  /* mirrored: one degree more is one more than the order in force */
  helm_orders_mirror_steering(&o, &s);
  helm_orders_mirror_engine(&o, 0, &v, &s);
  assert_int_equal(o.telegraph[0], 2); /* 58 rpm is nearest 60: step 2 */
  helm_action a = {.kind = HELM_RUDDER_BY, .value = 1 * SHIPSIM_DEG, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  assert_true(c.steering && c.mode == HELM_FOLLOW_UP);
  assert_true(fabs(c.rudder - 8 * SHIPSIM_DEG) < 1e-15);
  /* key steps stay within the rudder's limits */
  a.value = 50 * SHIPSIM_DEG;
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  assert_true(fabs(c.rudder - 35 * SHIPSIM_DEG) < 1e-15);
  /* into the autopilot: hold the present heading, the vessel's default limits */
  a = (helm_action){.kind = HELM_MODE, .mode = HELM_AUTOPILOT, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  assert_int_equal(c.mode, HELM_AUTOPILOT);
  assert_true(fabs(c.heading - 45 * SHIPSIM_DEG) < 1e-15);
  assert_true(c.rot_limit == 0.0 && c.rudder_limit == 0.0);
  a = (helm_action){.kind = HELM_HEADING_BY, .value = -50 * SHIPSIM_DEG, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  assert_true(fabs(c.heading - 355 * SHIPSIM_DEG) < 1e-12);
  a = (helm_action){.kind = HELM_ROT_LIMIT_BY, .value = 5 * SHIPSIM_DEG / 60.0, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  /* from the in-force */
  assert_true(fabs(c.rot_limit - (0.5 * SHIPSIM_DEG + 5 * SHIPSIM_DEG / 60.0)) < 1e-15);
  /* out of it into follow-up: the rudder order in force */
  s.rudder_order[0] = -3 * SHIPSIM_DEG;
  a = (helm_action){.kind = HELM_MODE, .mode = HELM_FOLLOW_UP, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  assert_true(fabs(c.rudder + 3 * SHIPSIM_DEG) < 1e-15);
  /* rudder steps need follow-up, heading steps the autopilot */
  a = (helm_action){.kind = HELM_HEADING_BY, .value = 1 * SHIPSIM_DEG, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), -1);
  /* a mode switch needs the state */
  s.known = false;
  a = (helm_action){.kind = HELM_MODE, .mode = HELM_AUTOPILOT, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), -1);
}

static void test_telegraph_and_groups(void **state)
{
  (void)state;
  helm_vessel v;
  helm_actuals s;
  helm_orders o;
  helm_command c;
  char error[200];
  vessel(&v);
  actuals(&s);
  helm_orders_init(&o);
  helm_orders_mirror_engine(&o, 0, &v, &s);
  helm_action a = {.kind = HELM_TELEGRAPH_BY, .step = 1, .propulsor = -1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  assert_false(c.steering);
  assert_int_equal(c.engine_count, 1); /* only the propulsor with a telegraph */
  assert_int_equal(c.engines[0].step, 3);
  assert_string_equal(helm_step_name(&v, 0, 3), "full ahead");
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), -1);
  assert_non_null(strstr(error, "last step ahead"));
  a = (helm_action){.kind = HELM_TELEGRAPH, .step = 1, .propulsor = 1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), -1);
  a = (helm_action){.kind = HELM_RPM, .value = 40, .propulsor = 1};
  assert_int_equal(helm_orders_apply(&o, &a, &v, &s, &c, error, sizeof error), 0);
  char groups[HELM_MAX_GROUPS][32];
  assert_int_equal(helm_command_groups(&c, groups), 1);
  assert_string_equal(groups[0], "propulsor:1");
  assert_int_equal(helm_default_groups(&v, groups), 2);
  assert_string_equal(groups[0], "steering");
  assert_string_equal(groups[1], "propulsor:0");
}

int main(void)
{
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_protocol),
                                     cmocka_unit_test(test_bumpless_orders),
                                     cmocka_unit_test(test_telegraph_and_groups)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
