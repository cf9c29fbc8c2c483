/*
 * platform_config.c — a platform file (config/platforms/NAME.yaml) ->
 * shipsim_platform_config, through the config library's YAML pipeline
 * (shipsim/config_yaml.h: libcyaml schema, libyaml line numbers, strict scalars), so a
 * mistake is reported as FILE:LINE: field 'legs.max_length': ... like every other config
 * file of the project.
 *
 * Required: name, geometry.base_joints, geometry.platform_joints (6 x [x y z] m each),
 * legs.min_length, legs.max_length, legs.max_velocity, legs.max_acceleration.
 * Everything else is optional, with these defaults:
 *
 *   key                                  default  why
 *   -----------------------------------  -------  ---------------------------------------
 *   description                          none
 *   legs.stroke_margin                   0.01 m   soft stops: the limiters never use the
 *                                                 last centimetre of stroke
 *   legs.stroke_knee                     0.8      leg targets are compressed in the outer
 *                                                 20 % of the half-stroke (motion_limits.h)
 *   legs.limiter_bandwidth               30 rad/s the limiters recover a tracking error in
 *                                                 ~0.1 s, far above the cue's 0.05-2 Hz
 *   legs.max_jerk                        100 m/s^3 the leg limiters bound the jerk too:
 *                                                 a_max (8 m/s^2) is reached in 0.08 s;
 *                                                 a clip reverses a_max in one step
 *                                                 (3 200 m/s^3 at 200 Hz)
 *   workspace.surge, sway                0.2 m    (each way) a margin inside what each
 *   workspace.heave                      0.15 m   axis reaches alone on a 1.5 m-class
 *   workspace.roll_deg, pitch_deg        15 deg   hexapod, for combined motion
 *   workspace.yaw_deg                    15 deg
 *   workspace.knee                       0.7      compression starts at 70 % of a limit
 *   cue_point                            0 0 0    the body origin; give the bridge
 *   rotation_centre                      0 0 0    the motion reference point
 *   safety.engage_time, disengage_time   3 s      quintic ramp: peak jerk 60 d / T^3, i.e.
 *                                                 2.2 d per s^3 for a cue offset d
 *   safety.park_time                     3 s      the same ramp back to neutral
 *   safety.state_timeout                 0.5 s    the VesselState deadline (idl/README.md)
 *   cueing.specific_force_scale          0.5      Reid & Nahon (1985) scale the cue by
 *   cueing.angular_velocity_scale        0.5      0.5-0.7 so a hexapod can follow it
 *   cueing.specific_force_limit          2 m/s^2  about 0.2 g after scaling
 *   cueing.angular_velocity_limit_deg_s  10 10 6  roll/pitch/yaw, after scaling
 *   cueing.translation_omega             1.5 3 3.5 rad/s  second-order part of the
 *   cueing.translation_zeta              1        translational high-pass, critically
 *   cueing.translation_break             0.3 rad/s damped, with the first-order break of
 *                                                 Reid & Nahon's third-order filter. A
 *                                                 ship's wave-frequency accelerations
 *                                                 (periods 5-20 s) would need metres of
 *                                                 travel (the bridge, 24 m up, feels
 *                                                 1.5 times the roll's g sin(phi)); these
 *                                                 corners keep the sway and heave of an
 *                                                 Hs 8 m beam sea within +-0.14 m at the
 *                                                 bridge while passing the onsets of
 *                                                 manoeuvres
 *   cueing.rotation_omega                0.1 0.1 0.3 rad/s  roll and pitch of a ship are
 *   cueing.rotation_zeta                 1        oscillations (GM restores them) at
 *                                                 0.3-1.3 rad/s: a corner a decade below
 *                                                 passes them; yaw washes out faster, a
 *                                                 steady turn is a sustained rate
 *   cueing.tilt_coordination             true
 *   cueing.tilt_omega, tilt_zeta         2 rad/s, 1  low-pass of the tilt target
 *   cueing.tilt_rate_limit_deg_s         3 deg/s  below the semicircular canals' threshold
 *                                                 (Reid & Nahon 1985; Groen & Bles 2004,
 *                                                 J. Vestibular Research 14(5))
 *   cueing.tilt_acceleration_limit_deg_s2 8       the tilt starts and stops smoothly
 *   cueing.tilt_limit_deg                10 deg   0.17 g of sustained specific force
 *   replication.heave_scale ... yaw_scale 1       reproduce as it is
 */
