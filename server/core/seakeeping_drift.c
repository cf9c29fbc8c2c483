/*
 * seakeeping_drift.c — the shape of the mean wave drift on the waterline, and the energy a
 * hull of draught T reflects.
 *
 * Waterline: half-breadth y(x) = B/2 (1 - |2x/L|^p), p = C_w / (1 - C_w) with C_w =
 * A_wp / (L B) clamped to [0.5, 0.95] (so the shape has the vessel's waterplane area; p = 1
 * is a rhombus, large p a box), cut into 40 panels a side.
 *
 * Mean drift of a short regular wave of amplitude a travelling along k^ = (cos chi, sin chi)
 * (Faltinsen 1990, ch. 5, the asymptotic formula for a wall-sided body in short waves):
 *   F = (rho g / 2) a^2 |R|^2 sum_lit cos^2(incidence) (-n) dl,   cos(incidence) = -k^ . n
 * over the panels that face the wave (k^ . n < 0), n the outward normal; the yaw moment is
 * the sum of x F_y - y F_x at the panel centres. Stored per unit (rho g / 2) a^2 |R|^2 for
 * chi = -180 .. 180 deg in 5 deg steps and interpolated linearly.
 *
 * Reflection: the asymptote holds for waves short against the draught. For longer waves the
 * hull lets energy pass beneath it; the share reflected by a fixed vertical barrier of
 * draught T in deep water (F. Ursell 1947, "The effect of a fixed vertical barrier on
 * surface waves in deep water", Proc. Camb. Phil. Soc. 43, 374-382) is used:
 *   |T|^2 = K1(kT)^2 / (pi^2 I1(kT)^2 + K1(kT)^2),   |R|^2 = 1 - |T|^2
 * with the modified Bessel functions by the polynomial approximations of Abramowitz &
 * Stegun (1964) 9.8.3, 9.8.4, 9.8.7 and 9.8.8 (relative error below 2e-7).
 */
#include <math.h>
#include <string.h>

#include "seakeeping_internal.h"
#include "shipsim/scalar_math.h"

#define PANELS 40

static double bessel_i1(double x)
{
  const double ax = fabs(x);
  double value;
  if (ax < 3.75) {
    const double y = (x / 3.75) * (x / 3.75);
    value = ax * (0.5 + y * (0.87890594 + y * (0.51498869 + y * (0.15084934 +
            y * (0.2658733e-1 + y * (0.301532e-2 + y * 0.32411e-3))))));
  } else {
    const double y = 3.75 / ax;
    double s = 0.2282967e-1 + y * (-0.2895312e-1 + y * (0.1787654e-1 - y * 0.420059e-2));
    s = 0.39894228 + y * (-0.3988024e-1 + y * (-0.362018e-2 + y * (0.163801e-2 +
        y * (-0.1031555e-1 + y * s))));
    value = s * exp(ax) / sqrt(ax);
  }
  return x < 0.0 ? -value : value;
}

static double bessel_k1(double x)
{
  if (x <= 2.0) {
    const double y = x * x / 4.0;
    return log(x / 2.0) * bessel_i1(x) +
           (1.0 / x) * (1.0 + y * (0.15443144 + y * (-0.67278579 + y * (-0.18156897 +
           y * (-0.1919402e-1 + y * (-0.110404e-2 + y * (-0.4686e-4)))))));
  }
  const double y = 2.0 / x;
  return exp(-x) / sqrt(x) *
         (1.25331414 + y * (0.23498619 + y * (-0.3655620e-1 + y * (0.1504268e-1 +
         y * (-0.780353e-2 + y * (0.325614e-2 + y * (-0.68245e-3)))))));
}

double shipsim__reflection(double kt)
{
  if (!(kt > 0.0))
    return 0.0;
  if (kt > 20.0)
    return 1.0;
  const double i1 = bessel_i1(kt), k1 = bessel_k1(kt);
  const double transmitted = k1 * k1 / (SHIPSIM_PI * SHIPSIM_PI * i1 * i1 + k1 * k1);
  return 1.0 - transmitted;
}

void shipsim__hull_drift_shape(shipsim__hull *h, double waterplane_coefficient)
{
  const double cw = fmin(0.95, fmax(0.5, waterplane_coefficient));
  const double p = cw / (1.0 - cw);
  /* Starboard points from bow to stern; the port side is the mirror image. */
  double x[PANELS + 1], y[PANELS + 1];
  for (int i = 0; i <= PANELS; i++) {
    const double s = 1.0 - 2.0 * i / (double)PANELS;   /* 1 (bow) .. -1 (stern) */
    x[i] = 0.5 * h->length * s;
    y[i] = 0.5 * h->beam * (1.0 - pow(fabs(s), p));
  }
  for (int k = 0; k < SHIPSIM__DRIFT_HEADINGS; k++) {
    const double chi = (-180.0 + 5.0 * k) * SHIPSIM_PI / 180.0;
    const double kx = cos(chi), ky = sin(chi);
    double fx = 0.0, fy = 0.0, fn = 0.0;
    for (int side = -1; side <= 1; side += 2) {
      for (int i = 0; i < PANELS; i++) {
        const double x0 = x[i], y0 = side * y[i], x1 = x[i + 1], y1 = side * y[i + 1];
        const double dx = x1 - x0, dy = y1 - y0, length = hypot(dx, dy);
        if (!(length > 0.0))
          continue;
        double nx = dy / length, ny = -dx / length;
        const double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
        if (nx * mx + ny * my < 0.0) { /* outward: away from the centre of a convex shape */
          nx = -nx;
          ny = -ny;
        }
        const double facing = -(kx * nx + ky * ny);
        if (facing <= 0.0)
          continue;
        const double w = facing * facing * length;
        fx -= w * nx;
        fy -= w * ny;
        fn += mx * (-w * ny) - my * (-w * nx);
      }
    }
    h->drift_shape[k][0] = fx;
    h->drift_shape[k][1] = fy;
    h->drift_shape[k][2] = fn;
  }
}

void shipsim__drift_shape_at(const shipsim__hull *h, double chi, double shape[3])
{
  double deg = remainder(chi, 2.0 * SHIPSIM_PI) * 180.0 / SHIPSIM_PI;   /* -180 .. 180 */
  double position = (deg + 180.0) / 5.0;
  int k = (int)floor(position);
  if (k < 0)
    k = 0;
  if (k > SHIPSIM__DRIFT_HEADINGS - 2)
    k = SHIPSIM__DRIFT_HEADINGS - 2;
  const double f = position - k;
  for (int j = 0; j < 3; j++)
    shape[j] = h->drift_shape[k][j] + f * (h->drift_shape[k + 1][j] - h->drift_shape[k][j]);
}
