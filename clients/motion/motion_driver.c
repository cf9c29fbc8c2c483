/*
 * motion_driver.c — the driver's pipeline and safety state machine (motion_driver.h).
 */
#include "motion_driver.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "motion_math.h"
#include "ramp.h"
#include "shipsim/vector3.h"

/* The sample period is measured, smoothed, and kept in this range (s). */
#define PERIOD_MIN 0.002
#define PERIOD_MAX 0.5
#define PERIOD_DEFAULT 0.02
#define PERIOD_SMOOTHING 0.2
/* Legs this close to neutral and this slow count as parked (m, m/s). */
#define SETTLED_LENGTH 1e-7
#define SETTLED_VELOCITY 1e-6
/* Forward kinematics: match the legs to 1e-12 m in at most 20 Newton steps. */
#define FORWARD_TOLERANCE 1e-12
#define FORWARD_ITERATIONS 20

struct shipsim_motion_driver {
  const shipsim_platform_config *config;
  shipsim_platform_mode mode;
  double h;
  double cue_point[3];
  shipsim_platform_state state;
  shipsim_washout washout;
  shipsim_ramp ramp;
  shipsim_motion_limiter legs[SHIPSIM_STEWART_LEGS];
  double reached[6];          /* pose of the platform frame (motion reference point) */
  uint64_t sequence;
  bool have_input, lost;
  double last_arrival, period, segment_start;
  unsigned arrivals;
  shipsim_cue from, to;
};

const char *shipsim_platform_state_name(shipsim_platform_state state)
{
  switch (state) {
  case SHIPSIM_PLATFORM_PARKED: return "parked";
  case SHIPSIM_PLATFORM_ENGAGING: return "engaging";
  case SHIPSIM_PLATFORM_ENGAGED: return "engaged";
  case SHIPSIM_PLATFORM_DISENGAGING: return "disengaging";
  case SHIPSIM_PLATFORM_PARKING: return "parking";
  case SHIPSIM_PLATFORM_FAULT: return "FAULT";
  }
  return "?";
}

const char *shipsim_platform_mode_name(shipsim_platform_mode mode)
{
  return mode == SHIPSIM_PLATFORM_REPLICATION ? "replication" : "cueing";
}

static void park_legs(shipsim_motion_driver *d)
{
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    shipsim_motion_limiter_reset(&d->legs[i], d->config->neutral_lengths[i]);
  memset(d->reached, 0, sizeof d->reached);
  shipsim_ramp_init(&d->ramp, 0.0);
}

shipsim_motion_driver *shipsim_motion_driver_create(const shipsim_platform_config *config,
                                                    shipsim_platform_mode mode, double rate_hz,
                                                    const double cue_point[3],
                                                    shipsim_diagnostic *diag)
{
  if (!(rate_hz > 0.0) || !isfinite(rate_hz)) {
    shipsim_diagnostic_set(diag, "rate", "must be a positive number of Hz");
    return NULL;
  }
  shipsim_motion_driver *d = calloc(1, sizeof *d);
  if (d == NULL) {
    shipsim_diagnostic_set(diag, NULL, "out of memory");
    return NULL;
  }
  d->config = config;
  d->mode = mode;
  d->h = 1.0 / rate_hz;
  memcpy(d->cue_point, cue_point != NULL ? cue_point : config->cue_point, sizeof d->cue_point);
  d->period = PERIOD_DEFAULT;
  const shipsim_stewart_geometry *g = &config->geometry;
  bool ok = shipsim_washout_init(&d->washout, &config->washout, d->h, config->limiter_bandwidth);
  for (int i = 0; ok && i < SHIPSIM_STEWART_LEGS; i++)
    ok = shipsim_motion_limiter_init(&d->legs[i], g->min_length, g->max_length, g->max_velocity,
                                     g->max_acceleration, config->limiter_bandwidth, d->h,
                                     config->neutral_lengths[i]) &&
         shipsim_motion_limiter_set_jerk(&d->legs[i], config->max_jerk);
  if (!ok) {
    shipsim_diagnostic_set(diag, "rate",
                           "%.0f Hz is too coarse a step for the washout filters of this "
                           "platform (|A| h must stay below 0.5)", rate_hz);
    free(d);
    return NULL;
  }
  shipsim_cue_at_rest(&d->from);
  d->to = d->from;
  park_legs(d);
  d->state = SHIPSIM_PLATFORM_PARKED;
  return d;
}