#include "platform_config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "motion_math.h"
#include "shipsim/config_yaml.h"

#define DEG SHIPSIM_MOTION_DEG

/* ---- what the file holds: a pointer for every optional value (NULL = left out) ------- */

typedef struct raw_geometry {
  double base_joints[SHIPSIM_STEWART_LEGS][3];
  double platform_joints[SHIPSIM_STEWART_LEGS][3];
} raw_geometry;

typedef struct raw_legs {
  double min_length, max_length, max_velocity, max_acceleration;
  double *stroke_margin, *stroke_knee, *limiter_bandwidth, *max_jerk;
} raw_legs;

typedef struct raw_workspace {
  double *surge, *sway, *heave, *roll_deg, *pitch_deg, *yaw_deg, *knee;
} raw_workspace;

typedef struct raw_safety {
  double *engage_time, *disengage_time, *park_time, *state_timeout;
} raw_safety;

typedef struct raw_cueing {
  double *specific_force_scale, *specific_force_limit;
  double *angular_velocity_scale, *angular_velocity_limit_deg_s;
  double *translation_omega, *translation_zeta, *translation_break;
  double *rotation_omega, *rotation_zeta;
  bool *tilt_coordination;
  double *tilt_omega, *tilt_zeta, *tilt_rate_limit_deg_s, *tilt_acceleration_limit_deg_s2;
  double *tilt_limit_deg;
} raw_cueing;

typedef struct raw_replication {
  double *heave_scale, *roll_scale, *pitch_scale, *yaw_scale;
} raw_replication;

typedef struct raw_platform {
  char *name;
  char *description;
  raw_geometry geometry;
  raw_legs legs;
  raw_workspace workspace;
  double *cue_point;
  double *rotation_centre;
  raw_safety safety;
  raw_cueing cueing;
  raw_replication replication;
} raw_platform;

/* ---- schema --------------------------------------------------------------------------- */

#define REQUIRED CYAML_FLAG_DEFAULT
#define OPTIONAL CYAML_FLAG_OPTIONAL
#define OPTIONAL_ARRAY (CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL)

static const cyaml_schema_value_t number = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_value_t point = {
    CYAML_VALUE_SEQUENCE_FIXED(CYAML_FLAG_DEFAULT, double, &number, 3),
};

