/*
 * test_motion_driver.c — the driver's promises, on the shipped platform at 200 Hz with
 * VesselState at 50 Hz:
 *
 *   - it never moves before it is engaged, and engages only on a fresh vessel state;
 *   - engage and disengage ramp from and to neutral smoothly (bounded jerk);
 *   - when the vessel state stops arriving it parks to neutral within the stated time
 *     (state_timeout + park_time) and says so (PARKING, LIMIT_STATE_LOST);
 *   - a sustained acceleration washes out to neutral (the translational and rotational
 *     channels; tilt coordination holds the sustained specific force by design);
 *   - under a violent sea no leg limit (stroke, velocity, acceleration) is exceeded over
 *     a long run, in both modes;
 *   - replication reproduces roll and pitch within the platform's range to 1 %.
 *
 * The violent sea is the server's scenario config/scenarios/violent_beam_sea.yaml (the
 * 80 m rescue tug lying stopped beam-on to JONSWAP Hs 8 m, Tp 12 s, with swell and a
 * gusting 20 m/s wind), run through the core; VIOLENT_SEA_SCENARIO NULL switches back to
 * the synthetic Hs 8 m beam sea of motion_test_support.c.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "motion_math.h"
#include "motion_test_support.h"
#include "test_assert.h"
#include "shipsim/scalar_math.h"

#define RATE 200.0
#define H (1.0 / RATE)
/* The violent sea: NULL = the synthetic beam sea; a scenario name = that scenario. */
#define VIOLENT_SEA_SCENARIO "violent_beam_sea"
/* How long the violent-sea runs last, simulated seconds (an hour of sea per mode). */
#define VIOLENT_SEA_SECONDS 3600.0

/* A driver at RATE with the cue at cue_point (NULL: the platform file's, the bridge). */
static shipsim_motion_driver *driver_at(const shipsim_platform_config *c,
                                        shipsim_platform_mode mode, const double cue_point[3])
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_motion_driver *d = shipsim_motion_driver_create(c, mode, RATE, cue_point, &diag);
  if (d == NULL)
    fail_msg("driver: %s", diag.message);
  return d;
}

static shipsim_motion_driver *driver_for(const shipsim_platform_config *c,
                                         shipsim_platform_mode mode)
{
  return driver_at(c, mode, NULL);
}

/* A test bench replicates the motion at the body origin: the heave of the bridge, 60 m
 * from midships, is metres for a degree of pitch. */
static const double body_origin[3] = {0.0, 0.0, 0.0};

/* The rescue tug's bridge (config/vessels/rescue_tug.yaml gives no bridge; our estimate
 * from its file): the wheelhouse on top of the forward superstructure (wind
 * lateral_centroid x = 8 m of a 40 m x 10 m superstructure, so it spans about x = -12 ..
 * +28 m), near its front, x = +20 m on the centre line; eye height 2 m of freeboard
 * (depth 8.5 m - draught 6.5 m) + 10 m of superstructure = 12 m above the waterline. Body
 * origin midships on the waterline, z down. The platform file's cue point is the S-175's
 * bridge, 60 m aft: beyond the 80 m tug's stern. */
static const double tug_bridge[3] = {20.0, 0.0, -12.0};

static motion_source violent_sea(void)
{
  if (VIOLENT_SEA_SCENARIO == NULL)
    return motion_source_beam_sea(1.0);
  motion_source s = motion_source_session(VIOLENT_SEA_SCENARIO);
  if (s.sample == NULL)
    fail_msg("scenario %s could not be run", (const char *)VIOLENT_SEA_SCENARIO);
  return s;
}

static void engage_or_fail(shipsim_motion_driver *d, double now)
{
  const char *why = NULL;
  if (shipsim_motion_driver_engage(d, now, &why) != SHIPSIM_OK)
    fail_msg("engage refused: %s", why);
}

