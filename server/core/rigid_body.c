/*
 * rigid_body.c — rigid-body mass and Coriolis, added-mass Coriolis, hydrostatics and
 * kinematics (equations and sources in shipsim/rigid_body.h).
 *
 * S(a) is the skew-symmetric matrix with S(a) b = a x b.
 */
#include "shipsim/rigid_body.h"

#include <math.h>
#include <string.h>

#include "linalg.h"
#include "shipsim/vector3.h"

/* I_g = m diag(r44^2, r55^2, r66^2) about the CG; parallel axes to CO:
 * I_o = I_g - m S(r_g)^2 (Fossen 2021, eq. 3.37). Row-major 3x3. */
static void inertia_about_origin(const shipsim_particulars *p, double inertia[9])
{
  const double m = p->mass;
  const double *r = p->cg;
  memset(inertia, 0, 9 * sizeof inertia[0]);
  for (int i = 0; i < 3; i++)
    inertia[4 * i] = m * p->gyration[i] * p->gyration[i];
  /* -S(r)^2 = |r|^2 I - r r^T */
  double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      inertia[3 * i + j] += m * ((i == j ? rr : 0.0) - r[i] * r[j]);
}

void shipsim_rigid_body_mass(const shipsim_particulars *p, double m_rb[36])
{
  const double m = p->mass;
  const double *r = p->cg;
  double inertia[9];
  inertia_about_origin(p, inertia);
  memset(m_rb, 0, 36 * sizeof m_rb[0]);
  /* S(r) */
  const double s[9] = {0.0, -r[2], r[1], r[2], 0.0, -r[0], -r[1], r[0], 0.0};
  for (int i = 0; i < 3; i++) {
    m_rb[6 * i + i] = m;
    for (int j = 0; j < 3; j++) {
      m_rb[6 * i + 3 + j] = -m * s[3 * i + j];   /* -m S(r_g) */
      m_rb[6 * (3 + i) + j] = m * s[3 * i + j];  /*  m S(r_g) */
      m_rb[6 * (3 + i) + 3 + j] = inertia[3 * i + j];
    }
  }
}

void shipsim_rigid_body_coriolis(const shipsim_particulars *p, const double nu[6],
                                 double out[6])
{
  /* C_RB(nu) nu = [ m nu2 x nu1 - m nu2 x (r_g x nu2)     ]
   *               [ m r_g x (nu2 x nu1) - (I_o nu2) x nu2 ]   (Fossen 2021, eq. 3.63) */
  const double m = p->mass;
  const double *nu1 = nu;
  const double *nu2 = nu + 3;
  double inertia[9], a[3], b[3], c[3];
  inertia_about_origin(p, inertia);

  shipsim_cross3(nu2, nu1, a);
  shipsim_cross3(p->cg, nu2, b);
  shipsim_cross3(nu2, b, c);
  for (int i = 0; i < 3; i++)
    out[i] = m * a[i] - m * c[i];

  shipsim_cross3(p->cg, a, b);
  double iw[3];
  shipsim_mat3_vec(inertia, nu2, iw);
  shipsim_cross3(iw, nu2, c);
  for (int i = 0; i < 3; i++)
    out[3 + i] = m * b[i] - c[i];
}

void shipsim_added_mass_coriolis(const double added_mass[36], const double nu_r[6],
                                 double out[6])
{
  /* C_A(nu_r) nu_r = [ -S(a1) nu2 ; -S(a1) nu1 - S(a2) nu2 ] with [a1; a2] = M_A nu_r
   * (Fossen 2021, eq. 6.43): i.e. [ nu2 x a1 ; nu1 x a1 + nu2 x a2 ]. */
  double a[6];
  shipsim__mat6_vec(added_mass, nu_r, a);
  double t1[3], t2[3];
  shipsim_cross3(nu_r + 3, a, t1);
  out[0] = t1[0];
  out[1] = t1[1];
  out[2] = t1[2];
  shipsim_cross3(nu_r, a, t1);
  shipsim_cross3(nu_r + 3, a + 3, t2);
  for (int i = 0; i < 3; i++)
    out[3 + i] = t1[i] + t2[i];
}

void shipsim_hydrostatic_restoring(const shipsim_particulars *p, const double eta[6],
                                   double g[6])
{
  const double rho = p->water_density;
  const double volume = p->mass / rho;
  const double phi = eta[3], theta = eta[4];
  const double cphi = cos(phi), sphi = sin(phi), cth = cos(theta), sth = sin(theta);
  /* Extra buoyancy rho g A_wp z acts upwards (-z in NED); g is its negative expressed in
   * the body frame: g_1..3 = R(Theta)^T [0 0 rho g A_wp z]^T (third row of R). */
  const double heave = rho * SHIPSIM_GRAVITY * p->waterplane_area * eta[2];
  g[0] = -sth * heave;
  g[1] = cth * sphi * heave;
  g[2] = cth * cphi * heave;
  g[3] = rho * SHIPSIM_GRAVITY * volume * p->gm_transverse * sphi * cth * cphi;
  g[4] = rho * SHIPSIM_GRAVITY * volume * p->gm_longitudinal * sth * cth * cphi;
  g[5] = 0.0;
}

void shipsim_kinematics(const double eta[6], const double nu[6], double eta_dot[6])
{
  const double phi = eta[3], theta = eta[4], psi = eta[5];
  const double cphi = cos(phi), sphi = sin(phi);
  const double cth = cos(theta), sth = sin(theta), tth = tan(theta);
  const double cpsi = cos(psi), spsi = sin(psi);
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  /* R(Theta) zyx (Fossen 2021, eq. 2.18) */
  eta_dot[0] = cpsi * cth * u + (-spsi * cphi + cpsi * sth * sphi) * v +
               (spsi * sphi + cpsi * cphi * sth) * w;
  eta_dot[1] = spsi * cth * u + (cpsi * cphi + sphi * sth * spsi) * v +
               (-cpsi * sphi + sth * spsi * cphi) * w;
  eta_dot[2] = -sth * u + cth * sphi * v + cth * cphi * w;
  /* T(Theta) (Fossen 2021, eq. 2.29); singular only at theta = +-90 deg */
  eta_dot[3] = p + sphi * tth * q + cphi * tth * r;
  eta_dot[4] = cphi * q - sphi * r;
  eta_dot[5] = (sphi / cth) * q + (cphi / cth) * r;
}

void shipsim_current_in_body(const double eta[6], double current_north, double current_east,
                             double nu_c[6])
{
  const double phi = eta[3], theta = eta[4], psi = eta[5];
  const double cphi = cos(phi), sphi = sin(phi);
  const double cth = cos(theta), sth = sin(theta);
  const double cpsi = cos(psi), spsi = sin(psi);
  /* R^T v with v = [vn ve 0] */
  nu_c[0] = cpsi * cth * current_north + spsi * cth * current_east;
  nu_c[1] = (-spsi * cphi + cpsi * sth * sphi) * current_north +
            (cpsi * cphi + sphi * sth * spsi) * current_east;
  nu_c[2] = (spsi * sphi + cpsi * cphi * sth) * current_north +
            (-cpsi * sphi + sth * spsi * cphi) * current_east;
  nu_c[3] = nu_c[4] = nu_c[5] = 0.0;
}
