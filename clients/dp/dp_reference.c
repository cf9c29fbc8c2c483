/*
 * dp_reference.c — third-order reference model with speed and acceleration limits
 * (shipsim/dp_reference.h).
 *
 * Per DOF (Fossen 2021, sec. 12.1.1, eq. 12.12, the mass-damper-spring filter in cascade
 * with a first-order low-pass, with saturation elements as in Fig. 12.3):
 *   x_d''' = omega^3 (r - x_d) - (2 zeta + 1) omega^2 x_d' - (2 zeta + 1) omega x_d''
 * with r the target, x_d' held within +-max_speed and x_d'' within +-max_acceleration;
 * when a limit is hit the higher derivative stops pushing past it. For heading, r - x_d
 * is wrapped to +-pi so the path takes the short way round. The steady state has
 * x_d = r, zero velocity and acceleration, so a step of the target gives a smooth, limited
 * path with no overshoot for zeta >= 1. Integrated with fixed sub-steps of at most
 * 0.05 s (explicit Euler on the jerk, exact for the limits).
 */
#include "shipsim/dp_reference.h"

#include <math.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define MAX_SUBSTEP 0.05


static double clamp(double x, double limit)
{
  return x > limit ? limit : (x < -limit ? -limit : x);
}

void shipsim_dp_reference_limits_default(shipsim_dp_reference_limits *l)
{
  /* GA-tuned (shipsim-dp tune --seed 1, rounded); the MSS demo's setpoint filter is 30 s */
  l->omega[0] = l->omega[1] = 0.11;
  l->omega[2] = 0.16;
  for (int i = 0; i < 3; i++)
    l->zeta[i] = 1.0;
  l->max_speed[0] = l->max_speed[1] = 0.5;
  l->max_speed[2] = 1.0 * SHIPSIM_DEG;
  l->max_acceleration[0] = l->max_acceleration[1] = 0.05;
  l->max_acceleration[2] = 0.1 * SHIPSIM_DEG;
}

void shipsim_dp_reference_reset(shipsim_dp_reference *ref, const double eta[3])
{
  memcpy(ref->target, eta, sizeof ref->target);
  memcpy(ref->position, eta, sizeof ref->position);
  memset(ref->velocity, 0, sizeof ref->velocity);
  memset(ref->acceleration, 0, sizeof ref->acceleration);
}

void shipsim_dp_reference_step(shipsim_dp_reference *ref, double dt)
{
  if (!(dt > 0.0))
    return;
  const int steps = (int)ceil(dt / MAX_SUBSTEP);
  const double h = dt / (double)steps;
  const shipsim_dp_reference_limits *l = &ref->limits;
  for (int k = 0; k < steps; k++) {
    for (int i = 0; i < 3; i++) {
      const double w = l->omega[i], z = l->zeta[i];
      double error = ref->target[i] - ref->position[i];
      if (i == 2)
        error = shipsim_wrap_pi(error);
      const double jerk = w * w * w * error - (2.0 * z + 1.0) * w * w * ref->velocity[i] -
                          (2.0 * z + 1.0) * w * ref->acceleration[i];
      double a = clamp(ref->acceleration[i] + h * jerk, l->max_acceleration[i]);
      double v = ref->velocity[i] + h * a;
      if (fabs(v) > l->max_speed[i]) {
        v = clamp(v, l->max_speed[i]);
        if (a * v > 0.0)
          a = 0.0;
      }
      ref->acceleration[i] = a;
      ref->velocity[i] = v;
      ref->position[i] += h * v;
    }
    ref->position[2] = shipsim_wrap_pi(ref->position[2]);
  }
}