void shipsim_motion_driver_destroy(shipsim_motion_driver **driver)
{
  if (driver == NULL || *driver == NULL)
    return;
  free(*driver);
  *driver = NULL;
}

int shipsim_motion_driver_set_period_tolerance(shipsim_motion_driver *d, double fraction)
{
  if (!(fraction >= 0.0 && fraction <= 0.1))
    return SHIPSIM_E_RANGE;
  if (d->state != SHIPSIM_PLATFORM_PARKED)
    return SHIPSIM_E_STATE;
  const shipsim_stewart_geometry *g = &d->config->geometry;
  const double keep = 1.0 - fraction;
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    if (!shipsim_motion_limiter_init(&d->legs[i], g->min_length, g->max_length,
                                     keep * g->max_velocity, keep * keep * g->max_acceleration,
                                     d->config->limiter_bandwidth, d->h,
                                     d->config->neutral_lengths[i]) ||
        !shipsim_motion_limiter_set_jerk(&d->legs[i], keep * keep * keep * d->config->max_jerk))
      return SHIPSIM_E_RANGE;
  return SHIPSIM_OK;
}

shipsim_platform_state shipsim_motion_driver_state(const shipsim_motion_driver *driver)
{
  return driver->state;
}

/* The input now: from `from` to `to` over the measured sample period. */
static void current_cue(const shipsim_motion_driver *d, double now, shipsim_cue *out)
{
  double t = (now - d->segment_start) / d->period;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  shipsim_cue_interpolate(&d->from, &d->to, t, d->period, out);
}

bool shipsim_motion_driver_input(shipsim_motion_driver *d, const shipsim_motion_sample *sample,
                                 double now)
{
  shipsim_cue cue;
  if (!shipsim_cue_from_sample(sample, d->cue_point, &cue))
    return false;
  if (!d->have_input) {
    d->from = cue;
  } else {
    shipsim_cue here;
    current_cue(d, now, &here);
    d->from = here;
    double interval = now - d->last_arrival;
    interval = interval < PERIOD_MIN ? PERIOD_MIN : (interval > PERIOD_MAX ? PERIOD_MAX : interval);
    d->period = d->arrivals == 1 ? interval : d->period + PERIOD_SMOOTHING * (interval - d->period);
  }
  d->to = cue;
  d->segment_start = now;
  d->last_arrival = now;
  d->have_input = true;
  d->lost = false;
  d->arrivals++;
  return true;
}

void shipsim_motion_driver_input_lost(shipsim_motion_driver *driver)
{
  driver->lost = true;
}

bool shipsim_motion_driver_input_fresh(const shipsim_motion_driver *d, double now)
{
  return d->have_input && !d->lost && now - d->last_arrival <= d->config->state_timeout;
}

int shipsim_motion_driver_engage(shipsim_motion_driver *d, double now, const char **why)
{
  static const char *no_state = "no fresh vessel state (is the server running, and the vessel id right?)";
  switch (d->state) {
  case SHIPSIM_PLATFORM_ENGAGING:
  case SHIPSIM_PLATFORM_ENGAGED:
    return SHIPSIM_OK;
  case SHIPSIM_PLATFORM_FAULT:
    *why = "the platform is in FAULT: disengage to clear it once it is at neutral";
    return SHIPSIM_E_STATE;
  case SHIPSIM_PLATFORM_PARKED:
    if (!shipsim_motion_driver_input_fresh(d, now)) {
      *why = no_state;
      return SHIPSIM_E_STATE;
    }
    if (d->mode == SHIPSIM_PLATFORM_CUEING) {
      shipsim_cue cue;
      current_cue(d, now, &cue);
      shipsim_washout_reset(&d->washout, &cue);
    }
    break;
  case SHIPSIM_PLATFORM_DISENGAGING:
  case SHIPSIM_PLATFORM_PARKING:
    if (!shipsim_motion_driver_input_fresh(d, now)) {
      *why = no_state;
      return SHIPSIM_E_STATE;
    }
    break;
  }
  /* Every move takes its full time, even from part of the way: a shorter move from a
   * moving blend would need a larger jerk. */
  shipsim_ramp_start(&d->ramp, 1.0, d->config->engage_time);
  d->state = SHIPSIM_PLATFORM_ENGAGING;
  return SHIPSIM_OK;
}

static bool legs_settled(const shipsim_motion_driver *d)
{
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    if (fabs(d->legs[i].position - d->config->neutral_lengths[i]) > SETTLED_LENGTH ||
        fabs(d->legs[i].velocity) > SETTLED_VELOCITY)
      return false;
  return true;
}

