/*
 * shipsim/vector3.h — 3-vectors and the zyx rotation matrix, shared by the core's models,
 * the sensor models and the stations' algorithms (DP console, motion driver). Row-major
 * 3x3 matrices, no allocation, header-only (static inline), libm only, no DDS.
 *
 * Rotation: zyx Euler angles (roll phi, pitch theta, yaw psi) as in SNAME / Fossen (2021,
 * eq. 2.18): R = Rz(psi) Ry(theta) Rx(phi) maps a vector given in the rotated (body or
 * platform) frame into the reference (NED or base) frame; R^T maps back.
 */
#ifndef SHIPSIM_VECTOR3_H
#define SHIPSIM_VECTOR3_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* out = a x b (out may alias a or b). */
static inline void shipsim_cross3(const double a[3], const double b[3], double out[3])
{
  const double x = a[1] * b[2] - a[2] * b[1];
  const double y = a[2] * b[0] - a[0] * b[2];
  const double z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

/* out = R x (out must not alias x). */
static inline void shipsim_mat3_vec(const double r[9], const double x[3], double out[3])
{
  for (int i = 0; i < 3; i++)
    out[i] = r[3 * i] * x[0] + r[3 * i + 1] * x[1] + r[3 * i + 2] * x[2];
}

/* out = R^T x (out must not alias x). */
static inline void shipsim_mat3_transposed_vec(const double r[9], const double x[3],
                                               double out[3])
{
  for (int i = 0; i < 3; i++)
    out[i] = r[i] * x[0] + r[3 + i] * x[1] + r[6 + i] * x[2];
}

/* R = Rz(yaw) Ry(pitch) Rx(roll). */
static inline void shipsim_rotation_zyx(double roll, double pitch, double yaw, double r[9])
{
  const double cphi = cos(roll), sphi = sin(roll);
  const double cth = cos(pitch), sth = sin(pitch);
  const double cpsi = cos(yaw), spsi = sin(yaw);
  r[0] = cpsi * cth;
  r[1] = -spsi * cphi + cpsi * sth * sphi;
  r[2] = spsi * sphi + cpsi * cphi * sth;
  r[3] = spsi * cth;
  r[4] = cpsi * cphi + sphi * sth * spsi;
  r[5] = -cpsi * sphi + sth * spsi * cphi;
  r[6] = -sth;
  r[7] = cth * sphi;
  r[8] = cth * cphi;
}

#ifdef __cplusplus
}
#endif

#endif
