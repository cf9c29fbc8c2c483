/* motion_test_support.c — platform, vessel motion sources and the run loop (motion_test_support.h). */
#include "motion_test_support.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/config.h"
#include "shipsim/scalar_math.h"
#include "shipsim/session.h"
#include "shipsim/vector3.h"

shipsim_platform_config *motion_test_platform(void)
{
  char path[4096];
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_platform_config *config = NULL;
  if (shipsim_platform_config_find("hexapod-1500", path, sizeof path) != SHIPSIM_OK)
    fail_msg("config/platforms/hexapod-1500.yaml not found (SHIPSIM_CONFIG_DIR?)");
  if (shipsim_platform_config_load(path, &config, &diag) != SHIPSIM_OK) {
    char message[1024];
    shipsim_diagnostic_format(&diag, message, sizeof message);
    fail_msg("%s", message);
  }
  return config;
}

int motion_test_setup(void **state)
{
  *state = motion_test_platform();
  return 0;
}

int motion_test_teardown(void **state)
{
  shipsim_platform_config *c = *state;
  shipsim_platform_config_free(&c);
  return 0;
}

/* ---- a vessel given by its pose as a function of time ---------------------------------- */

typedef void (*pose_function)(const void *context, double t, double eta[6], double wave[6]);

/*
 * The sample of a vessel whose pose is eta(t): velocities and accelerations by central
 * differences (step 1 ms: errors ~1e-7 of the amplitudes at wave periods), turned into
 * nu and nu' as VesselState carries them (Fossen 2021, eq. 2.40-2.41):
 *   v_b = R^T p',  w = T^-1(Theta) Theta',  v_b' = R^T p'' - w x v_b,  w' = d/dt T^-1 Theta'.
 */
static void sample_from_pose(pose_function pose, const void *context, double t,
                             shipsim_motion_sample *out)
{
  const double delta = 1e-3;
  double before[6], now[6], after[6], wave[6], scratch[6];
  pose(context, t - delta, before, scratch);
  pose(context, t, now, wave);
  pose(context, t + delta, after, scratch);
  double rate[6], accel[6];
  for (int k = 0; k < 6; k++) {
    rate[k] = (after[k] - before[k]) / (2.0 * delta);
    accel[k] = (after[k] - 2.0 * now[k] + before[k]) / (delta * delta);
  }
  const double f = now[3], th = now[4];
  const double sf = sin(f), cf = cos(f), st = sin(th), ct = cos(th);
  const double df = rate[3], dt = rate[4], dp = rate[5];
  const double ddf = accel[3], ddt = accel[4], ddp = accel[5];
  double w[3] = {df - dp * st, dt * cf + dp * ct * sf, -dt * sf + dp * ct * cf};
  double w_dot[3] = {
      ddf - ddp * st - dp * dt * ct,
      ddt * cf - dt * df * sf + ddp * ct * sf - dp * dt * st * sf + dp * df * ct * cf,
      -ddt * sf - dt * df * cf + ddp * ct * cf - dp * dt * st * cf - dp * df * ct * sf};
  double r[9], v[3], a[3], wv[3];
  shipsim_rotation_zyx(now[3], now[4], now[5], r);
  shipsim_mat3_transposed_vec(r, rate, v);
  shipsim_mat3_transposed_vec(r, accel, a);
  shipsim_cross3(w, v, wv);
  memset(out, 0, sizeof *out);
  out->sim_time_ns = llround(t * 1e9);
  memcpy(out->pose, now, sizeof out->pose);
  memcpy(out->wave_motion, wave, sizeof out->wave_motion);
  for (int k = 0; k < 3; k++) {
    out->velocity[k] = v[k];
    out->velocity[3 + k] = w[k];
    out->acceleration[k] = a[k] - wv[k];
    out->acceleration[3 + k] = w_dot[k];
  }
}

/* ---- the synthetic Hs 8 m beam sea ------------------------------------------------------ */

/*
 * A 175 m container ship (the S-175 of config/vessels/s175.yaml: B 25.4 m, GM_T about
 * 1 m, natural roll period about 17 s with the ShipX hydrostatics) at 5 m/s heading north
 * in beam seas of Hs 8 m, Tp 12 s. Three components per motion, with periods spread over
 * the sea's energy (7-20 s), amplitudes such that the components add to what such a ship
 * does in that sea:
 *   heave  RAO about 1 in beam seas at these periods: amplitudes 2.8 + 1.4 + 0.8 m
 *          (peaks near Hs/2 + a margin)
 *   sway   the orbital motion of the water: 2.5 + 1.2 m
 *   roll   near resonance: 15 + 6 + 5 deg (peaks of 26 deg)
 *   pitch  small in beam seas: 1.5 + 0.8 deg;  yaw 1.0 deg
 * Phases are fixed, periods incommensurate, so an hour never repeats itself exactly.
 */
