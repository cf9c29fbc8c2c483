/*
 * model_common.c — what the manoeuvring models share (model_common.h).
 *
 * 6-DOF completion. Son & Nomoto (4 DOF) and the MMG standard method (3 DOF) say nothing
 * about heave and pitch (and MMG nothing about roll). Those DOFs get
 *   restoring    g(eta) of shipsim/rigid_body.h: rho g A_wp z, rho g V GM_T, rho g V GM_L
 *   added mass   A33 = a3 m, A44 = a4 I_xx, A55 = a5 I_yy (I about the CG, m r^2)
 *   damping      D_ii = 2 zeta_i sqrt(C_ii M_ii), M_ii the whole diagonal about CO
 * with C33 = rho g A_wp, C44 = rho g V GM_T, C55 = rho g V GM_L, V = m / rho. The ratios
 * a_i and zeta_i come from the vessel's heave_roll_pitch block; the defaults are the
 * "best practice" values of Fossen's MSS toolbox (otter.m, revised 2024): a3 = 1.0,
 * a4 = 0.2, a5 = 0.8, zeta 0.3 / 0.2 / 0.4. They are estimates: a ship's added mass and
 * radiation damping depend on frequency (strip theory or a panel code would give them);
 * these put the natural periods and the decay of the vertical modes in the right range,
 * which is what calm-water manoeuvring needs of them.
 *
 * Reference point. A model published about the CG (Son & Nomoto) is moved to the body
 * origin CO exactly: with r the CG from CO and H = [[I, -S(r)], [0, I]], nu_g = H nu,
 * M = H^T M_g H and tau = H^T tau_g (Fossen 2021, Sec. 3.3; H is constant).
 *
 * Low speed. Prime-system forces are polynomials in v' = v/U and r' = r L/U times U^2;
 * written out, terms such as r'^3 U^2 = r^3 L^3 / U grow without bound as U -> 0. Below
 * 2 U_f, U_f = 0.005 sqrt(g L) (Froude number 0.005: 0.21 m/s for the S-175, 0.04 m/s
 * for the 7 m model), the models divide by U_f + U^2 / (4 U_f) instead of U. Above it
 * they are exactly the published models. This is ours, not the papers': neither model is
 * meant for a ship at rest, and the stopping manoeuvre ends there.
 */
#include "model_common.h"

#include <math.h>
#include <string.h>

#include "shipsim/propulsion.h"
#include "shipsim/rigid_body.h"
#include "shipsim/vector3.h"

#define SPEED_FLOOR_FROUDE 0.005

double shipsim__speed_floor(double length)
{
  return SPEED_FLOOR_FROUDE * sqrt(SHIPSIM_GRAVITY * length);
}

double shipsim__division_speed(double speed, double length)
{
  const double floor = shipsim__speed_floor(length);
  if (speed >= 2.0 * floor)
    return speed;
  return floor + speed * speed / (4.0 * floor);
}

void shipsim__completion_build(const shipsim_vessel_config *config, const bool dofs[6],
                               double mass[36], shipsim__completion *out)
{
  static const shipsim_heave_roll_pitch defaults = {
      SHIPSIM_DEFAULT_HEAVE_ADDED_MASS, SHIPSIM_DEFAULT_ROLL_ADDED_INERTIA,
      SHIPSIM_DEFAULT_PITCH_ADDED_INERTIA, SHIPSIM_DEFAULT_HEAVE_DAMPING,
      SHIPSIM_DEFAULT_ROLL_DAMPING, SHIPSIM_DEFAULT_PITCH_DAMPING};
  const shipsim_heave_roll_pitch *h =
      config->heave_roll_pitch != NULL ? config->heave_roll_pitch : &defaults;
  const shipsim_particulars *p = &config->particulars;
  const double m = p->mass;
  const double weight_arm = SHIPSIM_GRAVITY * m; /* rho g V = g m */
  const double ratio[6] = {0.0, 0.0, h->heave_added_mass, h->roll_added_inertia,
                           h->pitch_added_inertia, 0.0};
  const double zeta[6] = {0.0, 0.0, h->heave_damping, h->roll_damping, h->pitch_damping,
                          0.0};
  const double rigid[6] = {m, m, m, m * p->gyration[0] * p->gyration[0],
                           m * p->gyration[1] * p->gyration[1],
                           m * p->gyration[2] * p->gyration[2]};
  const double stiffness[6] = {0.0, 0.0,
                               p->water_density * SHIPSIM_GRAVITY * p->waterplane_area,
                               weight_arm * p->gm_transverse, weight_arm * p->gm_longitudinal,
                               0.0};
  memset(out, 0, sizeof *out);
  for (int i = 0; i < 6; i++) {
    if (!dofs[i])
      continue;
    out->added_mass[i] = ratio[i] * rigid[i];
    mass[7 * i] += out->added_mass[i];
    out->damping[i] = 2.0 * zeta[i] * sqrt(stiffness[i] * mass[7 * i]);
  }
}

