/*
 * motion_driver.h — the motion-platform driver without DDS: vessel samples in, leg
 * commands out at a fixed rate, with the safety state machine around the pipeline.
 *
 * Every output step (period h = 1 / rate):
 *
 *   input     the cue at the newest sample is reached by linear interpolation: each new
 *             sample starts a segment from where the input is now to that sample, lasting
 *             the measured sample period, so the input is continuous and a new sample
 *             acts at once (the output lags the vessel by about one sample period)
 *   pose      cueing: classical washout (washout.h); replication: replication.h; then the
 *             workspace soft limit per axis (motion_limits.h)
 *   blend     pose = b * pose, b in [0, 1] the engage ramp (ramp.h): 0 = neutral
 *   legs      inverse kinematics (stewart.h), each leg target soft-limited into its
 *             stroke, then a jerk-bounded limiter per leg: stroke, velocity, jerk and
 *             acceleration are never exceeded
 *   reached   forward kinematics of the leg lengths from the last pose reached
 *
 * States (the PlatformState of idl/motion_types.idl):
 *
 *   PARKED       legs at neutral, not moving, whatever arrives. Only engage leaves it,
 *                and only with a fresh vessel state.
 *   ENGAGING     b ramps 0 -> 1 over engage_time; then ENGAGED.
 *   ENGAGED      following the cue.
 *   DISENGAGING  b ramps to 0 over disengage_time; at neutral -> PARKED.
 *   PARKING      no vessel state for state_timeout (or DDS reported the deadline
 *                missed): b ramps to 0 over park_time on the last input held; at neutral
 *                -> PARKED. Never re-engages by itself.
 *   FAULT        the kinematics failed (no forward solution, a value not finite): the
 *                legs go to their neutral lengths through the limiters; disengage clears
 *                it once they are there.
 */
#ifndef SHIPSIM_MOTION_DRIVER_H
#define SHIPSIM_MOTION_DRIVER_H

#include <stdbool.h>
#include <stdint.h>

#include "cue.h"
#include "platform_config.h"

/* Same order and meaning as shipsim::PlatformState / PlatformMode (motion_types.idl). */
typedef enum shipsim_platform_state {
  SHIPSIM_PLATFORM_PARKED,
  SHIPSIM_PLATFORM_ENGAGING,
  SHIPSIM_PLATFORM_ENGAGED,
  SHIPSIM_PLATFORM_DISENGAGING,
  SHIPSIM_PLATFORM_PARKING,
  SHIPSIM_PLATFORM_FAULT
} shipsim_platform_state;

typedef enum shipsim_platform_mode {
  SHIPSIM_PLATFORM_CUEING,
  SHIPSIM_PLATFORM_REPLICATION
} shipsim_platform_mode;

/* Same bits as shipsim::LIMIT_* (motion_types.idl). */
#define SHIPSIM_MOTION_LIMIT_LEG_STROKE 1u
#define SHIPSIM_MOTION_LIMIT_LEG_VELOCITY 2u
#define SHIPSIM_MOTION_LIMIT_LEG_ACCELERATION 4u
#define SHIPSIM_MOTION_LIMIT_POSE_SCALED 8u
#define SHIPSIM_MOTION_LIMIT_STATE_LOST 16u

/* One output step. Plain value. */
typedef struct shipsim_motion_output {
  uint64_t sequence;                    /* 1, 2, 3, ... */
  shipsim_platform_state state;
  shipsim_platform_mode mode;
  int64_t sim_time_ns;                  /* sim time of the input this output follows */
  double leg_length[SHIPSIM_STEWART_LEGS];        /* m */
  double leg_velocity[SHIPSIM_STEWART_LEGS];      /* m/s */
  double leg_acceleration[SHIPSIM_STEWART_LEGS];  /* m/s^2 */
  double pose_command[6];               /* after limits and blend: x y z m, roll pitch yaw rad */
  double pose_reached[6];               /* forward kinematics of leg_length */
  double cue_specific_force[3];         /* m/s^2, body frame, at the cue point (unscaled) */
  double cue_angular_velocity[3];       /* rad/s */
  unsigned limit_flags;                 /* SHIPSIM_MOTION_LIMIT_* */
  double input_latency;                 /* s from the newest sample's arrival; -1 if none */
  double blend;                         /* b */
} shipsim_motion_output;

typedef struct shipsim_motion_driver shipsim_motion_driver;

/*
 * A driver for `config` (borrowed: it must outlive the driver) in `mode`, stepping at
 * rate_hz, with the cue at cue_point (body frame, m; NULL: the config's). Starts PARKED.
 * Returns NULL with diag filled if the rate does not suit the filters.
 */
shipsim_motion_driver *shipsim_motion_driver_create(const shipsim_platform_config *config,
                                                    shipsim_platform_mode mode, double rate_hz,
                                                    const double cue_point[3],
                                                    shipsim_diagnostic *diag);
void shipsim_motion_driver_destroy(shipsim_motion_driver **driver);

/*
 * The output periods may run up to `fraction` (in [0, 0.1]) shorter than 1 / rate (the
 * station moves its tick phase): the leg limiters then keep velocity and acceleration to
 * (1 - fraction) and (1 - fraction)^2 of the limits (the jerk to (1 - fraction)^3), so that the legs stay within them
 * in real time too. Only while PARKED; returns SHIPSIM_OK, SHIPSIM_E_STATE or
 * SHIPSIM_E_RANGE.
 */
int shipsim_motion_driver_set_period_tolerance(shipsim_motion_driver *driver, double fraction);

/*
 * A vessel sample arrived at wall time `now` (s, monotonic). Returns false (and ignores
 * it) if a value is not finite.
 */
bool shipsim_motion_driver_input(shipsim_motion_driver *driver,
                                 const shipsim_motion_sample *sample, double now);

/* DDS reported that VesselState missed its deadline: the state counts as lost now. */
void shipsim_motion_driver_input_lost(shipsim_motion_driver *driver);

/* True if a sample arrived within state_timeout of `now` and none was reported lost. */
bool shipsim_motion_driver_input_fresh(const shipsim_motion_driver *driver, double now);

/*
 * Operator commands. Return SHIPSIM_OK, or SHIPSIM_E_STATE with *why (static text) saying
 * why not: engage needs a fresh vessel state and is refused in FAULT; disengage in FAULT
 * needs the legs back at neutral.
 */
int shipsim_motion_driver_engage(shipsim_motion_driver *driver, double now, const char **why);
int shipsim_motion_driver_disengage(shipsim_motion_driver *driver, const char **why);

/* One output step at wall time `now`. */
void shipsim_motion_driver_step(shipsim_motion_driver *driver, double now,
                                shipsim_motion_output *out);

shipsim_platform_state shipsim_motion_driver_state(const shipsim_motion_driver *driver);

/* "parked", "engaging", ... and "cueing", "replication". */
const char *shipsim_platform_state_name(shipsim_platform_state state);
const char *shipsim_platform_mode_name(shipsim_platform_mode mode);

#endif