typedef struct wave_component {
  int axis;               /* 1 sway (east), 2 heave (down), 3 roll, 4 pitch, 5 yaw */
  double amplitude;       /* m or rad */
  double period;          /* s */
  double phase;           /* rad */
} wave_component;

static const wave_component beam_sea[] = {
    {2, 2.8, 12.0, 0.0},        {2, 1.4, 9.1, 1.3},         {2, 0.8, 16.3, 2.9},
    {1, 2.5, 12.0, 1.6},        {1, 1.2, 9.1, 2.4},
    {3, 15.0 * SHIPSIM_DEG, 14.2, 0.4}, {3, 6.0 * SHIPSIM_DEG, 10.3, 2.2},
    {3, 5.0 * SHIPSIM_DEG, 18.7, 4.1},
    {4, 1.5 * SHIPSIM_DEG, 8.9, 0.9},   {4, 0.8 * SHIPSIM_DEG, 6.8, 3.3},
    {5, 1.0 * SHIPSIM_DEG, 13.1, 5.0},
};
#define BEAM_SEA_SPEED 5.0

typedef struct beam_sea_context {
  double scale;
} beam_sea_context;

static void beam_sea_pose(const void *context, double t, double eta[6], double wave[6])
{
  const beam_sea_context *c = context;
  memset(eta, 0, 6 * sizeof eta[0]);
  memset(wave, 0, 6 * sizeof wave[0]);
  for (size_t i = 0; i < sizeof beam_sea / sizeof beam_sea[0]; i++) {
    const wave_component *w = &beam_sea[i];
    wave[w->axis] += c->scale * w->amplitude * sin(2.0 * SHIPSIM_PI * t / w->period + w->phase);
  }
  memcpy(eta, wave, 6 * sizeof eta[0]);
  eta[0] = BEAM_SEA_SPEED * t;
}

static bool beam_sea_sample(void *context, double t, shipsim_motion_sample *out)
{
  sample_from_pose(beam_sea_pose, context, t, out);
  return true;
}

motion_source motion_source_beam_sea(double scale)
{
  beam_sea_context *c = malloc(sizeof *c);
  assert_non_null(c);
  c->scale = scale;
  return (motion_source){beam_sea_sample, c, 0.02, free, 0.0};
}

/* ---- sinusoids, constant acceleration ------------------------------------------------------ */

static void sines_pose(const void *context, double t, double eta[6], double wave[6])
{
  const motion_sines *s = context;
  memset(eta, 0, 6 * sizeof eta[0]);
  eta[2] = s->heave * sin(2.0 * SHIPSIM_PI * t / s->heave_period);
  eta[3] = s->roll * sin(2.0 * SHIPSIM_PI * t / s->roll_period);
  eta[4] = s->pitch * sin(2.0 * SHIPSIM_PI * t / s->pitch_period + 0.7);
  memcpy(wave, eta, 6 * sizeof eta[0]);
}

static bool sines_sample(void *context, double t, shipsim_motion_sample *out)
{
  sample_from_pose(sines_pose, context, t, out);
  return true;
}

motion_source motion_source_sines(const motion_sines *sines)
{
  motion_sines *c = malloc(sizeof *c);
  assert_non_null(c);
  *c = *sines;
  return (motion_source){sines_sample, c, 0.02, free, 0.0};
}

typedef struct constant_context {
  double acceleration[6], velocity[6];
} constant_context;

static bool constant_sample(void *context, double t, shipsim_motion_sample *out)
{
  const constant_context *c = context;
  memset(out, 0, sizeof *out);
  out->sim_time_ns = llround(t * 1e9);
  memcpy(out->acceleration, c->acceleration, sizeof out->acceleration);
  memcpy(out->velocity, c->velocity, sizeof out->velocity);
  return true;
}

motion_source motion_source_constant(const double acceleration[6], const double velocity[6])
{
  constant_context *c = calloc(1, sizeof *c);
  assert_non_null(c);
  memcpy(c->acceleration, acceleration, sizeof c->acceleration);
  if (velocity != NULL)
    memcpy(c->velocity, velocity, sizeof c->velocity);
  return (motion_source){constant_sample, c, 0.02, free, 0.0};
}

/* ---- a scenario run by the core ------------------------------------------------------------ */

typedef struct session_context {
  shipsim_scenario *scenario;
  shipsim_session *session;
  int vessel;
} session_context;

