/*
 * cue.c — specific force and angular motion at the cue point (equations in cue.h).
 * Source: Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control (2021),
 * ch. 2-3 (kinematics, acceleration of a point of a rigid body in a rotating frame).
 */
#include "cue.h"

#include <math.h>
#include <string.h>

#include "motion_math.h"
#include "shipsim/vector3.h"

static bool all_finite(const double *x, int n)
{
  for (int i = 0; i < n; i++)
    if (!isfinite(x[i]))
      return false;
  return true;
}

bool shipsim_cue_from_sample(const shipsim_motion_sample *sample, const double cue_point[3],
                             shipsim_cue *out)
{
  if (!all_finite(sample->pose, 6) || !all_finite(sample->velocity, 6) ||
      !all_finite(sample->acceleration, 6) || !all_finite(sample->wave_motion, 6) ||
      !all_finite(cue_point, 3))
    return false;
  const double *v = sample->velocity, *w = sample->velocity + 3;
  const double *v_dot = sample->acceleration, *w_dot = sample->acceleration + 3;

  double a[3], t[3], wr[3], wwr[3];
  shipsim_cross3(w, v, t);
  for (int i = 0; i < 3; i++)
    a[i] = v_dot[i] + t[i];
  shipsim_cross3(w_dot, cue_point, t);
  shipsim_cross3(w, cue_point, wr);
  shipsim_cross3(w, wr, wwr);

  double r[9], gravity_ned[3] = {0.0, 0.0, SHIPSIM_MOTION_G}, gravity_body[3], lever[3];
  shipsim_rotation_zyx(sample->pose[3], sample->pose[4], sample->pose[5], r);
  shipsim_mat3_transposed_vec(r, gravity_ned, gravity_body);
  shipsim_mat3_vec(r, cue_point, lever);

  /* the cue point's velocity in NED, for the heave rate */
  double point_velocity[3], point_velocity_ned[3], euler_rates[3];
  for (int i = 0; i < 3; i++)
    point_velocity[i] = v[i] + wr[i];
  shipsim_mat3_vec(r, point_velocity, point_velocity_ned);
  shipsim_motion_euler_rates(sample->pose[3], sample->pose[4], w, euler_rates);

  shipsim_cue c;
  c.sim_time = (double)sample->sim_time_ns * 1e-9;
  for (int i = 0; i < 3; i++) {
    c.specific_force[i] = a[i] + t[i] + wwr[i] - gravity_body[i];
    c.angular_velocity[i] = w[i];
    c.angular_acceleration[i] = w_dot[i];
  }
  c.roll = sample->pose[3];
  c.pitch = sample->pose[4];
  c.roll_rate = euler_rates[0];
  c.pitch_rate = euler_rates[1];
  c.heave = sample->pose[2] + lever[2] - cue_point[2];
  c.heave_rate = point_velocity_ned[2];
  c.wave_yaw = sample->wave_motion[5];
  *out = c;
  return true;
}

void shipsim_cue_at_rest(shipsim_cue *out)
{
  memset(out, 0, sizeof *out);
  out->specific_force[2] = -SHIPSIM_MOTION_G;
}

static double lerp(double a, double b, double t)
{
  return a + t * (b - a);
}

/* Cubic Hermite from (y0, m0) to (y1, m1) over `duration`: value and derivative at t. */
static void hermite(double y0, double m0, double y1, double m1, double t, double duration,
                    double *y, double *m)
{
  const double t2 = t * t, t3 = t2 * t;
  *y = (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * duration * m0 +
       (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * duration * m1;
  *m = ((6.0 * t2 - 6.0 * t) * y0 + (-6.0 * t2 + 6.0 * t) * y1) / duration +
       (3.0 * t2 - 4.0 * t + 1.0) * m0 + (3.0 * t2 - 2.0 * t) * m1;
}

void shipsim_cue_interpolate(const shipsim_cue *a, const shipsim_cue *b, double t,
                             double duration, shipsim_cue *out)
{
  shipsim_cue c;
  c.sim_time = lerp(a->sim_time, b->sim_time, t);
  for (int i = 0; i < 3; i++) {
    c.specific_force[i] = lerp(a->specific_force[i], b->specific_force[i], t);
    hermite(a->angular_velocity[i], a->angular_acceleration[i], b->angular_velocity[i],
            b->angular_acceleration[i], t, duration, &c.angular_velocity[i],
            &c.angular_acceleration[i]);
  }
  hermite(a->roll, a->roll_rate, b->roll, b->roll_rate, t, duration, &c.roll, &c.roll_rate);
  hermite(a->pitch, a->pitch_rate, b->pitch, b->pitch_rate, t, duration, &c.pitch,
          &c.pitch_rate);
  hermite(a->heave, a->heave_rate, b->heave, b->heave_rate, t, duration, &c.heave,
          &c.heave_rate);
  c.wave_yaw = lerp(a->wave_yaw, b->wave_yaw, t);
  *out = c;
}
