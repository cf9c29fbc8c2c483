/* motion_math.c — dot, norm, Euler rates, a 6x6 solve for the motion driver (motion_math.h). */
#include "motion_math.h"

#include <math.h>

double shipsim_motion_dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double shipsim_motion_norm(const double a[3])
{
  return sqrt(shipsim_motion_dot(a, a));
}

void shipsim_motion_euler_rates(double roll, double pitch, const double w[3], double rates[3])
{
  const double cf = cos(roll), sf = sin(roll);
  const double ct = cos(pitch), tt = tan(pitch);
  const double p = w[0], q = w[1], r = w[2];
  rates[0] = p + sf * tt * q + cf * tt * r;
  rates[1] = cf * q - sf * r;
  rates[2] = (sf * q + cf * r) / ct;
}

void shipsim_motion_euler_axes(double pitch, double yaw, double axes[3][3])
{
  const double ct = cos(pitch), st = sin(pitch);
  const double cp = cos(yaw), sp = sin(yaw);
  axes[0][0] = cp * ct;
  axes[0][1] = sp * ct;
  axes[0][2] = -st;
  axes[1][0] = -sp;
  axes[1][1] = cp;
  axes[1][2] = 0.0;
  axes[2][0] = 0.0;
  axes[2][1] = 0.0;
  axes[2][2] = 1.0;
}

bool shipsim_motion_solve6(double a[36], double b[6])
{
  double scale = 0.0;
  for (int i = 0; i < 36; i++)
    scale = fmax(scale, fabs(a[i]));
  if (!(scale > 0.0) || !isfinite(scale))
    return false;
  for (int col = 0; col < 6; col++) {
    int pivot = col;
    for (int row = col + 1; row < 6; row++)
      if (fabs(a[6 * row + col]) > fabs(a[6 * pivot + col]))
        pivot = row;
    if (fabs(a[6 * pivot + col]) <= 1e-13 * scale)
      return false;
    if (pivot != col) {
      for (int k = 0; k < 6; k++) {
        double t = a[6 * col + k];
        a[6 * col + k] = a[6 * pivot + k];
        a[6 * pivot + k] = t;
      }
      double t = b[col];
      b[col] = b[pivot];
      b[pivot] = t;
    }
    for (int row = col + 1; row < 6; row++) {
      double factor = a[6 * row + col] / a[6 * col + col];
      for (int k = col; k < 6; k++)
        a[6 * row + k] -= factor * a[6 * col + k];
      b[row] -= factor * b[col];
    }
  }
  for (int row = 5; row >= 0; row--) {
    double s = b[row];
    for (int k = row + 1; k < 6; k++)
      s -= a[6 * row + k] * b[k];
    b[row] = s / a[6 * row + row];
  }
  return true;
}
