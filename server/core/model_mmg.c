/*
 * model_mmg.c — the MMG standard method for ship manoeuvring predictions (model "mmg"),
 * completed to 6 DOF.
 *
 * Source: H. Yasukawa and Y. Yoshimura, "Introduction of MMG standard method for ship
 * maneuvering predictions", J. Mar. Sci. Technol. 20 (2015) 37-52 (open access);
 * equation numbers below are the paper's.
 *
 * Frame: origin at midship (CO, on the waterline), x forward, y starboard, z down; the
 * CG at x_G (and z_G for roll). Velocities are relative to the water: u, v_m, r.
 * U = |(u, v_m)|, beta = atan2(-v_m, u), v' = v_m/U, r' = r L/U (eq. 9); d the draught.
 *
 * Motion (eq. 4) is the rigid body of shipsim/rigid_body.h with m_x, m_y, J_z added:
 *   X = X_H + X_R + X_P + m_y v_m r,  Y = Y_H + Y_R - m_x u r,  N = N_H + N_R
 * Hull (eqs. 7-8), with 1/2 rho L d U^2 (and L for N):
 *   X'_H = -R'_0 + X'_vv v'^2 + X'_vr v'r' + X'_rr r'^2 + X'_vvvv v'^4
 *   Y'_H = Y'_v v' + Y'_r r' + Y'_vvv v'^3 + Y'_vvr v'^2 r' + Y'_vrr v'r'^2 + Y'_rrr r'^3
 *   N'_H = N'_v v' + N'_r r' + N'_vvv v'^3 + N'_vvr v'^2 r' + N'_vrr v'r'^2 + N'_rrr r'^3
 * Propeller (eqs. 10-16), for each shaft propulsor at x_P:
 *   X_P = (1 - t_P) T,  T = rho n^2 D^4 K_T(J_P),  J_P = u (1 - w_P) / (n D)
 *   1 - w_P = (1 - w_P0) [1 + (1 - exp(-C_1 |beta_P|)) (C_2 - 1)],  beta_P = beta - x'_P r'
 *   C_2 for beta_P > 0 and < 0; T from the open-water characteristic (propeller.c).
 * Rudder (eqs. 17-26), for each rudder at x_R behind propulsor p:
 *   X_R = -(1 - t_R) F_N sin(delta),  Y_R = -(1 + a_H) F_N cos(delta),
 *   N_R = -(x_R + a_H x_H) F_N cos(delta),  F_N = 1/2 rho A_R U_R^2 f_alpha sin(alpha_R)
 *   alpha_R = delta - atan2(v_R, u_R),  U_R^2 = u_R^2 + v_R^2
 *   v_R = U gamma_R beta_R,  beta_R = beta - l'_R r',  gamma_R for beta_R < 0 and > 0
 *   u_R = epsilon u (1 - w_P) sqrt(eta {1 + kappa (sqrt(1 + 8 K_T / (pi J_P^2)) - 1)}^2
 *         + (1 - eta)),  eta = D_P / H_R
 *       = epsilon sqrt(eta {u_P + kappa (s - u_P)}^2 + (1 - eta) u_P^2),
 *         u_P = u (1 - w_P),  s = sqrt(u_P^2 + 8 T / (rho pi D^2))   (dimensional form)
 * x_R, x_P, x_H are lengths: x_R and x_P from the rudder's and propeller's positions,
 * x_H = x'_H L (a trap in public codes: every lever arm is made dimensional with L).
 *
 * Beyond the paper (it models a ship going ahead, 3 DOF):
 *   - written out in SI so that only the r'^2, r'^3 terms divide by U, with the low-speed
 *     floor of model_common.c; the resistance -R'_0 U^2 takes the sign of u (full value
 *     above the floor speed) so that it opposes motion astern;
 *   - astern (u < 0) the drift angle for the wake law is taken against the reversed axis,
 *     beta = atan2(-v_m, |u|), the slipstream term only acts for T > 0 and inflow from
 *     ahead, and the inflow continues through zero as u_R = epsilon (... at u_P = 0) +
 *     epsilon u_P; atan2 turns the rudder force round for flow from astern;
 *   - roll: Y_H acts at lateral_force_depth below the waterline and Y_R at the rudder's
 *     depth (estimates of ours), K = -z_H Y_H - z_R Y_R, with the rigid-body terms of the
 *     CG height and GM_T restoring; heave, roll and pitch completed as in model_common.c;
 *   - propulsors that are not shafts, and rudders without a propeller ahead of them, add
 *     through the generic loads where they have no MMG coefficients (see below).
 * Signs: positive delta is starboard helm in the paper as here (F_N > 0, N_R > 0).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "force_models.h"
#include "model_common.h"
#include "shipsim/propulsion.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"

typedef struct mmg_model {
  const shipsim_vessel_config *config;
  const shipsim_mmg_coefficients *c;
  double mass[36];
  double length, draught;
  bool mmg_propulsor[SHIPSIM_MAX_PROPULSORS];  /* shaft: MMG wake and thrust deduction */
  shipsim__completion completion;
} mmg_model;

