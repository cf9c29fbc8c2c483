/* stewart.c — inverse and forward kinematics of a 6-6 Stewart platform (stewart.h). */
#include "stewart.h"

#include <math.h>
#include <string.h>

#include "motion_math.h"
#include "shipsim/vector3.h"

/* l_i = p + R P_i - B_i, and R P_i (needed by the Jacobian). */
static void leg_vectors(const shipsim_stewart_geometry *g, const double q[6],
                        double legs[SHIPSIM_STEWART_LEGS][3],
                        double arms[SHIPSIM_STEWART_LEGS][3])
{
  double r[9];
  shipsim_rotation_zyx(q[3], q[4], q[5], r);
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    shipsim_mat3_vec(r, g->platform[i], arms[i]);
    for (int k = 0; k < 3; k++)
      legs[i][k] = q[k] + arms[i][k] - g->base[i][k];
  }
}

void shipsim_stewart_inverse(const shipsim_stewart_geometry *g, const double q[6],
                             double lengths[SHIPSIM_STEWART_LEGS],
                             double n[SHIPSIM_STEWART_LEGS][3])
{
  double legs[SHIPSIM_STEWART_LEGS][3], arms[SHIPSIM_STEWART_LEGS][3];
  leg_vectors(g, q, legs, arms);
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    lengths[i] = shipsim_motion_norm(legs[i]);
    if (n != NULL)
      for (int k = 0; k < 3; k++)
        n[i][k] = legs[i][k] / lengths[i];
  }
}

void shipsim_stewart_jacobian(const shipsim_stewart_geometry *g, const double q[6],
                              double jacobian[36])
{
  double legs[SHIPSIM_STEWART_LEGS][3], arms[SHIPSIM_STEWART_LEGS][3], axes[3][3];
  leg_vectors(g, q, legs, arms);
  shipsim_motion_euler_axes(q[4], q[5], axes);
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    double n[3], moment[3];
    const double length = shipsim_motion_norm(legs[i]);
    for (int k = 0; k < 3; k++)
      n[k] = legs[i][k] / length;
    shipsim_cross3(arms[i], n, moment);
    for (int k = 0; k < 3; k++) {
      jacobian[6 * i + k] = n[k];
      jacobian[6 * i + 3 + k] = shipsim_motion_dot(axes[k], moment);
    }
  }
}

static double worst_residual(const shipsim_stewart_geometry *g, const double q[6],
                             const double lengths[SHIPSIM_STEWART_LEGS],
                             double residual[SHIPSIM_STEWART_LEGS])
{
  double now[SHIPSIM_STEWART_LEGS], worst = 0.0;
  shipsim_stewart_inverse(g, q, now, NULL);
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    residual[i] = now[i] - lengths[i];
    worst = fmax(worst, fabs(residual[i]));
  }
  return isfinite(worst) ? worst : HUGE_VAL;
}

int shipsim_stewart_forward(const shipsim_stewart_geometry *g,
                            const double lengths[SHIPSIM_STEWART_LEGS], double q[6],
                            double tolerance, int max_iterations)
{
  double x[6], residual[SHIPSIM_STEWART_LEGS];
  memcpy(x, q, sizeof x);
  double worst = worst_residual(g, x, lengths, residual);
  for (int iteration = 0; iteration <= max_iterations; iteration++) {
    if (worst <= tolerance) {
      memcpy(q, x, sizeof x);
      return iteration;
    }
    if (iteration == max_iterations)
      break;
    double jacobian[36];
    shipsim_stewart_jacobian(g, x, jacobian);
    if (!shipsim_motion_solve6(jacobian, residual))
      return -1;
    for (int k = 0; k < 6; k++)
      x[k] -= residual[k];
    worst = worst_residual(g, x, lengths, residual);
  }
  return -1;
}
