/*
 * seakeeping_rao.c — first-order motion from a vessel's table of transfer functions.
 *
 * Table (shipsim_motion_rao, shipsim/vessel_config.h): H_j(omega, chi) at the points
 * omega_f, chi_d, body axes (x fwd, y stbd, z down), per metre of wave amplitude, for the
 * motion of the reference point r = (x_r, y_r, z_r) relative to the wave elevation there.
 *
 * Interpolation (as MSS waveForceRAO.m, Fossen 2021, Handbook of Marine Craft
 * Hydrodynamics and Motion Control, 2nd ed., Sec. 10.2.1): the real and imaginary parts
 * separately (no phase unwrapping), linearly in the wave frequency omega and then in the
 * relative direction chi. The port side by the hull's symmetry about its centre plane:
 *   H_j(-chi) = s_j H_j(chi),  s = (1, -1, 1, -1, 1, -1)  (sway, roll, yaw change sign).
 * Below the lowest frequency the first row holds (the long-wave limit, where heave and
 * the excursions follow the water); above the highest the response is taken as 0 (the
 * tables end where waves are a few metres long).
 *
 * Zero-speed tables at speed: the table is used at the wave frequency and the encounter
 * frequency only enters the phase rate (MSS waveForceRAO.m does the same); the shift of
 * the resonances with speed is not modelled.
 *
 * From the reference point to the body origin CO (both in the body frame):
 *   phase   the wave at r leads the wave at CO by -k . r:  H' = H e^{-i (k_x x_r + k_y y_r)}
 *           (k_x = k cos chi, k_y = k sin chi)
 *   motion  a point p of the body moves by xi_t + theta x p (small angles), so
 *           xi_t(CO) = xi_t(r) - theta x r:
 *     surge -= pitch z_r - yaw y_r,  sway -= yaw x_r - roll z_r,  heave -= roll y_r - pitch x_r
 */
#include <math.h>

#include "seakeeping_internal.h"
#include "shipsim/scalar_math.h"

/* Index i and weight w so that x = (1 - w) x_i + w x_{i+1} (clamped to the ends). */
static void bracket(const double *x, unsigned n, double v, unsigned *i, double *w)
{
  if (v <= x[0]) {
    *i = 0;
    *w = 0.0;
    return;
  }
  if (v >= x[n - 1]) {
    *i = n - 2;
    *w = 1.0;
    return;
  }
  unsigned lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const unsigned mid = (lo + hi) / 2;
    if (x[mid] <= v)
      lo = mid;
    else
      hi = mid;
  }
  *i = lo;
  *w = (v - x[lo]) / (x[lo + 1] - x[lo]);
}

void shipsim__rao_response(const shipsim_motion_rao *t, double omega, double k, double chi,
                           double re[6], double im[6])
{
  static const double mirror[6] = {1.0, -1.0, 1.0, -1.0, 1.0, -1.0};
  for (int j = 0; j < 6; j++)
    re[j] = im[j] = 0.0;
  const unsigned nf = t->frequency_count;
  if (!(omega > 0.0) || omega > t->frequency[nf - 1])
    return;
  chi = remainder(chi, 2.0 * SHIPSIM_PI);
  const bool port = chi < 0.0;
  const double side = fabs(chi);

  unsigned f, d;
  double wf, wd;
  bracket(t->frequency, nf, omega, &f, &wf);
  bracket(t->direction, t->direction_count, side, &d, &wd);
  const double weight[4] = {(1.0 - wd) * (1.0 - wf), (1.0 - wd) * wf, wd * (1.0 - wf), wd * wf};
  const unsigned at[4] = {(d * nf + f) * 6, (d * nf + f + 1) * 6, ((d + 1) * nf + f) * 6,
                          ((d + 1) * nf + f + 1) * 6};
  double h_re[6] = {0}, h_im[6] = {0};
  for (int c = 0; c < 4; c++) {
    if (weight[c] == 0.0)
      continue;
    for (int j = 0; j < 6; j++) {
      h_re[j] += weight[c] * t->re[at[c] + (unsigned)j];
      h_im[j] += weight[c] * t->im[at[c] + (unsigned)j];
    }
  }
  if (port)
    for (int j = 0; j < 6; j++) {
      h_re[j] *= mirror[j];
      h_im[j] *= mirror[j];
    }

  /* The wave at the reference point, in terms of the wave at CO. */
  const double *r = t->reference;
  const double shift = -k * (cos(chi) * r[0] + sin(chi) * r[1]);
  const double c = cos(shift), s = sin(shift);
  for (int j = 0; j < 6; j++) {
    const double a = h_re[j], b = h_im[j];
    h_re[j] = a * c - b * s;
    h_im[j] = a * s + b * c;
  }
  /* The motion of CO: xi_t(CO) = xi_t(r) - theta x r. */
  const double *th_re = &h_re[3], *th_im = &h_im[3];
  re[0] = h_re[0] - (th_re[1] * r[2] - th_re[2] * r[1]);
  im[0] = h_im[0] - (th_im[1] * r[2] - th_im[2] * r[1]);
  re[1] = h_re[1] - (th_re[2] * r[0] - th_re[0] * r[2]);
  im[1] = h_im[1] - (th_im[2] * r[0] - th_im[0] * r[2]);
  re[2] = h_re[2] - (th_re[0] * r[1] - th_re[1] * r[0]);
  im[2] = h_im[2] - (th_im[0] * r[1] - th_im[1] * r[0]);
  for (int j = 3; j < 6; j++) {
    re[j] = h_re[j];
    im[j] = h_im[j];
  }
}