static int mmg_create(const shipsim_vessel_config *config, void **model,
                      shipsim_diagnostic *diag)
{
  const shipsim_mmg_coefficients *c = config->mmg;
  if (c == NULL) {
    shipsim_diagnostic_set(diag, "mmg", "model 'mmg' needs an 'mmg:' block with the hull "
                                        "and interaction coefficients");
    return SHIPSIM_E_CONFIG;
  }
  mmg_model *m = calloc(1, sizeof *m);
  if (m == NULL) {
    shipsim_diagnostic_set(diag, "", "out of memory");
    return SHIPSIM_E_NOMEM;
  }
  const shipsim_particulars *p = &config->particulars;
  const double l = p->length, d = p->draught, rho = p->water_density;
  m->config = config;
  m->c = c;
  m->length = l;
  m->draught = d;
  for (unsigned k = 0; k < config->propulsor_count; k++)
    m->mmg_propulsor[k] = config->propulsors[k].kind == SHIPSIM_PROPULSOR_SHAFT;
  shipsim_rigid_body_mass(p, m->mass);
  const double s = 0.5 * rho * l * l * d;
  m->mass[0] += c->m_x * s;
  m->mass[7] += c->m_y * s;
  m->mass[35] += c->j_z * s * l * l;
  const bool completed[6] = {false, false, true, true, true, false};
  shipsim__completion_build(config, completed, m->mass, &m->completion);
  *model = m;
  return SHIPSIM_OK;
}

static void mmg_destroy(void *model)
{
  free(model);
}

static void mmg_mass_matrix(const void *model, double mass[36])
{
  const mmg_model *m = model;
  memcpy(mass, m->mass, sizeof m->mass);
}

/* What the propellers deliver: thrust and the effective inflow u_P, for the rudders. */
typedef struct propeller_flow {
  double u_p[SHIPSIM_MAX_PROPULSORS];
} propeller_flow;

static double wake_factor(const shipsim_mmg_coefficients *c, double beta_p)
{
  const double c2 = beta_p > 0.0 ? c->c_2_positive : c->c_2_negative;
  return (1.0 - c->w_p0) * (1.0 + (1.0 - exp(-c->c_1 * fabs(beta_p))) * (c2 - 1.0));
}

static void propellers(const mmg_model *m, const shipsim_force_input *in, double beta,
                       double r_prime, shipsim_force_output *out, propeller_flow *flow)
{
  const shipsim_vessel_config *config = m->config;
  const double rho = config->particulars.water_density;
  const double u = in->nu_r[0];
  for (unsigned k = 0; k < config->propulsor_count; k++) {
    if (!m->mmg_propulsor[k])
      continue;
    const shipsim_propulsor_config *pc = &config->propulsors[k];
    const shipsim_propulsor_state *ps = &in->actuators->propulsors[k];
    const double beta_p = beta - pc->position[0] / m->length * r_prime;
    const double u_p = u * wake_factor(m->c, beta_p);
    double thrust = 0.0, torque = 0.0;
    if (!ps->failed)
      shipsim_propeller_open_water(pc, rho, ps->rpm / 60.0, u_p, ps->pitch_ratio, &thrust,
                                   &torque);
    flow->u_p[k] = u_p;
    out->propulsor_thrust[k] = thrust;
    out->propulsor_torque[k] = torque;
    out->propulsor_advance_speed[k] = u_p;
    const double x_p = (1.0 - m->c->t_p) * thrust;
    out->force[0] += x_p;
    out->force[4] += pc->position[2] * x_p;   /* thrust below CO trims by the head */
    out->force[5] -= pc->position[1] * x_p;   /* off the centreline it yaws */
  }
}

