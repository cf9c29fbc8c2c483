/*
 * shipsim/measure.h — the two helpers behind the figures that the benches, the DP trials
 * and shipsim-validate print for a person: the process's CPU time and a percentile.
 * Header-only (static inline), libc and POSIX clock_gettime only, no DDS.
 */
#ifndef SHIPSIM_MEASURE_H
#define SHIPSIM_MEASURE_H

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <time.h>

#ifdef __cplusplus
extern "C" {
#endif

/* CPU time of this process so far, s (CLOCK_PROCESS_CPUTIME_ID). */
static inline double shipsim_cpu_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static inline int shipsim__compare_doubles(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : (x > y ? 1 : 0);
}

/* The nearest-rank p-quantile (0 < p <= 1) of values[0 .. n-1], which it sorts in place;
 * NaN when n is 0. */
static inline double shipsim_percentile(double *values, size_t n, double p)
{
  if (n == 0)
    return NAN;
  qsort(values, n, sizeof *values, shipsim__compare_doubles);
  const size_t k = (size_t)ceil(p * (double)n) - 1;
  return values[k < n ? k : n - 1];
}

#ifdef __cplusplus
}
#endif

#endif