static void assert_within_leg_limits(const shipsim_platform_config *c, const motion_run_stats *s)
{
  const shipsim_stewart_geometry *g = &c->geometry;
  print_message("legs %.4f .. %.4f m (stroke %.2f .. %.2f), |v| <= %.3f m/s (%.2f), "
                "|a| <= %.2f m/s^2 (%.1f); pose scaled in %.1f %% of the steps\n",
                s->min_length, s->max_length, g->min_length, g->max_length, s->max_speed,
                g->max_velocity, s->max_acceleration, g->max_acceleration,
                100.0 * (double)s->steps_scaled / (double)s->steps);
  assert_true(s->min_length >= g->min_length);
  assert_true(s->max_length <= g->max_length);
  assert_true(s->max_speed <= g->max_velocity * (1.0 + 1e-12));
  assert_true(s->max_acceleration <= g->max_acceleration * (1.0 + 1e-12));
}

/* ---- never before engaged ------------------------------------------------------------- */

typedef struct parked_check {
  const shipsim_platform_config *config;
} parked_check;

static bool stays_parked(const shipsim_motion_output *out, double now, void *context)
{
  (void)now;
  const parked_check *p = context;
  assert_int_equal(out->state, SHIPSIM_PLATFORM_PARKED);
  for (int i = 0; i < 6; i++) {
    assert_true(out->leg_length[i] == p->config->neutral_lengths[i]);
    assert_true(out->leg_velocity[i] == 0.0 && out->leg_acceleration[i] == 0.0);
    assert_true(out->pose_command[i] == 0.0);
  }
  return true;
}

