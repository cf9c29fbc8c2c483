/*
 * environment_current.c — the current's slow variation (environment_internal.h).
 *
 * Fossen (2021) Sec. 10.3 models a slowly varying current speed (and direction) as a
 * first-order Gauss-Markov process V' + V / T = w. Its one-sided spectrum for a process of
 * variance sigma^2 is S(w) = (2 sigma^2 T / pi) / (1 + (w T)^2). Here it is realised, for
 * unit variance, as a sum of 16 harmonics, so the current is a pure function of time like
 * the rest of the environment:
 *   r(t) = sum_j c_j cos(w_j t + phi_j),  w_j random in the j-th of 16 log-spaced bins over
 *   [0.05 / T, 20 / T] (periods from about 125 T down to T / 3), c_j^2 = 2 P_j / P with P_j
 *   = (2 / pi) (atan(w_b T) - atan(w_a T)) the bin's share, so sum c_j^2 / 2 = 1 exactly.
 * Speed (which = 0) and direction (which = 1) have independent phases and frequencies.
 */
#include <math.h>

#include "environment_internal.h"
#include "shipsim/random.h"
#include "shipsim/scalar_math.h"

void shipsim__current_variation_init(shipsim__current_variation *v, double time_constant,
                                     uint64_t seed)
{
  shipsim_random random;
  shipsim_random_seed(&random, seed);
  v->time_constant = time_constant;
  const double log_low = log(0.05 / time_constant);
  const double step = (log(20.0 / time_constant) - log_low) / SHIPSIM__CURRENT_HARMONICS;
  for (int which = 0; which < 2; which++) {
    double total = 0.0;
    for (int j = 0; j < SHIPSIM__CURRENT_HARMONICS; j++) {
      const double a = exp(log_low + j * step), b = exp(log_low + (j + 1) * step);
      v->omega[which][j] = exp(log_low + (j + shipsim_random_uniform(&random)) * step);
      v->amplitude[which][j] = atan(b * time_constant) - atan(a * time_constant);
      total += v->amplitude[which][j];
      v->phase[which][j] = 2.0 * SHIPSIM_PI * shipsim_random_uniform(&random);
    }
    for (int j = 0; j < SHIPSIM__CURRENT_HARMONICS; j++)
      v->amplitude[which][j] = sqrt(2.0 * v->amplitude[which][j] / total);
  }
}

double shipsim__current_variation_at(const shipsim__current_variation *v, int which, double t)
{
  double r = 0.0;
  for (int j = 0; j < SHIPSIM__CURRENT_HARMONICS; j++)
    r += v->amplitude[which][j] * cos(v->omega[which][j] * t + v->phase[which][j]);
  return r;
}
