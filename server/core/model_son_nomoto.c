/*
 * model_son_nomoto.c — Son & Nomoto's coupled steering and rolling model of a high-speed
 * container ship (model "son_nomoto"), completed to 6 DOF.
 *
 * Source: K.H. Son and K. Nomoto, "On the coupled motion of steering and rolling of a
 * high-speed container ship", J. SNAJ 150 (1981) / Naval Architecture and Ocean
 * Engineering 20 (1982); equations and data as in Fossen's MSS container.m, revision
 * 2022-07-22 (corrected propeller inflow u_P) with m_y = 0.007049 (revision 2001-07-20).
 *
 * Frame: the published equations are written about the CG (x_G = 0), x forward, y
 * starboard, z down; the model evaluates them there with the water velocity at the CG,
 * nu_g = H nu_r, and moves mass and forces to the body origin CO exactly (model_common.c).
 * Prime system: U = |(u, v)| at the CG, u' = u/U, v' = v/U, r' = r L/U, p' = p L/U,
 * forces x 1/2 rho L^2 U^2, moments x 1/2 rho L^3 U^2. Written out in SI below so that
 * nothing divides by U except the r'^2, r'^3 terms (model_common.c: low speed).
 *
 *   mass (about the CG, with m, I_x, I_z of the particulars):
 *     (m + m_x) u'                                   = X
 *     (m + m_y) v' - m_y l_y p' + m_y alpha_y r'     = Y      (dimensional: x 1/2 rho L^3,
 *     -m_y l_y v' + (I_x + J_x) p'                   = K       L^4 for the couplings,
 *     m_y alpha_y v' + (I_z + J_z) r'                = N       L^5 for J_x, J_z)
 *   propeller and rudder (prime):
 *     u_P = u' [(1 - w_p) + tau ((v' + x_P r')^2 + c_pv v' + c_pr r')]     (2022 form)
 *     T   = the open-water thrust at advance speed u_P U (propeller.c; published
 *           K_T = 0.527 - 0.455 J in the first quadrant)
 *     u_R = epsilon u_P sqrt(1 + 8 k K_T / (pi J^2))
 *         = epsilon sqrt(u_P^2 + 8 k T / (rho pi D^2))   (dimensional; T > 0 only)
 *     v_R = gamma v' + c_Rr r' + c_Rrrr r'^3 + c_Rrrv r'^2 v'
 *     alpha_R = delta + atan2(v_R, u_R)
 *     F_N = -f_alpha 1/2 rho A_R (u_R^2 + v_R^2) sin(alpha_R),  f_alpha = 6.13 L / (L + 2.25)
 *   forces (prime, then the published Coriolis terms, dimensional):
 *     X = X_uu u'|u'| + X_vr v'r' + X_vv v'^2 + X_rr r'^2 + X_phiphi phi^2
 *         + (1 - t) T + c_RX F_N sin(delta)                       + m_y v r
 *     Y = Y_v v' + Y_r r' + Y_p p' + Y_phi phi + Y_vvv v'^3 + Y_rrr r'^3 + Y_vvr v'^2 r'
 *         + Y_vrr v' r'^2 + Y_vvphi v'^2 phi + Y_vphiphi v' phi^2 + Y_rrphi r'^2 phi
 *         + Y_rphiphi r' phi^2 + (1 + a_H) F_N cos(delta)            - m_x u r
 *     K = (K_v ... K_rphiphi as Y) - (1 + a_H) z_R F_N cos(delta)      + m_x l_x u r
 *     N = (N_v ... N_rphiphi as Y) + (x_R + a_H x_H) F_N cos(delta)
 *   The rigid-body parts of the published Coriolis terms ((m) v r, -(m) u r) and the
 *   restoring -W GM phi come from shipsim/rigid_body.h in full 6-DOF form (the large-
 *   angle restoring agrees with W GM phi to first order); heave and pitch are completed as
 *   model_common.c says. u'|u'| replaces u'^2 so that resistance opposes motion astern.
 *
 * Signs: the published model already turns to starboard for delta > 0 (F_N < 0, N > 0);
 * no conversion. The rudder (x_R, z_R) and propeller (x_P) positions come from the rudder
 * and propulsor entries, taken relative to the CG; the original's limits (10 deg rudder,
 * 5 deg/s, 160 rpm) are replaced by the vessel's own steering gear and shaft.
 * Other propulsors (a bow thruster, say) and rudders beyond the first act through the
 * generic loads of shipsim/propulsion.h.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "force_models.h"
#include "model_common.h"
#include "shipsim/propulsion.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"

typedef struct son_nomoto_model {
  const shipsim_vessel_config *config;
  const shipsim_son_nomoto_coefficients *c;
  double mass[36];
  double cg[3];
  double length;
  double force_scale;      /* 1/2 rho L^2 */
  double x_r, z_r, x_p;    /* rudder (prime, m) and propeller (prime) relative to the CG */
  double f_alpha;
  unsigned rudder, propeller;
  bool skip_propulsor[SHIPSIM_MAX_PROPULSORS];
  bool skip_rudder[SHIPSIM_MAX_RUDDERS];
  shipsim__completion completion;
} son_nomoto_model;

