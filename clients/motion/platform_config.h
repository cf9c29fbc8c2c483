/*
 * platform_config.h — a motion platform described in a YAML file (config/platforms/):
 * its geometry and leg limits, its workspace, where the cue point is, the safety times,
 * and the parameters of both pipelines. The format, field by field, is in docs/motion.md
 * and at the top of platform_config.c, with every default and its source.
 *
 * Loading refuses what the schema does not know and every value that does not make
 * sense, naming the file, the line and the field:
 *
 *     config/platforms/bad.yaml:14: field 'legs.max_length': must be > legs.min_length ...
 */
#ifndef SHIPSIM_PLATFORM_CONFIG_H
#define SHIPSIM_PLATFORM_CONFIG_H

#include <stddef.h>

#include "replication.h"
#include "shipsim/error.h"
#include "stewart.h"
#include "washout.h"

typedef struct shipsim_platform_config {
  char *name;
  char *description;                    /* may be NULL */
  shipsim_stewart_geometry geometry;
  double stroke_margin;                 /* m kept free at each end of the stroke */
  double workspace[6];                  /* soft pose limits: surge sway heave m, roll pitch yaw rad */
  double workspace_knee;                /* fraction of a limit where compression starts */
  double stroke_knee;                   /* the same for the leg targets */
  double cue_point[3];                  /* body frame, m: the bridge */
  double rotation_centre[3];            /* platform frame, m: rotations turn about it */
  double engage_time, disengage_time;   /* s, neutral <-> cue */
  double park_time;                     /* s, return to neutral when the state is lost */
  double state_timeout;                 /* s without VesselState that counts as lost */
  double limiter_bandwidth;             /* rad/s, tracking of the leg limiters */
  double max_jerk;                      /* m/s^3, each leg (legs.max_jerk) */
  double neutral_lengths[SHIPSIM_STEWART_LEGS];   /* computed: legs at the neutral pose */
  shipsim_washout_params washout;
  shipsim_replication_params replication;
} shipsim_platform_config;

/*
 * Load and check the platform file at `path`. On success *out is owned by the caller
 * (free with shipsim_platform_config_free). Returns SHIPSIM_OK, SHIPSIM_E_IO,
 * SHIPSIM_E_CONFIG or SHIPSIM_E_NOMEM with diag naming file, line and field.
 */
int shipsim_platform_config_load(const char *path, shipsim_platform_config **out,
                                 shipsim_diagnostic *diag);
void shipsim_platform_config_free(shipsim_platform_config **config);

/*
 * Check a filled config (also used on configs built in code) and compute
 * neutral_lengths. Returns SHIPSIM_OK or SHIPSIM_E_CONFIG with diag->field set.
 */
int shipsim_platform_config_check(shipsim_platform_config *config, shipsim_diagnostic *diag);

/*
 * Find a platform by name: an existing path is used as it is; otherwise the first
 * existing <dir>/<name>.yaml for dir in $SHIPSIM_PLATFORM_DIR,
 * $SHIPSIM_CONFIG_DIR/platforms, ./config/platforms and the source tree's
 * config/platforms. Returns SHIPSIM_OK, SHIPSIM_E_NOT_FOUND or SHIPSIM_E_RANGE.
 */
int shipsim_platform_config_find(const char *name, char *buffer, size_t size);

#endif