void shipsim__completion_damp(const shipsim__completion *c, const double nu_r[6],
                              double force[6])
{
  for (int i = 0; i < 6; i++)
    force[i] -= c->damping[i] * nu_r[i];
}

/* H = [[I, -S(r)], [0, I]], row-major 6x6. */
static void transform_matrix(const double r[3], double h[36])
{
  memset(h, 0, 36 * sizeof h[0]);
  for (int i = 0; i < 6; i++)
    h[7 * i] = 1.0;
  /* -S(r) = [[0, r3, -r2], [-r3, 0, r1], [r2, -r1, 0]] */
  h[4] = r[2];
  h[5] = -r[1];
  h[6 + 3] = -r[2];
  h[6 + 5] = r[0];
  h[12 + 3] = r[1];
  h[12 + 4] = -r[0];
}

void shipsim__mass_to_origin(const double r[3], const double mass_g[36], double mass[36])
{
  double h[36], mh[36];
  transform_matrix(r, h);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double s = 0.0;
      for (int k = 0; k < 6; k++)
        s += mass_g[6 * i + k] * h[6 * k + j];
      mh[6 * i + j] = s;
    }
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double s = 0.0;
      for (int k = 0; k < 6; k++)
        s += h[6 * k + i] * mh[6 * k + j];
      mass[6 * i + j] = s;
    }
}

void shipsim__force_to_origin(const double r[3], const double force_g[6], double force[6])
{
  double moment[3];
  shipsim_cross3(r, force_g, moment);
  for (int i = 0; i < 3; i++) {
    force[i] = force_g[i];
    force[3 + i] = force_g[3 + i] + moment[i];
  }
}

void shipsim__velocity_at_point(const double r[3], const double nu[6], double nu_g[6])
{
  double w[3];
  shipsim_cross3(nu + 3, r, w);
  for (int i = 0; i < 3; i++) {
    nu_g[i] = nu[i] + w[i];
    nu_g[3 + i] = nu[3 + i];
  }
}

void shipsim__generic_actuators(const shipsim_vessel_config *config,
                                const shipsim_force_input *in, const bool *skip,
                                const bool *skip_rudder, shipsim_force_output *out)
{
  const double rho = config->particulars.water_density;
  double thrust[SHIPSIM_MAX_PROPULSORS] = {0};
  for (unsigned k = 0; k < config->propulsor_count; k++) {
    if (skip != NULL && skip[k]) {
      thrust[k] = out->propulsor_thrust[k];
      continue;
    }
    shipsim_propulsor_load load;
    shipsim_propulsor_load_compute(&config->propulsors[k], &in->actuators->propulsors[k], rho,
                                   in->nu_r, &load);
    thrust[k] = load.thrust;
    out->propulsor_thrust[k] = load.thrust;
    out->propulsor_torque[k] = load.torque;
    out->propulsor_advance_speed[k] = load.advance_speed;
    for (int i = 0; i < 6; i++)
      out->force[i] += load.force[i];
  }
  for (unsigned k = 0; k < config->rudder_count; k++) {
    if (skip_rudder != NULL && skip_rudder[k])
      continue;
    const shipsim_rudder_config *r = &config->rudders[k];
    double slip = 0.0, diameter = 0.0;
    if (r->propulsor >= 0 && (unsigned)r->propulsor < config->propulsor_count) {
      slip = thrust[r->propulsor] > 0.0 ? thrust[r->propulsor] : 0.0;
      diameter = config->propulsors[r->propulsor].diameter;
    }
    double f[6];
    shipsim_rudder_force(r, in->actuators->rudders[k].angle, rho, in->nu_r, slip, diameter, f);
    for (int i = 0; i < 6; i++)
      out->force[i] += f[i];
  }
}

void shipsim__common_terms(const shipsim_vessel_config *config, const shipsim__completion *c,
                           const shipsim_force_input *in, const bool *skip,
                           const bool *skip_rudder, shipsim_force_output *out)
{
  double term[6];
  shipsim_rigid_body_coriolis(&config->particulars, in->nu, term);
  for (int i = 0; i < 6; i++)
    out->force[i] -= term[i];
  shipsim_hydrostatic_restoring(&config->particulars, in->eta, term);
  for (int i = 0; i < 6; i++)
    out->force[i] -= term[i];
  shipsim__completion_damp(c, in->nu_r, out->force);
  shipsim__generic_actuators(config, in, skip, skip_rudder, out);
}