static void rudders(const mmg_model *m, const shipsim_force_input *in, double speed,
                    double beta, double r_prime, const propeller_flow *flow,
                    shipsim_force_output *out)
{
  const shipsim_vessel_config *config = m->config;
  const shipsim_mmg_coefficients *c = m->c;
  const double rho = config->particulars.water_density;
  const double u = in->nu_r[0];
  const double beta_r = beta - c->l_r * r_prime;
  const double v_r = speed * (beta_r < 0.0 ? c->gamma_r_negative : c->gamma_r_positive) *
                     beta_r;
  for (unsigned k = 0; k < config->rudder_count; k++) {
    const shipsim_rudder_config *rc = &config->rudders[k];
    double u_p = u * (1.0 - c->w_p0), slip = 0.0, eta = 1.0;
    if (rc->propulsor >= 0 && m->mmg_propulsor[rc->propulsor]) {
      const shipsim_propulsor_config *pc = &config->propulsors[rc->propulsor];
      const double d = pc->diameter;
      u_p = flow->u_p[rc->propulsor];
      slip = 8.0 * fmax(out->propulsor_thrust[rc->propulsor], 0.0) / (rho * SHIPSIM_PI * d * d);
      eta = d / c->rudder_span;
    }
    const double ahead = fmax(u_p, 0.0);
    const double s = sqrt(ahead * ahead + slip);
    const double accelerated = ahead + c->kappa * (s - ahead);
    const double u_r = c->epsilon * (sqrt(eta * accelerated * accelerated +
                                          (1.0 - eta) * ahead * ahead) + fmin(u_p, 0.0));
    const double delta = in->actuators->rudders[k].angle;
    const double alpha = delta - atan2(v_r, u_r);
    const double normal = 0.5 * rho * rc->area * (u_r * u_r + v_r * v_r) * c->f_alpha * sin(alpha);
    const double y_r = -(1.0 + c->a_h) * normal * cos(delta);
    out->force[0] += -(1.0 - c->t_r) * normal * sin(delta);
    out->force[1] += y_r;
    out->force[3] += -rc->position[2] * y_r;
    out->force[5] += -(rc->position[0] + c->a_h * c->x_h * m->length) * normal * cos(delta);
  }
}

static int mmg_forces(const void *model, const shipsim_force_input *in,
                      shipsim_force_output *out)
{
  const mmg_model *m = model;
  const shipsim_vessel_config *config = m->config;
  const shipsim_mmg_coefficients *c = m->c;
  const double rho = config->particulars.water_density;
  const double l = m->length, d = m->draught;
  const double u = in->nu_r[0], v = in->nu_r[1], r = in->nu_r[5];
  const double speed = sqrt(u * u + v * v);
  const double ud = shipsim__division_speed(speed, l);
  const double rl = r * l;
  const double r_prime = rl / ud;
  const double beta = atan2(-v, fabs(u));

  memset(out, 0, sizeof *out);
  /* Hull (eqs. 7-8) times U^2, expanded: v' U = v_m, r' U = r L. */
  const double q = 0.5 * rho * l * d;
  const double sign_u = fmax(-1.0, fmin(1.0, u / shipsim__speed_floor(l)));
  const double x_h = -c->r_0 * speed * speed * sign_u + c->x_vv * v * v + c->x_vr * v * rl +
                     c->x_rr * rl * rl + c->x_vvvv * v * v * v * v / (ud * ud);
  const double y_h = c->y_v * v * speed + c->y_r * rl * speed + c->y_vvv * v * v * v / ud +
                     c->y_vvr * v * v * rl / ud + c->y_vrr * v * rl * rl / ud +
                     c->y_rrr * rl * rl * rl / ud;
  const double n_h = c->n_v * v * speed + c->n_r * rl * speed + c->n_vvv * v * v * v / ud +
                     c->n_vvr * v * v * rl / ud + c->n_vrr * v * rl * rl / ud +
                     c->n_rrr * rl * rl * rl / ud;
  const double s = 0.5 * rho * l * l * d;
  out->force[0] = q * x_h + c->m_y * s * v * r;
  out->force[1] = q * y_h - c->m_x * s * u * r;
  out->force[3] = -c->lateral_force_depth * q * y_h;
  out->force[5] = q * l * n_h;

  propeller_flow flow;
  memset(&flow, 0, sizeof flow);
  propellers(m, in, beta, r_prime, out, &flow);
  rudders(m, in, speed, beta, r_prime, &flow, out);

  bool no_rudders[SHIPSIM_MAX_RUDDERS];
  for (unsigned k = 0; k < SHIPSIM_MAX_RUDDERS; k++)
    no_rudders[k] = true; /* the MMG rudder model above took them all */
  shipsim__common_terms(config, &m->completion, in, m->mmg_propulsor, no_rudders, out);
  for (int i = 0; i < 6; i++)
    if (!isfinite(out->force[i]))
      return 1;
  return 0;
}

const shipsim_force_model_ops shipsim__mmg_model = {
    .name = "mmg",
    .create = mmg_create,
    .destroy = mmg_destroy,
    .mass_matrix = mmg_mass_matrix,
    .forces = mmg_forces,
};
