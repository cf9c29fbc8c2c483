/*
 * test_washout.c — the classical washout of the shipped platform, on its own: sustained
 * accelerations and rates wash out to neutral (the translational and rotational
 * channels return to zero; only tilt coordination keeps a sustained specific force,
 * by design, at no more than its rate limit), and the cue at the bridge of a ship at
 * rest is 1 g straight up.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "cue.h"
#include "motion_math.h"
#include "motion_test_support.h"
#include "test_assert.h"
#include "washout.h"
#include "shipsim/scalar_math.h"

#define G SHIPSIM_MOTION_G
#define H 0.005

typedef struct washout_run {
  double pose[6];
  double peak[6];
  double max_tilt_rate;       /* rad/s, of roll and pitch while only tilt acts */
} washout_run;

/* From rest, a cue held for `seconds`. */
static void run_sustained(const shipsim_washout_params *params, const shipsim_cue *cue,
                          double seconds, washout_run *out)
{
  shipsim_washout w;
  assert_true(shipsim_washout_init(&w, params, H, 30.0));
  shipsim_cue rest;
  shipsim_cue_at_rest(&rest);
  shipsim_washout_reset(&w, &rest);
  memset(out, 0, sizeof *out);
  double previous[6] = {0, 0, 0, 0, 0, 0};
  for (long k = 0; k < (long)(seconds / H); k++) {
    shipsim_washout_step(&w, cue, out->pose);
    for (int i = 0; i < 6; i++)
      out->peak[i] = fmax(out->peak[i], fabs(out->pose[i]));
    for (int i = 3; i < 5; i++)
      out->max_tilt_rate = fmax(out->max_tilt_rate, fabs(out->pose[i] - previous[i]) / H);
    memcpy(previous, out->pose, sizeof previous);
  }
}

static void cue_of_a_ship_at_rest_is_one_g_up(void **state)
{
  (void)state;
  shipsim_motion_sample s;
  memset(&s, 0, sizeof s);
  const double bridge[3] = {-60.0, 0.0, -24.0};
  shipsim_cue cue;
  assert_true(shipsim_cue_from_sample(&s, bridge, &cue));
  assert_near(cue.specific_force[0], 0.0, 1e-15);
  assert_near(cue.specific_force[1], 0.0, 1e-15);
  assert_near(cue.specific_force[2], -G, 1e-15);
  /* heeled 10 deg, at rest: gravity now has a starboard component, felt as -g sin(phi) */
  s.pose[3] = 10.0 * SHIPSIM_DEG;
  assert_true(shipsim_cue_from_sample(&s, bridge, &cue));
  assert_near(cue.specific_force[1], -G * sin(10.0 * SHIPSIM_DEG), 1e-12);
  assert_near(cue.heave, 24.0 * (1.0 - cos(10.0 * SHIPSIM_DEG)), 1e-12);
  /* a steady turn at 5 m/s, 1 deg/s: the centripetal acceleration u r to starboard */
  memset(&s, 0, sizeof s);
  s.velocity[0] = 5.0;
  s.velocity[5] = 1.0 * SHIPSIM_DEG;
  assert_true(shipsim_cue_from_sample(&s, bridge, &cue));
  const double r = 1.0 * SHIPSIM_DEG;
  assert_near(cue.specific_force[1], 5.0 * r, 1e-12);
  /* w x (w x r) of the bridge 60 m aft: r^2 60 m forward, towards the pivot */
  assert_near(cue.specific_force[0], r * r * 60.0, 1e-12);
  s.velocity[0] = NAN;
  assert_false(shipsim_cue_from_sample(&s, bridge, &cue));
}

