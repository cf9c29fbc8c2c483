/*
 * spectral_analysis.c — record statistics and Welch spectra (spectral_analysis.h).
 *
 * FFT: iterative radix-2 Cooley-Tukey on interleaved complex doubles. Welch (1967): for
 * segments x_m of N samples, window w_n = sin^2(pi n / N) (Hann), X_k = sum w_n x_n
 * e^{-2 pi i k n / N}; one-sided S(omega_k) = 2 dt |X_k|^2 / (2 pi sum w^2), averaged over
 * the segments (k = 0 and N/2 not doubled), omega_k = 2 pi k / (N dt).
 */
#include "spectral_analysis.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define PEAK_SMOOTHING 0.06   /* half-width of each box pass, in ln(omega) */

static void fft(double *data, size_t n)
{
  for (size_t i = 1, j = 0; i < n; i++) {   /* bit reversal */
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1)
      j ^= bit;
    j ^= bit;
    if (i < j) {
      double tr = data[2 * i], ti = data[2 * i + 1];
      data[2 * i] = data[2 * j];
      data[2 * i + 1] = data[2 * j + 1];
      data[2 * j] = tr;
      data[2 * j + 1] = ti;
    }
  }
  for (size_t length = 2; length <= n; length <<= 1) {
    const double angle = -2.0 * SHIPSIM_PI / (double)length;
    for (size_t start = 0; start < n; start += length) {
      for (size_t k = 0; k < length / 2; k++) {
        const double wr = cos(angle * (double)k), wi = sin(angle * (double)k);
        double *a = data + 2 * (start + k), *b = data + 2 * (start + k + length / 2);
        const double br = b[0] * wr - b[1] * wi, bi = b[0] * wi + b[1] * wr;
        b[0] = a[0] - br;
        b[1] = a[1] - bi;
        a[0] += br;
        a[1] += bi;
      }
    }
  }
}

int shipsim_spectrum_welch(const double *x, size_t n, double dt, size_t segment,
                           shipsim_spectrum_estimate *out)
{
  memset(out, 0, sizeof *out);
  size_t length = 64;
  while (length * 2 <= segment && length * 2 <= n)
    length *= 2;
  if (n < length || !(dt > 0.0))
    return -1;
  double mean = 0.0;
  for (size_t i = 0; i < n; i++)
    mean += x[i];
  mean /= (double)n;
  double *buffer = malloc(2 * length * sizeof *buffer);
  double *window = malloc(length * sizeof *window);
  out->count = length / 2 + 1;
  out->density = calloc(out->count, sizeof *out->density);
  if (buffer == NULL || window == NULL || out->density == NULL) {
    free(buffer);
    free(window);
    shipsim_spectrum_free(out);
    return -1;
  }
  double window_power = 0.0;
  for (size_t i = 0; i < length; i++) {
    const double s = sin(SHIPSIM_PI * (double)i / (double)length);
    window[i] = s * s;
    window_power += window[i] * window[i];
  }
  size_t segments = 0;
  for (size_t start = 0; start + length <= n; start += length / 2, segments++) {
    for (size_t i = 0; i < length; i++) {
      buffer[2 * i] = (x[start + i] - mean) * window[i];
      buffer[2 * i + 1] = 0.0;
    }
    fft(buffer, length);
    for (size_t k = 0; k < out->count; k++) {
      const double power = buffer[2 * k] * buffer[2 * k] + buffer[2 * k + 1] * buffer[2 * k + 1];
      const double one_sided = (k == 0 || k == length / 2) ? 1.0 : 2.0;
      out->density[k] += one_sided * dt * power / (2.0 * SHIPSIM_PI * window_power);
    }
  }
  for (size_t k = 0; k < out->count; k++)
    out->density[k] /= (double)segments;
  out->d_omega = 2.0 * SHIPSIM_PI / ((double)length * dt);
  free(buffer);
  free(window);
  return 0;
}

void shipsim_spectrum_free(shipsim_spectrum_estimate *s)
{
  free(s->density);
  s->density = NULL;
  s->count = 0;
}

/* One pass of a box filter of half-width h in ln(omega): out[k] = the mean of in over the
 * bins between omega_k e^-h and omega_k e^h (prefix sums; bin 0 is left out). */
static void log_box(const double *in, double *out, double *prefix, size_t n, double h)
{
  prefix[0] = 0.0;
  for (size_t k = 1; k < n; k++)
    prefix[k] = prefix[k - 1] + in[k];
  for (size_t k = 1; k < n; k++) {
    size_t lo = (size_t)floor((double)k * exp(-h));
    size_t hi = (size_t)ceil((double)k * exp(h));
    if (lo < 1)
      lo = 1;
    if (hi > n - 1)
      hi = n - 1;
    if (hi <= lo) {
      out[k] = in[k];
      continue;
    }
    out[k] = (prefix[hi] - prefix[lo - 1]) / (double)(hi - lo + 1);
  }
  out[0] = 0.0;
}

double shipsim_spectrum_peak_period(const shipsim_spectrum_estimate *s)
{
  if (s->count < 8)
    return 0.0;
  double *a = malloc(s->count * sizeof *a);
  double *b = malloc(s->count * sizeof *b);
  double *prefix = malloc(s->count * sizeof *prefix);
  if (a == NULL || b == NULL || prefix == NULL) {
    free(a);
    free(b);
    free(prefix);
    return 0.0;
  }
  /* Three box passes of half-width 6 % make a near-Gaussian kernel of sigma 6 % in ln w. */
  log_box(s->density, a, prefix, s->count, PEAK_SMOOTHING);
  log_box(a, b, prefix, s->count, PEAK_SMOOTHING);
  log_box(b, a, prefix, s->count, PEAK_SMOOTHING);
  size_t best = 2;
  for (size_t k = 2; k + 1 < s->count; k++)
    if (a[k] > a[best])
      best = k;
  double position = (double)best;
  const double left = a[best - 1], middle = a[best], right = a[best + 1];
  const double curvature = left - 2.0 * middle + right;
  if (curvature < 0.0)
    position += 0.5 * (left - right) / curvature;
  const double peak = a[best];
  free(a);
  free(b);
  free(prefix);
  if (!(peak > 0.0))
    return 0.0;
  return 2.0 * SHIPSIM_PI / (position * s->d_omega);
}

void shipsim_record_analyse(const double *x, size_t n, double dt, size_t segment,
                            shipsim_record_stats *out)
{
  memset(out, 0, sizeof *out);
  if (n == 0)
    return;
  double mean = 0.0;
  for (size_t i = 0; i < n; i++) {
    mean += x[i];
    if (fabs(x[i]) > out->max_abs)
      out->max_abs = fabs(x[i]);
  }
  mean /= (double)n;
  double variance = 0.0;
  for (size_t i = 0; i < n; i++)
    variance += (x[i] - mean) * (x[i] - mean);
  variance /= (double)n;
  out->mean = mean;
  out->sigma = sqrt(variance);
  out->significant = 2.0 * out->sigma;
  shipsim_spectrum_estimate s;
  if (shipsim_spectrum_welch(x, n, dt, segment, &s) != 0)
    return;
  out->peak_period = shipsim_spectrum_peak_period(&s);
  double m0 = 0.0, m2 = 0.0;
  for (size_t k = 1; k < s.count; k++) {
    const double w = (double)k * s.d_omega;
    m0 += s.density[k] * s.d_omega;
    m2 += w * w * s.density[k] * s.d_omega;
  }
  if (m2 > 0.0)
    out->zero_crossing_period = 2.0 * SHIPSIM_PI * sqrt(m0 / m2);
  shipsim_spectrum_free(&s);
}
