/*
 * motion_limits.h — keeping a motion inside what the hardware can do, smoothly.
 *
 * Two tools, used in this order by the driver:
 *
 * 1. soft limit (shipsim_motion_soft_limit): a memoryless, C1-continuous compression of
 *    a value into (-limit, +limit): the identity up to knee * limit, then a tanh that
 *    meets it with slope 1 and approaches the limit asymptotically. Applied to the pose
 *    of each axis (the workspace) and to each leg's length target (the stroke), so that a
 *    cue too large is scaled down without a corner; clipping would put a corner in the
 *    position, an infinite acceleration the trainee feels as a knock.
 *
 * 2. second-order limiter (shipsim_motion_limiter): the last guard (the washout tilt; the
 *    legs use it third order, shipsim_motion_limiter_set_jerk, see motion_limits.c). It
 *    follows a target sequence with a double integrator whose acceleration is chosen
 *    every step as
 *
 *        a = a_ff + kp (x_d - x) + kd (v_d - v)     (feed-forward + tracking),
 *
 *    then clamped into the interval of accelerations that keep all three limits:
 *
 *        |a| <= a_max,  |v + a h| <= v_max,
 *        and after the step the leg can still stop before either end of its stroke
 *        with deceleration a_max:  x' + max(v', 0)^2 / (2 a_max) <= x_max (and mirrored).
 *
 *    With x' = x + v' h, v' = v + a h, full braking (a = -a_max) keeps that braking
 *    condition true if it was true before, so the interval is never empty and the limits
 *    are never exceeded, whatever the target does (the condition is the discrete form of
 *    the time-optimal braking curve; cf. Zanasi, Guarino Lo Bianco & Tonielli 2000,
 *    "Nonlinear filters for the generation of smooth trajectories", Automatica 36(3)).
 *    a_ff is the second difference of the target, so a target that is itself within the
 *    limits passes through unchanged (x = x_d exactly); the tracking gains put both
 *    error poles at z = exp(-omega h) (critically damped), and omega <= 4 a_max / v_max
 *    makes a saturated recovery brake early enough not to overshoot a target at rest.
 *    Why second order (position + velocity + acceleration) and not jerk as well: the
 *    actuators' limits are stroke, speed and force (acceleration); the upstream soft
 *    limits keep the guard idle in normal use, and when it acts it acts for a few steps.
 */
#ifndef SHIPSIM_MOTION_LIMITS_H
#define SHIPSIM_MOTION_LIMITS_H

#include <stdbool.h>

/* The identity for |x| <= knee * limit, then limit * (knee + (1 - knee) tanh(...)).
 * limit > 0, knee in [0, 1). Sets *compressed when the value was changed. */
double shipsim_motion_soft_limit(double x, double limit, double knee, bool *compressed);

/* The same into the interval [low, high] around its centre. */
double shipsim_motion_soft_limit_range(double x, double low, double high, double knee,
                                       bool *compressed);

/* Which limit shaped the last step (bits). */
enum {
  SHIPSIM_LIMITER_STROKE = 1,
  SHIPSIM_LIMITER_VELOCITY = 2,
  SHIPSIM_LIMITER_ACCELERATION = 4
};

typedef struct shipsim_motion_limiter {
  double min, max;              /* position range; -HUGE_VAL / HUGE_VAL for none */
  double max_velocity;          /* > 0 */
  double max_acceleration;      /* > 0 */
  double h;                     /* step, s */
  double kp, kd;                /* tracking gains (from omega) */
  double position, velocity, acceleration;
  double target, previous_target;  /* x_d[k], x_d[k-1] */
  /* Third order (shipsim_motion_limiter_set_jerk): jerk bound, x_d[k-2], gains on the
   * acceleration error, the longest braking looked ahead (steps). */
  double max_jerk;              /* HUGE_VAL: second order */
  double older_target;
  double k3[3];                 /* jerk = j_ff + k3 . (x_d - x, v_d - v, a_d - a) */
  int brake_steps;
  double omega;
} shipsim_motion_limiter;

/*
 * Set up a limiter at rest at `position` (which must lie in [min, max]) with tracking
 * bandwidth omega (rad/s; clamped to 4 a_max / v_max). Returns false on a bad value.
 */
bool shipsim_motion_limiter_init(shipsim_motion_limiter *l, double min, double max,
                                 double max_velocity, double max_acceleration, double omega,
                                 double h, double position);

/*
 * Make it third order: the jerk too is bounded by max_jerk (> 0, finite), the stroke,
 * velocity and acceleration limits are kept as before. Call after init; returns false on
 * a bad value. See motion_limits.c for the method.
 */
bool shipsim_motion_limiter_set_jerk(shipsim_motion_limiter *l, double max_jerk);

/* Put the limiter at rest at `position`, with that as its target history. */
void shipsim_motion_limiter_reset(shipsim_motion_limiter *l, double position);

/*
 * One step towards the new target x_d[k+1]. Updates position, velocity and acceleration;
 * returns the SHIPSIM_LIMITER_* bits of the limits that changed the acceleration.
 */
unsigned shipsim_motion_limiter_step(shipsim_motion_limiter *l, double target);

#endif