static void sustained_surge_acceleration_washes_out(void **state)
{
  const shipsim_platform_config *c = *state;
  shipsim_cue cue;
  shipsim_cue_at_rest(&cue);
  cue.specific_force[0] = 0.5; /* 0.5 m/s^2 ahead, held for two minutes */
  washout_run r;
  run_sustained(&c->washout, &cue, 120.0, &r);
  assert_true(r.peak[0] > 0.02);           /* the onset moved the platform forward */
  assert_near(r.pose[0], 0.0, 1e-3);       /* and it came back */
  assert_near(r.pose[1], 0.0, 1e-9);
  assert_near(r.pose[2], 0.0, 1e-4);
  /* the sustained part is held by tilt: pitch up until gravity gives k_f a_x */
  const double k = c->washout.specific_force_scale[0];
  assert_near(r.pose[4], asin(k * 0.5 / G), 2e-4);
  assert_true(r.max_tilt_rate <= c->washout.tilt_rate_limit * (1.0 + 1e-9) + 1e-6);

  /* without tilt coordination everything returns to neutral */
  shipsim_washout_params plain = c->washout;
  plain.tilt_coordination = false;
  run_sustained(&plain, &cue, 120.0, &r);
  for (int i = 0; i < 6; i++)
    assert_near(r.pose[i], 0.0, 1e-3);
}

static void sustained_heave_acceleration_washes_out(void **state)
{
  const shipsim_platform_config *c = *state;
  shipsim_cue cue;
  shipsim_cue_at_rest(&cue);
  cue.specific_force[2] = -G - 1.0; /* 1 m/s^2 upwards, held */
  washout_run r;
  run_sustained(&c->washout, &cue, 120.0, &r);
  assert_true(r.peak[2] > 0.02);
  for (int i = 0; i < 6; i++)
    assert_near(r.pose[i], 0.0, 1e-4);
}

static void steady_turn_washes_out(void **state)
{
  const shipsim_platform_config *c = *state;
  /* 5 m/s, turning at 1 deg/s for three minutes (a turning circle of 570 m) */
  const double rate = 1.0 * SHIPSIM_DEG;
  shipsim_cue cue;
  shipsim_cue_at_rest(&cue);
  cue.angular_velocity[2] = rate;
  cue.specific_force[1] = 5.0 * rate;
  washout_run r;
  run_sustained(&c->washout, &cue, 180.0, &r);
  assert_true(r.peak[5] > 0.2 * SHIPSIM_DEG); /* the turn was felt */
  assert_near(r.pose[5], 0.0, 1e-4);        /* yaw back at neutral */
  assert_near(r.pose[1], 0.0, 1e-3);        /* sway back at neutral */
  /* the centripetal specific force stays, as a roll tilt to port */
  assert_near(r.pose[3], -asin(c->washout.specific_force_scale[1] * 5.0 * rate / G), 2e-4);
}

static void tilt_never_exceeds_its_rate_limit(void **state)
{
  const shipsim_platform_config *c = *state;
  shipsim_cue cue;
  shipsim_cue_at_rest(&cue);
  cue.specific_force[1] = 3.0; /* a big sustained lateral force: the tilt goes to its limit */
  washout_run r;
  run_sustained(&c->washout, &cue, 30.0, &r);
  assert_true(r.max_tilt_rate <= c->washout.tilt_rate_limit + 1e-9);
  assert_true(r.peak[3] <= c->washout.tilt_limit + 1e-9);
  assert_true(r.peak[3] > 0.5 * c->washout.tilt_limit);
}

static void replication_pose_is_the_attitude_scaled(void **state)
{
  const shipsim_platform_config *c = *state;
  shipsim_cue cue;
  shipsim_cue_at_rest(&cue);
  cue.roll = 0.1;
  cue.pitch = -0.05;
  cue.heave = 0.12;
  cue.wave_yaw = 0.02;
  shipsim_replication_params p = c->replication;
  p.roll_scale = 0.5;
  double pose[6];
  shipsim_replication_pose(&p, &cue, pose);
  assert_near(pose[0], 0.0, 0.0);
  assert_near(pose[1], 0.0, 0.0);
  assert_near(pose[2], 0.12, 1e-15);
  assert_near(pose[3], 0.05, 1e-15);
  assert_near(pose[4], -0.05, 1e-15);
  assert_near(pose[5], 0.02, 1e-15);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(cue_of_a_ship_at_rest_is_one_g_up),
      cmocka_unit_test(sustained_surge_acceleration_washes_out),
      cmocka_unit_test(sustained_heave_acceleration_washes_out),
      cmocka_unit_test(steady_turn_washes_out),
      cmocka_unit_test(tilt_never_exceeds_its_rate_limit),
      cmocka_unit_test(replication_pose_is_the_attitude_scaled),
  };
  return cmocka_run_group_tests(tests, motion_test_setup, motion_test_teardown);
}