static void never_moves_before_engaged(void **state)
{
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_for(c, SHIPSIM_PLATFORM_CUEING);
  const char *why = NULL;
  assert_int_equal(shipsim_motion_driver_engage(d, 0.0, &why), SHIPSIM_E_STATE);
  assert_non_null(why);

  motion_source sea = motion_source_beam_sea(1.0);
  parked_check check = {c};
  double now = 0.0;
  motion_run(d, &sea, true, H, &now, 60.0, NULL, stays_parked, &check);
  /* still parked after the state stops, too */
  motion_run(d, &sea, false, H, &now, 70.0, NULL, stays_parked, &check);
  assert_int_equal(shipsim_motion_driver_engage(d, now, &why), SHIPSIM_E_STATE);
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

/* ---- engage / disengage ramps -------------------------------------------------------------- */

typedef struct ramp_watch {
  shipsim_platform_state state;
  double engaged_at, parked_at;
  double max_jerk_ramp;       /* m/s^3, of any leg, while ENGAGING or DISENGAGING */
  double last_acceleration[6];
  bool have_last;
} ramp_watch;

static bool watch_ramps(const shipsim_motion_output *out, double now, void *context)
{
  ramp_watch *w = context;
  if (out->state == SHIPSIM_PLATFORM_ENGAGED && w->state == SHIPSIM_PLATFORM_ENGAGING)
    w->engaged_at = now;
  if (out->state == SHIPSIM_PLATFORM_PARKED && w->state == SHIPSIM_PLATFORM_DISENGAGING)
    w->parked_at = now;
  bool ramping = out->state == SHIPSIM_PLATFORM_ENGAGING ||
                 out->state == SHIPSIM_PLATFORM_DISENGAGING ||
                 w->state == SHIPSIM_PLATFORM_DISENGAGING;
  for (int i = 0; i < 6; i++) {
    if (ramping && w->have_last)
      w->max_jerk_ramp =
          fmax(w->max_jerk_ramp, fabs(out->leg_acceleration[i] - w->last_acceleration[i]) / H);
    w->last_acceleration[i] = out->leg_acceleration[i];
  }
  w->have_last = true;
  w->state = out->state;
  return true;
}

/*
 * Engage in a sea, follow it, disengage. The sea is one the platform can follow without
 * compressing much (cueing: half the violent sea at the bridge; replication: the violent
 * sea at the body origin with the heave scaled to 3 %): where a cue runs far into the
 * soft limit, the compression's own curvature shapes the jerk, not the ramp.
 */
static void ramps_are_smooth(void **state, shipsim_platform_mode mode, double sea_scale)
{
  const shipsim_platform_config *base = *state;
  shipsim_platform_config tuned = *base;
  tuned.replication.heave_scale = 0.03;
  const shipsim_platform_config *c = &tuned;
  shipsim_motion_driver *d =
      driver_at(c, mode, mode == SHIPSIM_PLATFORM_REPLICATION ? body_origin : NULL);
  motion_source sea = motion_source_beam_sea(sea_scale);
  ramp_watch watch;
  memset(&watch, 0, sizeof watch);
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run(d, &sea, true, H, &now, 5.0, &stats, watch_ramps, &watch);
  engage_or_fail(d, now);
  motion_run(d, &sea, true, H, &now, 30.0, &stats, watch_ramps, &watch);
  assert_near(watch.engaged_at, 5.0 + c->engage_time, 2.0 * H);
  const char *why = NULL;
  assert_int_equal(shipsim_motion_driver_disengage(d, &why), SHIPSIM_OK);
  motion_run(d, &sea, true, H, &now, 40.0, &stats, watch_ramps, &watch);
  assert_near(watch.parked_at, 30.0 + c->disengage_time, 2.0 * H);
  assert_int_equal(stats.last.state, SHIPSIM_PLATFORM_PARKED);
  for (int i = 0; i < 6; i++)
    assert_true(stats.last.leg_length[i] == c->neutral_lengths[i]);
  assert_within_leg_limits(c, &stats);
  /*
   * Bounded jerk. The ramp itself contributes 60 d / T^3 for a leg travel d (< 0.2 m:
   * 0.44 m/s^3 over 3 s); the sea's own motion adds the jerk of the cue. A position
   * clip or a linear ramp would give a jerk of the order of a_max / h = 1600 m/s^3.
   */
  print_message("%s, sea x%.2f: largest leg jerk while ramping %.3f m/s^3\n",
                shipsim_platform_mode_name(mode), sea_scale, watch.max_jerk_ramp);
  assert_true(watch.max_jerk_ramp < 5.0);
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

static void engage_and_disengage_ramps_are_smooth(void **state)
{
  ramps_are_smooth(state, SHIPSIM_PLATFORM_CUEING, 0.5);
  ramps_are_smooth(state, SHIPSIM_PLATFORM_REPLICATION, 0.5);
}

static void engage_from_a_heeled_ship_ramps_in_the_heel(void **state)
{
  /* at engage the washout starts in its steady state: a list held for a long time comes
   * in through the ramp, not as a step */
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_for(c, SHIPSIM_PLATFORM_CUEING);
  const double heel = 5.0 * SHIPSIM_DEG;
  double accel[6] = {0, 0, 0, 0, 0, 0};
  motion_source ship = motion_source_constant(accel, NULL);
  shipsim_motion_sample s;
  memset(&s, 0, sizeof s);
  s.pose[3] = heel;
  ramp_watch watch;
  memset(&watch, 0, sizeof watch);
  double now = 0.0;
  for (; now < 1.0; now += H) {
    assert_true(shipsim_motion_driver_input(d, &s, now));
    shipsim_motion_output out;
    shipsim_motion_driver_step(d, now, &out);
  }
  engage_or_fail(d, now);
  shipsim_motion_output out;
  for (; now < 10.0; now += H) {
    s.sim_time_ns = llround(now * 1e9);
    assert_true(shipsim_motion_driver_input(d, &s, now));
    shipsim_motion_driver_step(d, now, &out);
    watch_ramps(&out, now, &watch);
  }
  assert_int_equal(out.state, SHIPSIM_PLATFORM_ENGAGED);
  /* the heel's specific force, scaled by k_f, is held by tilt */
  assert_near(out.pose_command[3], asin(c->washout.specific_force_scale[1] * sin(heel)), 1e-3);
  assert_true(watch.max_jerk_ramp < 1.0);
  motion_source_destroy(&ship);
  shipsim_motion_driver_destroy(&d);
}

/* ---- loss of state -------------------------------------------------------------------------- */

typedef struct loss_watch {
  double lost_at;
  double parking_seen_at, parked_at;
  bool flag_seen;
  shipsim_platform_state state;
} loss_watch;

static bool watch_loss(const shipsim_motion_output *out, double now, void *context)
{
  loss_watch *w = context;
  if (out->state == SHIPSIM_PLATFORM_PARKING && w->parking_seen_at < 0.0)
    w->parking_seen_at = now;
  if (out->state == SHIPSIM_PLATFORM_PARKED && w->parked_at < 0.0)
    w->parked_at = now;
  if (now > w->lost_at + 1e-9 && out->state == SHIPSIM_PLATFORM_PARKING)
    w->flag_seen |= (out->limit_flags & SHIPSIM_MOTION_LIMIT_STATE_LOST) != 0;
  w->state = out->state;
  return true;
}

static void loss_of_state_parks(void **state, shipsim_platform_mode mode, double sea_scale,
                                bool by_deadline)
{
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_for(c, mode);
  motion_source sea = motion_source_beam_sea(sea_scale);
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run_engaged(d, &sea, H, &now, 120.0, &stats, NULL, NULL);

  /* the server falls silent: the last sample arrived at 120.0 s (or less) */
  const double last_sample = sea.next_time - sea.period;
  loss_watch watch = {.lost_at = last_sample, .parking_seen_at = -1.0, .parked_at = -1.0};
  if (by_deadline) {
    /* DDS says so (requested deadline missed) before our own timeout would */
    motion_run(d, &sea, false, H, &now, 120.3, &stats, watch_loss, &watch);
    assert_true(watch.parking_seen_at < 0.0);
    shipsim_motion_driver_input_lost(d);
  }
  motion_run(d, &sea, false, H, &now, 135.0, &stats, watch_loss, &watch);
  const double stated = c->state_timeout + c->park_time;
  print_message("%s%s: parking began %.3f s and ended %.3f s after the last sample "
                "(stated: within %.1f s)\n", shipsim_platform_mode_name(mode),
                by_deadline ? ", deadline reported" : "", watch.parking_seen_at - last_sample,
                watch.parked_at - last_sample, stated);
  assert_true(watch.parking_seen_at > last_sample);
  assert_true(watch.parking_seen_at <= last_sample + c->state_timeout + 2.0 * H);
  assert_true(watch.parked_at > 0.0);
  assert_true(watch.parked_at <= last_sample + stated + 2.0 * H);
  assert_true(watch.flag_seen);
  assert_int_equal(stats.last.state, SHIPSIM_PLATFORM_PARKED);
  assert_true((stats.last.limit_flags & SHIPSIM_MOTION_LIMIT_STATE_LOST) != 0);
  for (int i = 0; i < 6; i++)
    assert_true(stats.last.leg_length[i] == c->neutral_lengths[i]);
  assert_within_leg_limits(c, &stats);

  /* it does not re-engage by itself when the state comes back */
  motion_run(d, &sea, true, H, &now, 140.0, &stats, NULL, NULL);
  assert_int_equal(stats.last.state, SHIPSIM_PLATFORM_PARKED);
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

static void loss_of_state_parks_within_the_stated_time(void **state)
{
  loss_of_state_parks(state, SHIPSIM_PLATFORM_CUEING, 1.0, false);
  loss_of_state_parks(state, SHIPSIM_PLATFORM_CUEING, 1.0, true);
  loss_of_state_parks(state, SHIPSIM_PLATFORM_REPLICATION, 1.0, false);
}

/* ---- sustained acceleration ---------------------------------------------------------------- */

static void sustained_acceleration_washes_out_to_neutral(void **state)
{
  /* engaged on a ship at rest, then 0.3 m/s^2 ahead and 0.5 m/s^2 up are held for two
   * minutes: surge, sway, heave and yaw return to neutral; the pitch held is the tilt
   * that gives the scaled sustained specific force */
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_for(c, SHIPSIM_PLATFORM_CUEING);
  const double at_rest[6] = {0, 0, 0, 0, 0, 0};
  const double pushed[6] = {0.3, 0, -0.5, 0, 0, 0};
  motion_source rest = motion_source_constant(at_rest, NULL);
  motion_source push = motion_source_constant(pushed, NULL);
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run(d, &rest, true, H, &now, 1.0, &stats, NULL, NULL);
  engage_or_fail(d, now);
  motion_run(d, &rest, true, H, &now, 10.0, &stats, NULL, NULL);
  push.next_time = rest.next_time;
  double peak_surge = 0.0, peak_heave = 0.0;
  while (now < 130.0) {
    motion_run(d, &push, true, H, &now, now + 1.0, &stats, NULL, NULL);
    peak_surge = fmax(peak_surge, fabs(stats.last.pose_command[0]));
    peak_heave = fmax(peak_heave, fabs(stats.last.pose_command[2]));
  }
  const shipsim_motion_output *o = &stats.last;
  assert_int_equal(o->state, SHIPSIM_PLATFORM_ENGAGED);
  assert_true(peak_surge > 0.01 && peak_heave > 0.01);
  assert_near(o->pose_command[0], 0.0, 1e-3);
  assert_near(o->pose_command[1], 0.0, 1e-6);
  assert_near(o->pose_command[2], 0.0, 1e-3);
  assert_near(o->pose_command[3], 0.0, 1e-6);
  assert_near(o->pose_command[5], 0.0, 1e-6);
  const double k = c->washout.specific_force_scale[0];
  assert_near(o->pose_command[4], asin(k * 0.3 / SHIPSIM_MOTION_G), 1e-3);
  for (int k2 = 0; k2 < 6; k2++)
    assert_near(o->pose_reached[k2], o->pose_command[k2], 1e-9);
  motion_source_destroy(&rest);
  motion_source_destroy(&push);
  shipsim_motion_driver_destroy(&d);
}

/* ---- violent sea ------------------------------------------------------------------------- */

static void violent_sea_keeps_every_leg_limit(void **state, shipsim_platform_mode mode)
{
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_at(c, mode, VIOLENT_SEA_SCENARIO != NULL ? tug_bridge : NULL);
  motion_source sea = violent_sea();
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run_engaged(d, &sea, H, &now, VIOLENT_SEA_SECONDS, &stats, NULL, NULL);
  print_message("%s, %.0f s of violent sea: peak leg jerk %.1f m/s^3; ",
                shipsim_platform_mode_name(mode), now, stats.max_jerk);
  assert_within_leg_limits(c, &stats);
  /*
   * The sea must have exercised the platform: a calm sea would pass the limits above
   * trivially (the default scenario's calm keeps every leg at neutral). Measured at the
   * tug's bridge over the hour (second-order limiter): cueing, legs 1.0472 .. 1.1802 m
   * (excursion 0.070 m, 37 % of the usable half-stroke of 0.19 m), |v| 0.049 m/s (10 %
   * of the limit); replication, legs 0.9207 .. 1.2743 m (0.190 m, 100 %), |v| 0.310 m/s
   * (62 %), |a| 2.13 m/s^2 (27 %). Asked: about half of each.
   */
  const shipsim_stewart_geometry *g = &c->geometry;
  const double neutral = c->neutral_lengths[0];
  const double half_stroke = 0.5 * (g->max_length - g->min_length) - c->stroke_margin;
  const double excursion = fmax(stats.max_length - neutral, neutral - stats.min_length);
  print_message("  used: excursion %.0f %% of the half-stroke, |v| %.0f %%, |a| %.0f %% of "
                "the limits\n", 100.0 * excursion / half_stroke,
                100.0 * stats.max_speed / g->max_velocity,
                100.0 * stats.max_acceleration / g->max_acceleration);
  if (mode == SHIPSIM_PLATFORM_CUEING) {
    assert_true(excursion > 0.18 * half_stroke);
    assert_true(stats.max_speed > 0.05 * g->max_velocity);
  } else {
    assert_true(excursion > 0.5 * half_stroke);
    assert_true(stats.max_speed > 0.3 * g->max_velocity);
    assert_true(stats.max_acceleration > 0.13 * g->max_acceleration);
  }
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

static void violent_sea_cueing(void **state)
{
  violent_sea_keeps_every_leg_limit(state, SHIPSIM_PLATFORM_CUEING);
}

static void violent_sea_replication(void **state)
{
  violent_sea_keeps_every_leg_limit(state, SHIPSIM_PLATFORM_REPLICATION);
}

/*
 * The limiter acting hard: replication at the platform file's S-175 bridge in the
 * synthetic Hs 8 m beam sea, where a degree of pitch is a metre of heave, drives the legs
 * to their velocity and acceleration limits. The second-order limiter then reversed the
 * acceleration in one step: 3 200 m/s^3 (2 a_max / h). The jerk seen at the output rate
 * (finite difference of the leg accelerations) must stay within legs.max_jerk; the
 * tolerance is the rounding of a / h.
 */
static void leg_jerk_is_bounded_while_the_limiter_acts(void **state)
{
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_for(c, SHIPSIM_PLATFORM_REPLICATION);
  motion_source sea = motion_source_beam_sea(1.0);
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run_engaged(d, &sea, H, &now, 300.0, &stats, NULL, NULL);
  print_message("replication at the S-175 bridge, synthetic Hs 8 m: peak leg jerk %.3f m/s^3 "
                "(limit %.0f); ", stats.max_jerk, c->max_jerk);
  assert_within_leg_limits(c, &stats);
  const shipsim_stewart_geometry *g = &c->geometry;
  assert_true(stats.max_speed > 0.99 * g->max_velocity);   /* the limiter acted */
  assert_true((stats.flags_seen & SHIPSIM_MOTION_LIMIT_LEG_VELOCITY) != 0);
  assert_true(stats.max_jerk <= c->max_jerk + 1e-6);
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

static void period_tolerance_derates_the_legs(void **state)
{
  /* the station moves its ticks by up to 2 % of a period: the legs then keep 98 % of the
   * velocity limit and 96 % of the acceleration limit per tick */
  const shipsim_platform_config *c = *state;
  shipsim_motion_driver *d = driver_for(c, SHIPSIM_PLATFORM_REPLICATION);
  assert_int_equal(shipsim_motion_driver_set_period_tolerance(d, 0.02), SHIPSIM_OK);
  assert_int_equal(shipsim_motion_driver_set_period_tolerance(d, 0.5), SHIPSIM_E_RANGE);
  /* the synthetic beam sea drives the legs to their velocity limit within 300 s, which
   * is what this test needs to see the derating (the scenario's sea may not) */
  motion_source sea = motion_source_beam_sea(1.0);
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run_engaged(d, &sea, H, &now, 300.0, &stats, NULL, NULL);
  assert_int_equal(shipsim_motion_driver_set_period_tolerance(d, 0.0), SHIPSIM_E_STATE);
  const shipsim_stewart_geometry *g = &c->geometry;
  assert_true(stats.max_speed <= 0.98 * g->max_velocity * (1.0 + 1e-12));
  assert_true(stats.max_speed > 0.97 * g->max_velocity); /* the limit was reached */
  assert_true(stats.max_acceleration <= 0.98 * 0.98 * g->max_acceleration * (1.0 + 1e-12));
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

/* ---- replication ------------------------------------------------------------------------- */

typedef struct replication_watch {
  const motion_sines *sea;
  double worst_roll, worst_pitch;     /* |reached - vessel| */
} replication_watch;

static bool watch_replication(const shipsim_motion_output *out, double now, void *context)
{
  (void)now;
  replication_watch *w = context;
  if (out->state != SHIPSIM_PLATFORM_ENGAGED)
    return true;
  const double t = (double)out->sim_time_ns * 1e-9, pi = SHIPSIM_PI;
  const double roll = w->sea->roll * sin(2.0 * pi * t / w->sea->roll_period);
  const double pitch = w->sea->pitch * sin(2.0 * pi * t / w->sea->pitch_period + 0.7);
  w->worst_roll = fmax(w->worst_roll, fabs(out->pose_reached[3] - roll));
  w->worst_pitch = fmax(w->worst_pitch, fabs(out->pose_reached[4] - pitch));
  assert_int_equal(out->limit_flags, 0);
  return true;
}

/*
 * Roll and pitch as large as the platform reproduces unaltered (the linear part of the
 * workspace, 0.98 x knee x limit, and of the legs' stroke), at a ship's periods, with
 * some heave: the pose reached (forward kinematics of the legs) at the output's sim time
 * against the vessel's attitude at the same time.
 */
static void replicate(const shipsim_platform_config *c, double roll, double pitch)
{
  const motion_sines sines = {roll, 10.0, pitch, 7.0, 0.01, 9.0};
  shipsim_motion_driver *d = driver_at(c, SHIPSIM_PLATFORM_REPLICATION, body_origin);
  motion_source sea = motion_source_sines(&sines);
  replication_watch watch = {&sines, 0.0, 0.0};
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run_engaged(d, &sea, H, &now, 300.0, &stats, watch_replication, &watch);
  print_message("replication: roll %5.2f deg, pitch %5.2f deg: worst error %.1e %% and %.1e %% "
                "of the amplitudes\n", roll / SHIPSIM_DEG, pitch / SHIPSIM_DEG,
                100.0 * watch.worst_roll / roll, 100.0 * watch.worst_pitch / pitch);
  assert_true(watch.worst_roll <= 0.01 * roll);
  assert_true(watch.worst_pitch <= 0.01 * pitch);
  assert_within_leg_limits(c, &stats);
  motion_source_destroy(&sea);
  shipsim_motion_driver_destroy(&d);
}

static void replication_reproduces_roll_and_pitch(void **state)
{
  const shipsim_platform_config *c = *state;
  const double roll = 0.98 * c->workspace_knee * c->workspace[3];
  const double pitch = 0.98 * c->workspace_knee * c->workspace[4];
  replicate(c, roll, 0.2 * pitch);
  replicate(c, 0.2 * roll, pitch);
  replicate(c, 0.6 * roll, 0.6 * pitch);
}

/* ---- the server's core as a source (the switch of VIOLENT_SEA_SCENARIO) -------------------- */

static void runs_on_a_scenario_of_the_core(void **state)
{
  const shipsim_platform_config *c = *state;
  motion_source ship = motion_source_session("default");
  assert_non_null(ship.sample);
  shipsim_motion_driver *d = driver_for(c, SHIPSIM_PLATFORM_CUEING);
  motion_run_stats stats;
  motion_run_stats_init(&stats);
  double now = 0.0;
  motion_run_engaged(d, &ship, H, &now, 120.0, &stats, NULL, NULL);
  assert_within_leg_limits(c, &stats);
  motion_source_destroy(&ship);
  shipsim_motion_driver_destroy(&d);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(never_moves_before_engaged),
      cmocka_unit_test(engage_and_disengage_ramps_are_smooth),
      cmocka_unit_test(engage_from_a_heeled_ship_ramps_in_the_heel),
      cmocka_unit_test(loss_of_state_parks_within_the_stated_time),
      cmocka_unit_test(sustained_acceleration_washes_out_to_neutral),
      cmocka_unit_test(violent_sea_cueing),
      cmocka_unit_test(violent_sea_replication),
      cmocka_unit_test(leg_jerk_is_bounded_while_the_limiter_acts),
      cmocka_unit_test(period_tolerance_derates_the_legs),
      cmocka_unit_test(replication_reproduces_roll_and_pitch),
      cmocka_unit_test(runs_on_a_scenario_of_the_core),
  };
  return cmocka_run_group_tests(tests, motion_test_setup, motion_test_teardown);
}
