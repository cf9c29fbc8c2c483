/*
 * shipsim/scalar_math.h — the small scalar helpers the core, the bridge and the stations
 * share: pi and the degree, angle wrapping, clamping and a rate limit. Header-only (static
 * inline), libm only, no DDS: the core and the pure station modules both include it.
 *
 * Angles are radians (DESIGN.md); SHIPSIM_DEG converts degrees to radians (x * SHIPSIM_DEG)
 * and back (x / SHIPSIM_DEG). The formulas are the ones every module used before they were
 * gathered here; determinism runs compare states bit for bit, so do not "improve" them.
 */
#ifndef SHIPSIM_SCALAR_MATH_H
#define SHIPSIM_SCALAR_MATH_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SHIPSIM_PI 3.14159265358979323846
#define SHIPSIM_DEG (SHIPSIM_PI / 180.0)

/* a wrapped to (-pi, pi]: pi and -pi both give pi. */
static inline double shipsim_wrap_pi(double a)
{
  a = fmod(a + SHIPSIM_PI, 2.0 * SHIPSIM_PI);
  if (a <= 0.0)
    a += 2.0 * SHIPSIM_PI;
  return a - SHIPSIM_PI;
}

/* a wrapped to [0, 2 pi) (a negative a within an ulp of 0 rounds up to 2 pi itself). */
static inline double shipsim_wrap_2pi(double a)
{
  a = fmod(a, 2.0 * SHIPSIM_PI);
  return a < 0.0 ? a + 2.0 * SHIPSIM_PI : a;
}

/* x limited to [lo, hi] (lo <= hi); a NaN x stays NaN. */
static inline double shipsim_clamp(double x, double lo, double hi)
{
  return x < lo ? lo : (x > hi ? hi : x);
}

/* actual moved towards order by at most max_change (>= 0): one step of a rate limit. */
static inline double shipsim_approach(double actual, double order, double max_change)
{
  const double d = order - actual;
  return d > max_change ? actual + max_change : (d < -max_change ? actual - max_change : order);
}

#ifdef __cplusplus
}
#endif

#endif