static void session_destroy(void *context)
{
  session_context *c = context;
  shipsim_session_destroy(&c->session);
  shipsim_config_free_scenario(&c->scenario);
  free(c);
}

static bool session_sample(void *context, double t, shipsim_motion_sample *out)
{
  session_context *c = context;
  while ((double)shipsim_session_time_ns(c->session) * 1e-9 < t - 1e-9)
    if (shipsim_session_step(c->session) != SHIPSIM_OK)
      return false;
  shipsim_vessel_state state;
  shipsim_vessel_get_state(shipsim_session_vessel(c->session, (unsigned)c->vessel), &state);
  memset(out, 0, sizeof *out);
  out->sim_time_ns = shipsim_session_time_ns(c->session);
  memcpy(out->pose, state.eta, sizeof out->pose);
  memcpy(out->velocity, state.nu, sizeof out->velocity);
  memcpy(out->acceleration, state.nu_dot, sizeof out->acceleration);
  return true;
}

motion_source motion_source_session(const char *scenario)
{
  motion_source none = {NULL, NULL, 0.0, NULL, 0.0};
  char path[4096];
  session_context *c = calloc(1, sizeof *c);
  assert_non_null(c);
  shipsim_diagnostic diag;
  if (shipsim_config_find_scenario(scenario, path, sizeof path) != SHIPSIM_OK ||
      shipsim_config_load_scenario(path, &c->scenario, &diag) != SHIPSIM_OK ||
      (c->session = shipsim_session_create(c->scenario, &diag)) == NULL) {
    session_destroy(c);
    return none;
  }
  c->vessel = shipsim_session_find_vessel(c->session, shipsim_session_own_vessel_id(c->session));
  if (c->vessel < 0)
    c->vessel = 0;
  const double period = (double)shipsim_session_tick_ns(c->session) * 1e-9;
  return (motion_source){session_sample, c, period, session_destroy, 0.0};
}

void motion_source_destroy(motion_source *source)
{
  if (source->destroy != NULL && source->context != NULL)
    source->destroy(source->context);
  source->context = NULL;
}

/* ---- the run loop ------------------------------------------------------------------------ */

void motion_run_stats_init(motion_run_stats *stats)
{
  memset(stats, 0, sizeof *stats);
  stats->min_length = HUGE_VAL;
  stats->max_length = -HUGE_VAL;
}

static void keep_stats(motion_run_stats *s, const shipsim_motion_output *out, double h)
{
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    s->min_length = fmin(s->min_length, out->leg_length[i]);
    s->max_length = fmax(s->max_length, out->leg_length[i]);
    s->max_speed = fmax(s->max_speed, fabs(out->leg_velocity[i]));
    s->max_acceleration = fmax(s->max_acceleration, fabs(out->leg_acceleration[i]));
    if (s->steps > 0)
      s->max_jerk = fmax(s->max_jerk,
                         fabs(out->leg_acceleration[i] - s->last.leg_acceleration[i]) / h);
  }
  s->flags_seen |= out->limit_flags;
  if (out->limit_flags & SHIPSIM_MOTION_LIMIT_POSE_SCALED)
    s->steps_scaled++;
  s->last = *out;
  s->steps++;
}

void motion_run(shipsim_motion_driver *driver, motion_source *source, bool feeding, double h,
                double *now, double until, motion_run_stats *stats, motion_observer observer,
                void *context)
{
  while (*now < until - 1e-12) {
    if (feeding)
      while (source->next_time <= *now + 1e-12) {
        shipsim_motion_sample sample;
        if (!source->sample(source->context, source->next_time, &sample))
          fail_msg("the motion source failed at %.3f s", source->next_time);
        assert_true(shipsim_motion_driver_input(driver, &sample, source->next_time));
        source->next_time += source->period;
      }
    else
      while (source->next_time <= *now + 1e-12)
        source->next_time += source->period;
    shipsim_motion_output out;
    shipsim_motion_driver_step(driver, *now, &out);
    if (stats != NULL)
      keep_stats(stats, &out, h);
    if (observer != NULL && !observer(&out, *now, context))
      return;
    *now += h;
  }
}

void motion_run_engaged(shipsim_motion_driver *driver, motion_source *source, double h,
                        double *now, double until, motion_run_stats *stats,
                        motion_observer observer, void *context)
{
  motion_run(driver, source, true, h, now, 1.0, stats, observer, context);
  const char *why = NULL;
  if (shipsim_motion_driver_engage(driver, *now, &why) != SHIPSIM_OK)
    fail_msg("engage refused: %s", why);
  motion_run(driver, source, true, h, now, until, stats, observer, context);
  assert_int_equal(shipsim_motion_driver_state(driver), SHIPSIM_PLATFORM_ENGAGED);
}
