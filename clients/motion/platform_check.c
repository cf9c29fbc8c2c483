/*
 * platform_check.c — is a platform config physically sensible? (shipsim_platform_config_check)
 *
 * Every refusal names the field as it is written in the file, says what was expected
 * and what was found, in the unit of the file (degrees where the key says _deg).
 */
#include "platform_config.h"

#include <math.h>
#include <stdio.h>

#include "motion_math.h"
#include "shipsim/config_yaml.h"

#define DEG SHIPSIM_MOTION_DEG

/* shipsim_config_refuse (shipsim/config_yaml.h): set the field and message, return
 * SHIPSIM_E_CONFIG; the loader then adds the file and line. */
#define refuse shipsim_config_refuse

/* An admissible interval, and how to say it in the file's unit. */
typedef struct range {
  double low, high;       /* in SI units */
  bool low_included;      /* [low, high] rather than (low, high] */
  double unit;            /* SI value of one file unit (DEG for _deg keys) */
  const char *what;       /* the file unit's name */
} range;

static int in_range(shipsim_diagnostic *diag, const char *field, double value, range r)
{
  const bool above = r.low_included ? value >= r.low : value > r.low;
  if (isfinite(value) && above && value <= r.high)
    return SHIPSIM_OK;
  return refuse(diag, field, "must be %s %g and <= %g%s%s, got %g", r.low_included ? ">=" : ">",
                r.low / r.unit, r.high / r.unit, r.what[0] != '\0' ? " " : "", r.what,
                value / r.unit);
}

/* The intervals the checks use. */
#define METRES(low, high) ((range){low, high, false, 1.0, "m"})
#define SECONDS_FROM(low, high) ((range){low, high, true, 1.0, "s"})
#define RADIANS_PER_S(high) ((range){0.0, high, false, 1.0, "rad/s"})
#define DEGREES(high, what) ((range){0.0, (high) * DEG, false, DEG, what})
#define RATIO(high) ((range){0.0, high, false, 1.0, ""})
#define SCALE ((range){0.0, 2.0, true, 1.0, ""})

static int check_points(shipsim_diagnostic *diag, const char *key,
                        const double points[SHIPSIM_STEWART_LEGS][3], double largest)
{
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    for (int k = 0; k < 3; k++)
      if (!isfinite(points[i][k]) || fabs(points[i][k]) > largest) {
        char field[64];
        snprintf(field, sizeof field, "geometry.%s[%d][%d]", key, i, k);
        return refuse(diag, field, "must be a finite coordinate within +-%g m, got %g", largest,
                      points[i][k]);
      }
  return SHIPSIM_OK;
}