int shipsim_motion_driver_disengage(shipsim_motion_driver *d, const char **why)
{
  switch (d->state) {
  case SHIPSIM_PLATFORM_PARKED:
  case SHIPSIM_PLATFORM_DISENGAGING:
  case SHIPSIM_PLATFORM_PARKING:
    return SHIPSIM_OK;
  case SHIPSIM_PLATFORM_FAULT:
    if (!legs_settled(d)) {
      *why = "the legs are still returning to neutral";
      return SHIPSIM_E_STATE;
    }
    park_legs(d);
    d->state = SHIPSIM_PLATFORM_PARKED;
    return SHIPSIM_OK;
  case SHIPSIM_PLATFORM_ENGAGING:
  case SHIPSIM_PLATFORM_ENGAGED:
    break;
  }
  shipsim_ramp_start(&d->ramp, 0.0, d->config->disengage_time);
  d->state = SHIPSIM_PLATFORM_DISENGAGING;
  return SHIPSIM_OK;
}

/* Pose of the platform frame for a pose about the rotation centre c: p = s + c - R c. */
static void about_centre(const double c[3], const double pose[6], double q[6], double sign)
{
  double r[9], rc[3];
  shipsim_rotation_zyx(pose[3], pose[4], pose[5], r);
  shipsim_mat3_vec(r, c, rc);
  for (int k = 0; k < 3; k++)
    q[k] = pose[k] + sign * (c[k] - rc[k]);
  q[3] = pose[3];
  q[4] = pose[4];
  q[5] = pose[5];
}

/* The pose the pipeline asks for now (before the blend), with the workspace limit. */
static unsigned pipeline_pose(shipsim_motion_driver *d, const shipsim_cue *cue, double pose[6])
{
  if (d->mode == SHIPSIM_PLATFORM_CUEING)
    shipsim_washout_step(&d->washout, cue, pose);
  else
    shipsim_replication_pose(&d->config->replication, cue, pose);
  bool compressed = d->mode == SHIPSIM_PLATFORM_CUEING && d->washout.compressed;
  for (int k = 0; k < 6; k++)
    pose[k] = shipsim_motion_soft_limit(pose[k], d->config->workspace[k],
                                        d->config->workspace_knee, &compressed);
  return compressed ? SHIPSIM_MOTION_LIMIT_POSE_SCALED : 0u;
}

static unsigned limiter_flags(unsigned shaped)
{
  unsigned flags = 0;
  if (shaped & SHIPSIM_LIMITER_STROKE)
    flags |= SHIPSIM_MOTION_LIMIT_LEG_STROKE;
  if (shaped & SHIPSIM_LIMITER_VELOCITY)
    flags |= SHIPSIM_MOTION_LIMIT_LEG_VELOCITY;
  if (shaped & SHIPSIM_LIMITER_ACCELERATION)
    flags |= SHIPSIM_MOTION_LIMIT_LEG_ACCELERATION;
  return flags;
}

/* Drive each leg towards target[i] through its soft stroke limit and limiter. */
static unsigned drive_legs(shipsim_motion_driver *d, const double target[SHIPSIM_STEWART_LEGS])
{
  const shipsim_platform_config *c = d->config;
  const double low = c->geometry.min_length + c->stroke_margin;
  const double high = c->geometry.max_length - c->stroke_margin;
  unsigned flags = 0;
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    bool compressed = false;
    double length = shipsim_motion_soft_limit_range(target[i], low, high, c->stroke_knee,
                                                    &compressed);
    if (compressed)
      flags |= SHIPSIM_MOTION_LIMIT_LEG_STROKE;
    flags |= limiter_flags(shipsim_motion_limiter_step(&d->legs[i], length));
  }
  return flags;
}

static bool finite6(const double *x)
{
  for (int k = 0; k < 6; k++)
    if (!isfinite(x[k]))
      return false;
  return true;
}