static const cyaml_schema_field_t geometry_fields[] = {
    CYAML_FIELD_SEQUENCE_FIXED("base_joints", REQUIRED, raw_geometry, base_joints, &point,
                               SHIPSIM_STEWART_LEGS),
    CYAML_FIELD_SEQUENCE_FIXED("platform_joints", REQUIRED, raw_geometry, platform_joints,
                               &point, SHIPSIM_STEWART_LEGS),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t legs_fields[] = {
    CYAML_FIELD_FLOAT("min_length", REQUIRED, raw_legs, min_length),
    CYAML_FIELD_FLOAT("max_length", REQUIRED, raw_legs, max_length),
    CYAML_FIELD_FLOAT("max_velocity", REQUIRED, raw_legs, max_velocity),
    CYAML_FIELD_FLOAT("max_acceleration", REQUIRED, raw_legs, max_acceleration),
    CYAML_FIELD_FLOAT_PTR("stroke_margin", OPTIONAL, raw_legs, stroke_margin),
    CYAML_FIELD_FLOAT_PTR("stroke_knee", OPTIONAL, raw_legs, stroke_knee),
    CYAML_FIELD_FLOAT_PTR("limiter_bandwidth", OPTIONAL, raw_legs, limiter_bandwidth),
    CYAML_FIELD_FLOAT_PTR("max_jerk", OPTIONAL, raw_legs, max_jerk),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t workspace_fields[] = {
    CYAML_FIELD_FLOAT_PTR("surge", OPTIONAL, raw_workspace, surge),
    CYAML_FIELD_FLOAT_PTR("sway", OPTIONAL, raw_workspace, sway),
    CYAML_FIELD_FLOAT_PTR("heave", OPTIONAL, raw_workspace, heave),
    CYAML_FIELD_FLOAT_PTR("roll_deg", OPTIONAL, raw_workspace, roll_deg),
    CYAML_FIELD_FLOAT_PTR("pitch_deg", OPTIONAL, raw_workspace, pitch_deg),
    CYAML_FIELD_FLOAT_PTR("yaw_deg", OPTIONAL, raw_workspace, yaw_deg),
    CYAML_FIELD_FLOAT_PTR("knee", OPTIONAL, raw_workspace, knee),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t safety_fields[] = {
    CYAML_FIELD_FLOAT_PTR("engage_time", OPTIONAL, raw_safety, engage_time),
    CYAML_FIELD_FLOAT_PTR("disengage_time", OPTIONAL, raw_safety, disengage_time),
    CYAML_FIELD_FLOAT_PTR("park_time", OPTIONAL, raw_safety, park_time),
    CYAML_FIELD_FLOAT_PTR("state_timeout", OPTIONAL, raw_safety, state_timeout),
    CYAML_FIELD_END,
};

#define AXES_FIELD(key, member) \
  CYAML_FIELD_SEQUENCE_FIXED(key, OPTIONAL_ARRAY, raw_cueing, member, &number, 3)

static const cyaml_schema_field_t cueing_fields[] = {
    AXES_FIELD("specific_force_scale", specific_force_scale),
    AXES_FIELD("specific_force_limit", specific_force_limit),
    AXES_FIELD("angular_velocity_scale", angular_velocity_scale),
    AXES_FIELD("angular_velocity_limit_deg_s", angular_velocity_limit_deg_s),
    AXES_FIELD("translation_omega", translation_omega),
    AXES_FIELD("translation_zeta", translation_zeta),
    AXES_FIELD("translation_break", translation_break),
    AXES_FIELD("rotation_omega", rotation_omega),
    AXES_FIELD("rotation_zeta", rotation_zeta),
    CYAML_FIELD_BOOL_PTR("tilt_coordination", OPTIONAL, raw_cueing, tilt_coordination),
    CYAML_FIELD_FLOAT_PTR("tilt_omega", OPTIONAL, raw_cueing, tilt_omega),
    CYAML_FIELD_FLOAT_PTR("tilt_zeta", OPTIONAL, raw_cueing, tilt_zeta),
    CYAML_FIELD_FLOAT_PTR("tilt_rate_limit_deg_s", OPTIONAL, raw_cueing, tilt_rate_limit_deg_s),
    CYAML_FIELD_FLOAT_PTR("tilt_acceleration_limit_deg_s2", OPTIONAL, raw_cueing,
                          tilt_acceleration_limit_deg_s2),
    CYAML_FIELD_FLOAT_PTR("tilt_limit_deg", OPTIONAL, raw_cueing, tilt_limit_deg),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t replication_fields[] = {
    CYAML_FIELD_FLOAT_PTR("heave_scale", OPTIONAL, raw_replication, heave_scale),
    CYAML_FIELD_FLOAT_PTR("roll_scale", OPTIONAL, raw_replication, roll_scale),
    CYAML_FIELD_FLOAT_PTR("pitch_scale", OPTIONAL, raw_replication, pitch_scale),
    CYAML_FIELD_FLOAT_PTR("yaw_scale", OPTIONAL, raw_replication, yaw_scale),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t platform_fields[] = {
    CYAML_FIELD_STRING_PTR("name", REQUIRED, raw_platform, name, 0, CYAML_UNLIMITED),
    CYAML_FIELD_STRING_PTR("description", OPTIONAL, raw_platform, description, 0,
                           CYAML_UNLIMITED),
    CYAML_FIELD_MAPPING("geometry", REQUIRED, raw_platform, geometry, geometry_fields),
    CYAML_FIELD_MAPPING("legs", REQUIRED, raw_platform, legs, legs_fields),
    CYAML_FIELD_MAPPING("workspace", OPTIONAL, raw_platform, workspace, workspace_fields),
    CYAML_FIELD_SEQUENCE_FIXED("cue_point", OPTIONAL_ARRAY, raw_platform, cue_point, &number, 3),
    CYAML_FIELD_SEQUENCE_FIXED("rotation_centre", OPTIONAL_ARRAY, raw_platform,
                               rotation_centre, &number, 3),
    CYAML_FIELD_MAPPING("safety", OPTIONAL, raw_platform, safety, safety_fields),
    CYAML_FIELD_MAPPING("cueing", OPTIONAL, raw_platform, cueing, cueing_fields),
    CYAML_FIELD_MAPPING("replication", OPTIONAL, raw_platform, replication,
                        replication_fields),
    CYAML_FIELD_END,
};

static const cyaml_schema_value_t platform_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, raw_platform, platform_fields),
};

/* ---- raw -> public, with the defaults ------------------------------------------------- */

static double or_default(const double *given, double fallback)
{
  return given != NULL ? *given : fallback;
}

/* out[i] = given[i] * unit, or fallback[i] * unit. */
static void axes(const double *given, const double fallback[3], double unit, double out[3])
{
  for (int i = 0; i < 3; i++)
    out[i] = (given != NULL ? given[i] : fallback[i]) * unit;
}

static void build_washout(const raw_cueing *raw, shipsim_washout_params *w)
{
  static const double half[3] = {0.5, 0.5, 0.5}, force_limit[3] = {2.0, 2.0, 2.0};
  static const double rate_limit[3] = {10.0, 10.0, 6.0};
  static const double translation_omega[3] = {1.5, 3.0, 3.5}, ones[3] = {1.0, 1.0, 1.0};
  static const double translation_break[3] = {0.3, 0.3, 0.3};
  static const double rotation_omega[3] = {0.1, 0.1, 0.3};
  axes(raw->specific_force_scale, half, 1.0, w->specific_force_scale);
  axes(raw->specific_force_limit, force_limit, 1.0, w->specific_force_limit);
  axes(raw->angular_velocity_scale, half, 1.0, w->angular_velocity_scale);
  axes(raw->angular_velocity_limit_deg_s, rate_limit, DEG, w->angular_velocity_limit);
  axes(raw->translation_omega, translation_omega, 1.0, w->translation_omega);
  axes(raw->translation_zeta, ones, 1.0, w->translation_zeta);
  axes(raw->translation_break, translation_break, 1.0, w->translation_break);
  axes(raw->rotation_omega, rotation_omega, 1.0, w->rotation_omega);
  axes(raw->rotation_zeta, ones, 1.0, w->rotation_zeta);
  w->tilt_coordination = raw->tilt_coordination != NULL ? *raw->tilt_coordination : true;
  w->tilt_omega = or_default(raw->tilt_omega, 2.0);
  w->tilt_zeta = or_default(raw->tilt_zeta, 1.0);
  w->tilt_rate_limit = or_default(raw->tilt_rate_limit_deg_s, 3.0) * DEG;
  w->tilt_acceleration_limit = or_default(raw->tilt_acceleration_limit_deg_s2, 8.0) * DEG;
  w->tilt_limit = or_default(raw->tilt_limit_deg, 10.0) * DEG;
}

static int build_platform(const raw_platform *raw, shipsim_platform_config *c)
{
  if (shipsim_config_copy_text(raw->name, &c->name) != SHIPSIM_OK ||
      shipsim_config_copy_text(raw->description, &c->description) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;
  shipsim_stewart_geometry *g = &c->geometry;
  memcpy(g->base, raw->geometry.base_joints, sizeof g->base);
  memcpy(g->platform, raw->geometry.platform_joints, sizeof g->platform);
  g->min_length = raw->legs.min_length;
  g->max_length = raw->legs.max_length;
  g->max_velocity = raw->legs.max_velocity;
  g->max_acceleration = raw->legs.max_acceleration;
  c->stroke_margin = or_default(raw->legs.stroke_margin, 0.01);
  c->stroke_knee = or_default(raw->legs.stroke_knee, 0.8);
  c->limiter_bandwidth = or_default(raw->legs.limiter_bandwidth, 30.0);
  c->max_jerk = or_default(raw->legs.max_jerk, 100.0);

  const raw_workspace *w = &raw->workspace;
  c->workspace[0] = or_default(w->surge, 0.2);
  c->workspace[1] = or_default(w->sway, 0.2);
  c->workspace[2] = or_default(w->heave, 0.15);
  c->workspace[3] = or_default(w->roll_deg, 15.0) * DEG;
  c->workspace[4] = or_default(w->pitch_deg, 15.0) * DEG;
  c->workspace[5] = or_default(w->yaw_deg, 15.0) * DEG;
  c->workspace_knee = or_default(w->knee, 0.7);

  static const double origin[3] = {0.0, 0.0, 0.0};
  axes(raw->cue_point, origin, 1.0, c->cue_point);
  axes(raw->rotation_centre, origin, 1.0, c->rotation_centre);

  c->engage_time = or_default(raw->safety.engage_time, 3.0);
  c->disengage_time = or_default(raw->safety.disengage_time, 3.0);
  c->park_time = or_default(raw->safety.park_time, 3.0);
  c->state_timeout = or_default(raw->safety.state_timeout, 0.5);

  build_washout(&raw->cueing, &c->washout);
  const raw_replication *r = &raw->replication;
  c->replication.heave_scale = or_default(r->heave_scale, 1.0);
  c->replication.roll_scale = or_default(r->roll_scale, 1.0);
  c->replication.pitch_scale = or_default(r->pitch_scale, 1.0);
  c->replication.yaw_scale = or_default(r->yaw_scale, 1.0);
  return SHIPSIM_OK;
}

void shipsim_platform_config_free(shipsim_platform_config **config)
{
  if (config == NULL || *config == NULL)
    return;
  free((*config)->name);
  free((*config)->description);
  free(*config);
  *config = NULL;
}

int shipsim_platform_config_load(const char *path, shipsim_platform_config **out,
                                 shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  shipsim_config_yaml *yaml = NULL;
  shipsim_platform_config *config = NULL;
  int result;

  if (diag == NULL)
    diag = &scratch;
  shipsim_diagnostic_clear(diag);
  if (path == NULL || out == NULL) {
    shipsim_diagnostic_set(diag, NULL, "no platform file given");
    return SHIPSIM_E_INVALID;
  }
  result = shipsim_config_yaml_load(path, &platform_schema, NULL, &yaml, diag);
  if (result != SHIPSIM_OK)
    return result;

  config = calloc(1, sizeof *config);
  result = config != NULL ? build_platform(shipsim_config_yaml_data(yaml), config)
                          : SHIPSIM_E_NOMEM;
  if (result == SHIPSIM_OK)
    result = shipsim_platform_config_check(config, diag);
  if (result == SHIPSIM_E_NOMEM) {
    shipsim_diagnostic_set(diag, NULL, "out of memory loading the platform");
    snprintf(diag->file, sizeof diag->file, "%s", path);
    goto free_config;
  }
  if (result != SHIPSIM_OK) {
    shipsim_config_yaml_place(yaml, diag);
    goto free_config;
  }
  shipsim_diagnostic_clear(diag);
  *out = config;
  config = NULL;

free_config:
  shipsim_platform_config_free(&config);
  shipsim_config_yaml_free(&yaml);
  return result;
}

int shipsim_platform_config_find(const char *name, char *buffer, size_t size)
{
  return shipsim_config_find_file(name, "platforms", "SHIPSIM_PLATFORM_DIR", buffer, size);
}
