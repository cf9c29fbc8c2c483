/*
 * washout.c — classical washout with tilt coordination (equations and sources in
 * washout.h; Reid & Nahon 1985, Nahon & Reid 1990).
 */
#include "washout.h"

#include <math.h>
#include <string.h>

#include "motion_math.h"
#include "shipsim/vector3.h"

/* A scaled cue component keeps its sign up to the knee of its soft limit (80 %). */
#define SCALE_KNEE 0.8

static const double rest_force[3] = {0.0, 0.0, -SHIPSIM_MOTION_G};

bool shipsim_washout_init(shipsim_washout *w, const shipsim_washout_params *params, double h,
                          double limiter_omega)
{
  shipsim_washout fresh;
  memset(&fresh, 0, sizeof fresh);
  fresh.params = *params;
  for (int i = 0; i < 3; i++) {
    if (!shipsim_motion_filter_highpass_position(&fresh.translation[i],
                                                 params->translation_omega[i],
                                                 params->translation_zeta[i],
                                                 params->translation_break[i], h) ||
        !shipsim_motion_filter_highpass_angle(&fresh.rotation[i], params->rotation_omega[i],
                                              params->rotation_zeta[i], h))
      return false;
  }
  for (int i = 0; i < 2; i++) {
    if (!shipsim_motion_filter_lowpass(&fresh.tilt_filter[i], params->tilt_omega,
                                       params->tilt_zeta, h) ||
        !shipsim_motion_limiter_init(&fresh.tilt_limiter[i], -params->tilt_limit,
                                     params->tilt_limit, params->tilt_rate_limit,
                                     params->tilt_acceleration_limit, limiter_omega, h, 0.0))
      return false;
  }
  *w = fresh;
  return true;
}

/* f~ and w~: scale the deviation from the cue at rest, then soft-limit it. */
static void scale_cue(shipsim_washout *w, const shipsim_cue *cue, double force[3],
                      double rate[3])
{
  const shipsim_washout_params *p = &w->params;
  bool compressed = false;
  for (int i = 0; i < 3; i++) {
    double df = p->specific_force_scale[i] * (cue->specific_force[i] - rest_force[i]);
    force[i] = rest_force[i] +
               shipsim_motion_soft_limit(df, p->specific_force_limit[i], SCALE_KNEE, &compressed);
    rate[i] = shipsim_motion_soft_limit(p->angular_velocity_scale[i] * cue->angular_velocity[i],
                                        p->angular_velocity_limit[i], SCALE_KNEE, &compressed);
  }
  w->compressed = compressed;
}

/* Tilt targets [roll, pitch] from the residual specific force r = f~ - f_g(beta_hp). */
static void tilt_targets(const shipsim_washout *w, const double force[3],
                         const double beta_hp[3], double target[2])
{
  const double g = SHIPSIM_MOTION_G;
  if (!w->params.tilt_coordination) {
    target[0] = target[1] = 0.0;
    return;
  }
  const double gravity_x = g * sin(beta_hp[1]);
  const double gravity_y = -g * cos(beta_hp[1]) * sin(beta_hp[0]);
  const double limit = w->params.tilt_limit;
  target[0] = shipsim_motion_soft_limit(-(force[1] - gravity_y) / g, limit, SCALE_KNEE, NULL);
  target[1] = shipsim_motion_soft_limit((force[0] - gravity_x) / g, limit, SCALE_KNEE, NULL);
}

/* a_I = R(beta_s) f~ + [0 0 g]. */
static void inertial_acceleration(const double attitude[3], const double force[3],
                                  double out[3])
{
  double r[9];
  shipsim_rotation_zyx(attitude[0], attitude[1], attitude[2], r);
  shipsim_mat3_vec(r, force, out);
  out[2] += SHIPSIM_MOTION_G;
}

void shipsim_washout_reset(shipsim_washout *w, const shipsim_cue *cue)
{
  double force[3], rate[3], accel[3], zero[3] = {0.0, 0.0, 0.0}, target[2];
  scale_cue(w, cue, force, rate);
  tilt_targets(w, force, zero, target);
  for (int i = 0; i < 2; i++) {
    shipsim_motion_filter_settle(&w->tilt_filter[i], target[i]);
    shipsim_motion_limiter_reset(&w->tilt_limiter[i], target[i]);
  }
  w->attitude[0] = target[0];
  w->attitude[1] = target[1];
  w->attitude[2] = 0.0;
  inertial_acceleration(w->attitude, force, accel);
  double euler_rates[3];
  shipsim_motion_euler_rates(w->attitude[0], w->attitude[1], rate, euler_rates);
  for (int i = 0; i < 3; i++) {
    shipsim_motion_filter_settle(&w->translation[i], accel[i]);
    shipsim_motion_filter_settle(&w->rotation[i], euler_rates[i]);
  }
}

void shipsim_washout_step(shipsim_washout *w, const shipsim_cue *cue, double pose[6])
{
  double force[3], rate[3], accel[3], euler_rates[3], beta_hp[3], target[2], tilt[2];
  scale_cue(w, cue, force, rate);

  inertial_acceleration(w->attitude, force, accel);
  for (int i = 0; i < 3; i++)
    pose[i] = shipsim_motion_filter_step(&w->translation[i], accel[i]);

  shipsim_motion_euler_rates(w->attitude[0], w->attitude[1], rate, euler_rates);
  for (int i = 0; i < 3; i++)
    beta_hp[i] = shipsim_motion_filter_step(&w->rotation[i], euler_rates[i]);

  tilt_targets(w, force, beta_hp, target);
  for (int i = 0; i < 2; i++) {
    double smooth = shipsim_motion_filter_step(&w->tilt_filter[i], target[i]);
    shipsim_motion_limiter_step(&w->tilt_limiter[i], smooth);
    tilt[i] = w->tilt_limiter[i].position;
  }

  pose[3] = beta_hp[0] + tilt[0];
  pose[4] = beta_hp[1] + tilt[1];
  pose[5] = beta_hp[2];
  memcpy(w->attitude, pose + 3, sizeof w->attitude);
}