static int son_nomoto_create(const shipsim_vessel_config *config, void **model,
                             shipsim_diagnostic *diag)
{
  const shipsim_son_nomoto_coefficients *c = config->son_nomoto;
  if (c == NULL) {
    shipsim_diagnostic_set(diag, "son_nomoto", "model 'son_nomoto' needs a 'son_nomoto:' "
                                               "block with the published coefficients");
    return SHIPSIM_E_CONFIG;
  }
  if (config->rudder_count < 1 || config->rudders[0].propulsor < 0 ||
      (unsigned)config->rudders[0].propulsor >= config->propulsor_count) {
    shipsim_diagnostic_set(diag, "rudders", "model 'son_nomoto' needs a rudder behind a "
                                            "shaft propeller (rudders[0].propulsor)");
    return SHIPSIM_E_CONFIG;
  }
  son_nomoto_model *m = calloc(1, sizeof *m);
  if (m == NULL) {
    shipsim_diagnostic_set(diag, "", "out of memory");
    return SHIPSIM_E_NOMEM;
  }
  const shipsim_particulars *p = &config->particulars;
  const double l = p->length, rho = p->water_density;
  m->config = config;
  m->c = c;
  m->length = l;
  m->force_scale = 0.5 * rho * l * l;
  memcpy(m->cg, p->cg, sizeof m->cg);
  m->rudder = 0;
  m->propeller = (unsigned)config->rudders[0].propulsor;
  m->skip_rudder[0] = true;
  m->skip_propulsor[m->propeller] = true;
  const shipsim_rudder_config *r = &config->rudders[0];
  m->x_r = (r->position[0] - p->cg[0]) / l;
  m->z_r = r->position[2] - p->cg[2];
  m->x_p = (config->propulsors[m->propeller].position[0] - p->cg[0]) / l;
  m->f_alpha = 6.13 * r->aspect_ratio / (r->aspect_ratio + 2.25);

  /* Added mass about the CG, then everything about CO. */
  const double s3 = 0.5 * rho * l * l * l, s4 = s3 * l, s5 = s4 * l;
  double added_g[36] = {0}, added[36];
  added_g[0] = c->m_x * s3;
  added_g[7] = c->m_y * s3;
  added_g[6 * 1 + 3] = added_g[6 * 3 + 1] = -c->m_y * c->l_y * s4;
  added_g[6 * 1 + 5] = added_g[6 * 5 + 1] = c->m_y * c->alpha_y * s4;
  added_g[6 * 3 + 3] = c->j_x * s5;
  added_g[6 * 5 + 5] = c->j_z * s5;
  shipsim__mass_to_origin(m->cg, added_g, added);
  shipsim_rigid_body_mass(p, m->mass);
  for (int i = 0; i < 36; i++)
    m->mass[i] += added[i];
  const bool completed[6] = {false, false, true, false, true, false};
  shipsim__completion_build(config, completed, m->mass, &m->completion);
  *model = m;
  return SHIPSIM_OK;
}

static void son_nomoto_destroy(void *model)
{
  free(model);
}

static void son_nomoto_mass_matrix(const void *model, double mass[36])
{
  const son_nomoto_model *m = model;
  memcpy(mass, m->mass, sizeof m->mass);
}

/* The published hydrodynamic, propeller and rudder forces about the CG (SI) into f; the
 * propeller's thrust, torque and inflow u_P into out. */