/* Forward kinematics of the legs now into d->reached; false if it finds no pose. */
static bool update_reached(shipsim_motion_driver *d)
{
  double lengths[SHIPSIM_STEWART_LEGS];
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    lengths[i] = d->legs[i].position;
  if (shipsim_stewart_forward(&d->config->geometry, lengths, d->reached, FORWARD_TOLERANCE,
                              FORWARD_ITERATIONS) >= 0)
    return true;
  double neutral[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (shipsim_stewart_forward(&d->config->geometry, lengths, neutral, FORWARD_TOLERANCE,
                              FORWARD_ITERATIONS) < 0)
    return false;
  memcpy(d->reached, neutral, sizeof neutral);
  return true;
}

/* The moving states: pipeline -> blend -> legs -> reached. */
static unsigned step_moving(shipsim_motion_driver *d, const shipsim_cue *cue,
                            shipsim_motion_output *out)
{
  double pose[6], q[6], targets[SHIPSIM_STEWART_LEGS];
  unsigned flags = pipeline_pose(d, cue, pose);
  shipsim_ramp_step(&d->ramp, d->h);
  for (int k = 0; k < 6; k++)
    out->pose_command[k] = d->ramp.position * pose[k];
  about_centre(d->config->rotation_centre, out->pose_command, q, 1.0);
  shipsim_stewart_inverse(&d->config->geometry, q, targets, NULL);
  if (!finite6(targets)) {
    d->state = SHIPSIM_PLATFORM_FAULT;
    return flags;
  }
  flags |= drive_legs(d, targets);
  if (!update_reached(d))
    d->state = SHIPSIM_PLATFORM_FAULT;
  return flags;
}

static void advance_state(shipsim_motion_driver *d)
{
  const bool ramp_done = shipsim_ramp_at_rest(&d->ramp);
  switch (d->state) {
  case SHIPSIM_PLATFORM_ENGAGING:
    if (ramp_done)
      d->state = SHIPSIM_PLATFORM_ENGAGED;
    break;
  case SHIPSIM_PLATFORM_DISENGAGING:
  case SHIPSIM_PLATFORM_PARKING:
    if (ramp_done && d->ramp.position == 0.0 && legs_settled(d)) {
      park_legs(d);
      d->state = SHIPSIM_PLATFORM_PARKED;
    }
    break;
  case SHIPSIM_PLATFORM_PARKED:
  case SHIPSIM_PLATFORM_ENGAGED:
  case SHIPSIM_PLATFORM_FAULT:
    break;
  }
}

void shipsim_motion_driver_step(shipsim_motion_driver *d, double now, shipsim_motion_output *out)
{
  memset(out, 0, sizeof *out);
  const bool fresh = shipsim_motion_driver_input_fresh(d, now);
  unsigned flags = fresh ? 0u : SHIPSIM_MOTION_LIMIT_STATE_LOST;
  if (!fresh && (d->state == SHIPSIM_PLATFORM_ENGAGING || d->state == SHIPSIM_PLATFORM_ENGAGED)) {
    shipsim_ramp_start(&d->ramp, 0.0, d->config->park_time);
    d->state = SHIPSIM_PLATFORM_PARKING;
  }
  shipsim_cue cue;
  current_cue(d, now, &cue);

  switch (d->state) {
  case SHIPSIM_PLATFORM_PARKED:
    break; /* never moves: the legs stay exactly at neutral */
  case SHIPSIM_PLATFORM_FAULT:
    flags |= drive_legs(d, d->config->neutral_lengths);
    (void)update_reached(d);
    break;
  case SHIPSIM_PLATFORM_ENGAGING:
  case SHIPSIM_PLATFORM_ENGAGED:
  case SHIPSIM_PLATFORM_DISENGAGING:
  case SHIPSIM_PLATFORM_PARKING:
    flags |= step_moving(d, &cue, out);
    advance_state(d);
    break;
  }

  out->sequence = ++d->sequence;
  out->state = d->state;
  out->mode = d->mode;
  out->sim_time_ns = d->have_input ? llround(cue.sim_time * 1e9) : 0;
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    out->leg_length[i] = d->legs[i].position;
    out->leg_velocity[i] = d->legs[i].velocity;
    out->leg_acceleration[i] = d->legs[i].acceleration;
  }
  if (d->state == SHIPSIM_PLATFORM_PARKED)
    memset(out->pose_command, 0, sizeof out->pose_command);
  about_centre(d->config->rotation_centre, d->reached, out->pose_reached, -1.0);
  memcpy(out->cue_specific_force, cue.specific_force, sizeof out->cue_specific_force);
  memcpy(out->cue_angular_velocity, cue.angular_velocity, sizeof out->cue_angular_velocity);
  out->limit_flags = flags;
  out->input_latency = d->have_input ? now - d->last_arrival : -1.0;
  out->blend = d->ramp.position;
}
