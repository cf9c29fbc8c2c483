/*
 * environment_gusts.c — the gust realisation (environment_internal.h).
 *
 *   u_gust(t) = sum_i a_i cos(2 pi f_i t + phi_i),  a_i = sqrt(2 int_bin S(f) df)
 *
 * with S the gust spectrum of shipsim/wind.h for the mean speed U. The band [1/3600, 1] Hz
 * (gust periods from one hour down to one second: slower changes are the mean wind's, faster
 * ones do not move a ship) is cut into `count` bins of equal width in log f; each bin has
 * one component at a uniformly random place (log scale) and a random phase, drawn from the
 * gust stream in that order. The energy outside the band is not added: the gust variance is
 * the spectrum's within the band. The frequencies and phases depend on the seed and count
 * only, so a new mean speed changes the amplitudes alone and the gusts blend smoothly.
 */
#include <math.h>
#include <stdlib.h>

#include "environment_internal.h"
#include "shipsim/random.h"
#include "shipsim/scalar_math.h"
#include "shipsim/wind.h"

#define LOW_HZ (1.0 / 3600.0)
#define HIGH_HZ 1.0
#define SIMPSON_INTERVALS 8

/* int S df over [a, b] in log f (S df = S f dln f). */
static double bin_energy(shipsim_gust_spectrum kind, double u, double log_a, double log_b)
{
  const double h = (log_b - log_a) / SIMPSON_INTERVALS;
  double sum = 0.0;
  for (int j = 0; j <= SIMPSON_INTERVALS; j++) {
    const double f = exp(log_a + j * h);
    const double weight = (j == 0 || j == SIMPSON_INTERVALS) ? 1.0 : (j % 2 ? 4.0 : 2.0);
    sum += weight * shipsim_gust_spectrum_density(kind, u, f) * f;
  }
  return sum * h / 3.0;
}

shipsim_wave_component *shipsim__gust_components(shipsim_gust_spectrum kind, double mean_speed,
                                                 unsigned count, uint64_t seed)
{
  shipsim_wave_component *c = calloc(count > 0 ? count : 1, sizeof *c);
  if (c == NULL)
    return NULL;
  shipsim_random random;
  shipsim_random_seed(&random, seed);
  const double log_low = log(LOW_HZ), step = (log(HIGH_HZ) - log_low) / count;
  for (unsigned i = 0; i < count; i++) {
    const double a = log_low + i * step;
    c[i].omega = 2.0 * SHIPSIM_PI * exp(a + shipsim_random_uniform(&random) * step);
    c[i].amplitude = kind == SHIPSIM_GUST_NONE || !(mean_speed > 0.0)
                         ? 0.0
                         : sqrt(2.0 * bin_energy(kind, mean_speed, a, a + step));
  }
  for (unsigned i = 0; i < count; i++)
    c[i].phase = 2.0 * SHIPSIM_PI * shipsim_random_uniform(&random);
  return c;
}
