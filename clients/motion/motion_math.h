/*
 * motion_math.h — the small dense algebra of the motion-platform driver beyond the shared
 * 3-vectors and rotations of shipsim/vector3.h: dot and norm, the Euler-rate transform and
 * a 6x6 linear solve. Row-major, no allocation, no I/O.
 *
 * Angles are zyx Euler angles (roll phi, pitch theta, yaw psi) as in SNAME / Fossen
 * (2021, ch. 2.2), as in shipsim_rotation_zyx.
 */
#ifndef SHIPSIM_MOTION_MATH_H
#define SHIPSIM_MOTION_MATH_H

#include <stdbool.h>

#include "shipsim/scalar_math.h"

/* The older name of SHIPSIM_DEG, still used by the platform file's reader and checks. */
#define SHIPSIM_MOTION_DEG SHIPSIM_DEG
/* Standard gravity, m/s^2 (CGPM 1901; the value every washout paper uses). */
#define SHIPSIM_MOTION_G 9.80665

double shipsim_motion_dot(const double a[3], const double b[3]);
double shipsim_motion_norm(const double a[3]);

/*
 * Euler-angle rates from the body-frame angular velocity w (Fossen 2021, eq. 2.41):
 * [phi' theta' psi'] = T(phi, theta) w. Singular at theta = +-pi/2, which neither a
 * ship nor a platform reaches; the caller keeps |theta| well below it.
 */
void shipsim_motion_euler_rates(double roll, double pitch, const double w[3], double rates[3]);

/*
 * Columns of the map from Euler rates to the angular velocity expressed in the
 * reference frame: w_ref = e_roll phi' + e_pitch theta' + e_yaw psi', with
 * e_roll = Rz Ry x, e_pitch = Rz y, e_yaw = z. Written into axes[0..2][3].
 */
void shipsim_motion_euler_axes(double pitch, double yaw, double axes[3][3]);

/*
 * Solve the 6x6 system A x = b (A row-major, destroyed; b becomes x) by Gaussian
 * elimination with partial pivoting. Returns false if A is singular to working precision.
 */
bool shipsim_motion_solve6(double a[36], double b[6]);

#endif