static int check_legs(shipsim_platform_config *c, shipsim_diagnostic *diag)
{
  const shipsim_stewart_geometry *g = &c->geometry;
  int r = check_points(diag, "base_joints", g->base, 20.0);
  if (r == SHIPSIM_OK)
    r = check_points(diag, "platform_joints", g->platform, 20.0);
  if (r == SHIPSIM_OK)
    r = in_range(diag, "legs.min_length", g->min_length, METRES(0.0, 50.0));
  if (r == SHIPSIM_OK && !(g->max_length > g->min_length && isfinite(g->max_length)))
    r = refuse(diag, "legs.max_length", "must be > legs.min_length (%g m), got %g",
               g->min_length, g->max_length);
  if (r == SHIPSIM_OK)
    r = in_range(diag, "legs.max_velocity", g->max_velocity, (range){0.0, 20.0, false, 1.0, "m/s"});
  if (r == SHIPSIM_OK)
    r = in_range(diag, "legs.max_acceleration", g->max_acceleration,
                 (range){0.0, 500.0, false, 1.0, "m/s^2"});
  const double stroke = g->max_length - g->min_length;
  if (r == SHIPSIM_OK && !(c->stroke_margin >= 0.0 && c->stroke_margin < 0.25 * stroke))
    r = refuse(diag, "legs.stroke_margin", "must be >= 0 and < a quarter of the stroke "
               "(%g m), got %g", 0.25 * stroke, c->stroke_margin);
  if (r == SHIPSIM_OK && !(c->stroke_knee >= 0.0 && c->stroke_knee <= 0.95))
    r = refuse(diag, "legs.stroke_knee", "must be from 0 to 0.95, got %g", c->stroke_knee);
  if (r == SHIPSIM_OK)
    r = in_range(diag, "legs.limiter_bandwidth", c->limiter_bandwidth, RADIANS_PER_S(1000.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "legs.max_jerk", c->max_jerk, (range){0.0, 1.0e5, false, 1.0, "m/s^3"});
  return r;
}

/* The neutral pose must be inside the usable stroke and away from a singularity. */
static int check_neutral(shipsim_platform_config *c, shipsim_diagnostic *diag)
{
  const shipsim_stewart_geometry *g = &c->geometry;
  const double neutral[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  shipsim_stewart_inverse(g, neutral, c->neutral_lengths, NULL);
  const double low = g->min_length + c->stroke_margin, high = g->max_length - c->stroke_margin;
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    if (!(c->neutral_lengths[i] > low && c->neutral_lengths[i] < high))
      return refuse(diag, c->neutral_lengths[i] <= low ? "legs.min_length" : "legs.max_length",
                    "leg %d is %.4f m long at the neutral pose (geometry), outside its usable "
                    "stroke %.4f .. %.4f m (min_length .. max_length less stroke_margin)", i,
                    c->neutral_lengths[i], low, high);
  double jacobian[36], probe[6] = {1, 1, 1, 1, 1, 1};
  shipsim_stewart_jacobian(g, neutral, jacobian);
  if (!shipsim_motion_solve6(jacobian, probe))
    return refuse(diag, "geometry", "the platform is singular at the neutral pose (its legs "
                  "cannot hold it in every direction): check the joint positions");
  return SHIPSIM_OK;
}

static int check_workspace(const shipsim_platform_config *c, shipsim_diagnostic *diag)
{
  static const char *const fields[6] = {"workspace.surge",    "workspace.sway",
                                        "workspace.heave",    "workspace.roll_deg",
                                        "workspace.pitch_deg", "workspace.yaw_deg"};
  for (int k = 0; k < 6; k++) {
    int r = in_range(diag, fields[k], c->workspace[k],
                     k < 3 ? METRES(0.0, 5.0) : DEGREES(45.0, "deg"));
    if (r != SHIPSIM_OK)
      return r;
  }
  if (!(c->workspace_knee >= 0.0 && c->workspace_knee <= 0.95))
    return refuse(diag, "workspace.knee", "must be from 0 to 0.95, got %g", c->workspace_knee);
  for (int k = 0; k < 3; k++) {
    if (!isfinite(c->cue_point[k]) || fabs(c->cue_point[k]) > 1000.0)
      return refuse(diag, "cue_point", "must be [x, y, z] within +-1000 m of the body origin");
    if (!isfinite(c->rotation_centre[k]) || fabs(c->rotation_centre[k]) > 10.0)
      return refuse(diag, "rotation_centre", "must be [x, y, z] within +-10 m of the motion "
                    "reference point");
  }
  return SHIPSIM_OK;
}

static int check_safety(const shipsim_platform_config *c, shipsim_diagnostic *diag)
{
  int r = in_range(diag, "safety.engage_time", c->engage_time, SECONDS_FROM(0.5, 120.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "safety.disengage_time", c->disengage_time, SECONDS_FROM(0.5, 120.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "safety.park_time", c->park_time, SECONDS_FROM(0.5, 120.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "safety.state_timeout", c->state_timeout, SECONDS_FROM(0.05, 10.0));
  return r;
}

/* Three per-axis values of cueing.KEY in the range. */
static int check_axes(shipsim_diagnostic *diag, const char *key, const double v[3], range r)
{
  for (int i = 0; i < 3; i++) {
    char field[96];
    snprintf(field, sizeof field, "cueing.%s[%d]", key, i);
    int result = in_range(diag, field, v[i], r);
    if (result != SHIPSIM_OK)
      return result;
  }
  return SHIPSIM_OK;
}

static int check_cueing(const shipsim_washout_params *w, shipsim_diagnostic *diag)
{
  int r = check_axes(diag, "specific_force_scale", w->specific_force_scale, SCALE);
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "specific_force_limit", w->specific_force_limit,
                   (range){0.0, 20.0, false, 1.0, "m/s^2"});
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "angular_velocity_scale", w->angular_velocity_scale, SCALE);
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "angular_velocity_limit_deg_s", w->angular_velocity_limit,
                   DEGREES(180.0, "deg/s"));
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "translation_omega", w->translation_omega, RADIANS_PER_S(20.0));
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "translation_zeta", w->translation_zeta, RATIO(5.0));
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "translation_break", w->translation_break, RADIANS_PER_S(20.0));
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "rotation_omega", w->rotation_omega, RADIANS_PER_S(20.0));
  if (r == SHIPSIM_OK)
    r = check_axes(diag, "rotation_zeta", w->rotation_zeta, RATIO(5.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "cueing.tilt_omega", w->tilt_omega, RADIANS_PER_S(20.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "cueing.tilt_zeta", w->tilt_zeta, RATIO(5.0));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "cueing.tilt_rate_limit_deg_s", w->tilt_rate_limit, DEGREES(30.0, "deg/s"));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "cueing.tilt_acceleration_limit_deg_s2", w->tilt_acceleration_limit,
                 DEGREES(300.0, "deg/s^2"));
  if (r == SHIPSIM_OK)
    r = in_range(diag, "cueing.tilt_limit_deg", w->tilt_limit, DEGREES(30.0, "deg"));
  return r;
}

static int check_replication(const shipsim_replication_params *p, shipsim_diagnostic *diag)
{
  const double values[4] = {p->heave_scale, p->roll_scale, p->pitch_scale, p->yaw_scale};
  static const char *const fields[4] = {"replication.heave_scale", "replication.roll_scale",
                                        "replication.pitch_scale", "replication.yaw_scale"};
  for (int i = 0; i < 4; i++) {
    int r = in_range(diag, fields[i], values[i], SCALE);
    if (r != SHIPSIM_OK)
      return r;
  }
  return SHIPSIM_OK;
}

int shipsim_platform_config_check(shipsim_platform_config *c, shipsim_diagnostic *diag)
{
  if (c->name == NULL || c->name[0] == '\0')
    return refuse(diag, "name", "must be a non-empty name");
  int r = check_legs(c, diag);
  if (r == SHIPSIM_OK)
    r = check_neutral(c, diag);
  if (r == SHIPSIM_OK)
    r = check_workspace(c, diag);
  if (r == SHIPSIM_OK)
    r = check_safety(c, diag);
  if (r == SHIPSIM_OK)
    r = check_cueing(&c->washout, diag);
  if (r == SHIPSIM_OK)
    r = check_replication(&c->replication, diag);
  return r;
}