static void forces_at_cg(const son_nomoto_model *m, const shipsim_force_input *in,
                         const double nu_g[6], double f[6], shipsim_force_output *out)
{
  const shipsim_son_nomoto_coefficients *c = m->c;
  const shipsim_vessel_config *config = m->config;
  const shipsim_propulsor_config *prop = &config->propulsors[m->propeller];
  const shipsim_propulsor_state *ps = &in->actuators->propulsors[m->propeller];
  const double rho = config->particulars.water_density;
  const double l = m->length;
  const double u = nu_g[0], v = nu_g[1], p = nu_g[3], r = nu_g[5];
  const double phi = in->eta[3];
  const double speed = sqrt(u * u + v * v);
  const double ud = shipsim__division_speed(speed, l); /* what r'^k U^2 divides by */
  const double rl = r * l, pl = p * l;
  const double q = m->force_scale; /* 1/2 rho L^2; moments take another L */

  /* Each group below is (prime polynomial) x U^2, expanded: v' U = v, r' U = r L. */
  const double x_hull =
      c->x_uu * u * fabs(u) + c->x_vr * v * rl + c->x_vv * v * v + c->x_rr * rl * rl +
      c->x_phiphi * phi * phi * speed * speed;
#define LATERAL(P)                                                                          \
  (P##_v * v * speed + P##_r * rl * speed + P##_p * pl * speed + P##_phi * phi * speed * speed + \
   P##_vvv * v * v * v / ud + P##_rrr * rl * rl * rl / ud + P##_vvr * v * v * rl / ud +     \
   P##_vrr * v * rl * rl / ud + P##_vvphi * v * v * phi + P##_vphiphi * v * phi * phi * speed + \
   P##_rrphi * rl * rl * phi + P##_rphiphi * rl * phi * phi * speed)
  const double y_hull = LATERAL(c->y);
  const double k_hull = LATERAL(c->k);
  const double n_hull = LATERAL(c->n);
#undef LATERAL

  /* Propeller: published inflow (prime) times U, then the open-water characteristic. */
  const double vp = v / ud, rp = rl / ud;
  const double lateral = vp + m->x_p * rp;
  const double u_p =
      u * ((1.0 - c->wake_fraction) + c->tau * (lateral * lateral + c->c_pv * vp + c->c_pr * rp));
  double *thrust = &out->propulsor_thrust[m->propeller];
  shipsim_propeller_open_water(prop, rho, ps->rpm / 60.0, u_p, ps->pitch_ratio, thrust,
                               &out->propulsor_torque[m->propeller]);
  out->propulsor_advance_speed[m->propeller] = u_p;

  /* Rudder inflow (dimensional), continued through zero inflow and astern thrust. */
  const double d = prop->diameter;
  const double ahead = fmax(u_p, 0.0);
  const double slip = 8.0 * c->kappa * fmax(*thrust, 0.0) / (rho * SHIPSIM_PI * d * d);
  const double u_r = c->epsilon * (sqrt(ahead * ahead + slip) + fmin(u_p, 0.0));
  const double v_r = c->gamma * v + c->c_rr * rl + c->c_rrrr * rl * rl * rl / (ud * ud) +
                     c->c_rrrv * rl * rl * v / (ud * ud);
  const double delta = in->actuators->rudders[m->rudder].angle;
  const double alpha = delta + atan2(v_r, u_r);
  const double area = config->rudders[m->rudder].area;
  const double normal = -m->f_alpha * 0.5 * rho * area * (u_r * u_r + v_r * v_r) * sin(alpha);

  const double s3 = q * l;
  f[0] = q * x_hull + (1.0 - c->thrust_deduction) * (*thrust) + c->c_rx * normal * sin(delta) +
         c->m_y * s3 * v * r;
  f[1] = q * y_hull + (1.0 + c->a_h) * normal * cos(delta) - c->m_x * s3 * u * r;
  f[2] = 0.0;
  f[3] = s3 * k_hull - (1.0 + c->a_h) * m->z_r * normal * cos(delta) +
         c->m_x * c->l_x * s3 * l * u * r;
  f[4] = 0.0;
  f[5] = s3 * n_hull + (m->x_r + c->a_h * c->x_h) * l * normal * cos(delta);
}

static int son_nomoto_forces(const void *model, const shipsim_force_input *in,
                             shipsim_force_output *out)
{
  const son_nomoto_model *m = model;
  const shipsim_vessel_config *config = m->config;
  double nu_g[6], f_g[6], f[6];

  memset(out, 0, sizeof *out);
  shipsim__velocity_at_point(m->cg, in->nu_r, nu_g);
  forces_at_cg(m, in, nu_g, f_g, out);
  shipsim__force_to_origin(m->cg, f_g, f);
  for (int i = 0; i < 6; i++)
    out->force[i] = f[i];

  shipsim__common_terms(config, &m->completion, in, m->skip_propulsor, m->skip_rudder, out);
  for (int i = 0; i < 6; i++)
    if (!isfinite(out->force[i]))
      return 1;
  return 0;
}

const shipsim_force_model_ops shipsim__son_nomoto_model = {
    .name = "son_nomoto",
    .create = son_nomoto_create,
    .destroy = son_nomoto_destroy,
    .mass_matrix = son_nomoto_mass_matrix,
    .forces = son_nomoto_forces,
};
