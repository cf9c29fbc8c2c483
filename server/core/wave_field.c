/*
 * wave_field.c — a realised, seeded wave field (shipsim/waves.h).
 *
 *   zeta(x, y, t) = sum_i a_i cos(omega_i t - k_i (x cos beta_i + y sin beta_i) + phi_i)
 *
 * Layout of one irregular system of N components, all drawn from its own xoshiro256**
 * stream (shipsim/random.h) in a fixed order, so the same settings and seed give the same
 * field on every machine:
 *   band    [w_lo, w_hi] holding the energy between the 0.1 % and 99.7 % points of the
 *           cumulative spectrum E (found on a log grid from 0.05 wp to 30 wp);
 *   bins    N bins cut at equal steps of c(w) = half the energy fraction + half the
 *           frequency fraction of the band: narrow at the peak (about 0.6 % of wp for 200
 *           components), still resolving the tail that drives accelerations;
 *   omega   one component at a uniformly random place in each bin. Equidistant
 *           frequencies would make the record periodic with period 2 pi / dw (about 500 s
 *           for 200 components at Tp = 8 s); with unequal bins and random offsets no two
 *           spacings are commensurate and the autocorrelation stays near zero for hours
 *           (tests/unit/test_waves.c checks 10 min to 6 h);
 *   a       a_i = sqrt(2 int_bin S d_omega) (Simpson's rule), then all scaled so that
 *           sum a_i^2 / 2 = Hs^2 / 16 (the 0.4 % outside the band is redistributed);
 *   phi     uniform in [0, 2 pi);
 *   beta    long-crested: the mean direction. Short-crested: stratified sampling of the
 *           cos-2s distribution — a random permutation p of 0..N-1 and
 *           theta_i = F^-1((p_i + v_i) / N) with F the tabulated CDF of D (2049 points) —
 *           so every frequency has one direction and the directions follow D.
 * A regular wave is one component: a = H/2, omega = 2 pi / T, random phase.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/random.h"
#include "shipsim/scalar_math.h"
#include "shipsim/waves.h"

#define BAND_GRID 4000
#define SPREAD_GRID 2049
#define SIMPSON_INTERVALS 16

struct shipsim_wave_field {
  shipsim_sea_system_config systems[SHIPSIM_MAX_SEA_SYSTEMS];
  unsigned system_count;
  shipsim_wave_component *components;
  unsigned count;
};

/* The system with its defaults filled in. */
static shipsim_sea_system_config with_defaults(const shipsim_sea_system_config *given,
                                               unsigned index, uint64_t seed)
{
  shipsim_sea_system_config s = *given;
  if (s.spectrum == SHIPSIM_SPECTRUM_JONSWAP && s.gamma == 0.0)
    s.gamma = SHIPSIM_DEFAULT_JONSWAP_GAMMA;
  if (s.components == 0)
    s.components = s.spectrum == SHIPSIM_SPECTRUM_REGULAR ? 1u : SHIPSIM_DEFAULT_WAVE_COMPONENTS;
  if (s.seed == 0)
    s.seed = shipsim_random_derive(seed, index + 1u);
  return s;
}

static double simpson(const shipsim_sea_system_config *sea, double a, double b)
{
  const double h = (b - a) / SIMPSON_INTERVALS;
  double sum = shipsim_wave_spectrum_density(sea, a) + shipsim_wave_spectrum_density(sea, b);
  for (int j = 1; j < SIMPSON_INTERVALS; j++)
    sum += (j % 2 ? 4.0 : 2.0) * shipsim_wave_spectrum_density(sea, a + j * h);
  return sum * h / 3.0;
}

/*
 * The N + 1 bin edges of an irregular system: the band between the 0.1 % and 99.7 % points
 * of the cumulative energy E(w) (log grid from 0.05 wp to 30 wp), cut at equal steps of
 * c(w) = (E(w) - E(lo)) / (2 (E(hi) - E(lo))) + (w - lo) / (2 (hi - lo)): half equal
 * energy (fine bins at the peak), half equal width (the tail still resolved).
 * Returns SHIPSIM_OK, SHIPSIM_E_RANGE (no energy) or SHIPSIM_E_NOMEM.
 */
static int bin_edges(const shipsim_sea_system_config *sea, unsigned n, double *edges)
{
  const double wp = shipsim_wave_peak_frequency(sea);
  const double start = log(0.05 * wp), stop = log(30.0 * wp);
  const double step = (stop - start) / (BAND_GRID - 1);
  double *omega = malloc(BAND_GRID * sizeof *omega);
  double *cumulative = malloc(BAND_GRID * sizeof *cumulative);
  if (omega == NULL || cumulative == NULL) {
    free(omega);
    free(cumulative);
    return SHIPSIM_E_NOMEM;
  }
  omega[0] = exp(start);
  cumulative[0] = 0.0;
  double previous = shipsim_wave_spectrum_density(sea, omega[0]) * omega[0];
  for (int i = 1; i < BAND_GRID; i++) {
    omega[i] = exp(start + i * step);
    const double value = shipsim_wave_spectrum_density(sea, omega[i]) * omega[i]; /* S w dln w */
    cumulative[i] = cumulative[i - 1] + 0.5 * (value + previous) * step;
    previous = value;
  }
  const double total = cumulative[BAND_GRID - 1];
  int rc = total > 0.0 && isfinite(total) ? SHIPSIM_OK : SHIPSIM_E_RANGE;
  int lo = 0, hi = BAND_GRID - 1;
  while (rc == SHIPSIM_OK && lo < BAND_GRID - 1 && cumulative[lo + 1] < 0.001 * total)
    lo++;
  while (rc == SHIPSIM_OK && hi > lo + 1 && cumulative[hi - 1] > 0.997 * total)
    hi--;
  if (rc == SHIPSIM_OK && hi <= lo + 1)
    rc = SHIPSIM_E_RANGE;
  if (rc == SHIPSIM_OK) {
    const double e0 = cumulative[lo], e1 = cumulative[hi];
    const double w0 = omega[lo], w1 = omega[hi];
    int j = lo;
    edges[0] = w0;
    for (unsigned b = 1; b < n; b++) {
      const double target = (double)b / n;
      double c_next;
      while ((c_next = 0.5 * (cumulative[j + 1] - e0) / (e1 - e0) +
                       0.5 * (omega[j + 1] - w0) / (w1 - w0)) < target && j + 1 < hi)
        j++;
      const double c_here = 0.5 * (cumulative[j] - e0) / (e1 - e0) + 0.5 * (omega[j] - w0) / (w1 - w0);
      const double f = c_next > c_here ? (target - c_here) / (c_next - c_here) : 0.0;
      edges[b] = omega[j] + f * (omega[j + 1] - omega[j]);
    }
    edges[n] = w1;
  }
  free(omega);
  free(cumulative);
  return rc;
}

/* Inverse CDF of the cos-2s distribution, tabulated: theta for probability q in [0, 1). */
typedef struct spread_table {
  double theta[SPREAD_GRID];
  double cdf[SPREAD_GRID];
} spread_table;

static void spread_table_build(spread_table *t, double s)
{
  const double step = 2.0 * SHIPSIM_PI / (SPREAD_GRID - 1);
  t->theta[0] = -SHIPSIM_PI;
  t->cdf[0] = 0.0;
  double previous = shipsim_wave_spreading(s, -SHIPSIM_PI);
  for (int i = 1; i < SPREAD_GRID; i++) {
    t->theta[i] = -SHIPSIM_PI + i * step;
    const double value = shipsim_wave_spreading(s, t->theta[i]);
    t->cdf[i] = t->cdf[i - 1] + 0.5 * (value + previous) * step;
    previous = value;
  }
  const double total = t->cdf[SPREAD_GRID - 1];
  for (int i = 0; i < SPREAD_GRID; i++)
    t->cdf[i] /= total;
}

static double spread_table_inverse(const spread_table *t, double q)
{
  int lo = 0, hi = SPREAD_GRID - 1;
  while (hi - lo > 1) {
    int mid = (lo + hi) / 2;
    if (t->cdf[mid] <= q)
      lo = mid;
    else
      hi = mid;
  }
  const double span = t->cdf[hi] - t->cdf[lo];
  const double f = span > 0.0 ? (q - t->cdf[lo]) / span : 0.5;
  return t->theta[lo] + f * (t->theta[hi] - t->theta[lo]);
}

/* Realise one system into out[0 .. sea->components - 1]. */
static int realise(const shipsim_sea_system_config *sea, double depth, shipsim_wave_component *out)
{
  shipsim_random random;
  shipsim_random_seed(&random, sea->seed);
  const double towards = shipsim_wrap_2pi(sea->direction_deg * SHIPSIM_DEG + SHIPSIM_PI);
  const unsigned n = sea->components;

  if (sea->spectrum == SHIPSIM_SPECTRUM_REGULAR) {
    out[0].amplitude = 0.5 * sea->hs;
    out[0].omega = 2.0 * SHIPSIM_PI / sea->tp;
    out[0].wavenumber = shipsim_wave_number(out[0].omega, depth);
    out[0].direction = towards;
    out[0].phase = 2.0 * SHIPSIM_PI * shipsim_random_uniform(&random);
    return SHIPSIM_OK;
  }

  double *edges = malloc((n + 1) * sizeof *edges);
  if (edges == NULL)
    return SHIPSIM_E_NOMEM;
  int rc = bin_edges(sea, n, edges);
  double energy = 0.0;
  for (unsigned i = 0; rc == SHIPSIM_OK && i < n; i++) {
    const double a = edges[i], width = edges[i + 1] - edges[i];
    out[i].omega = a + (0.1 + 0.8 * shipsim_random_uniform(&random)) * width;
    const double bin = simpson(sea, a, a + width);
    out[i].amplitude = sqrt(2.0 * bin);
    energy += bin;
    out[i].wavenumber = shipsim_wave_number(out[i].omega, depth);
  }
  free(edges);
  if (rc != SHIPSIM_OK)
    return rc;
  if (!(energy > 0.0))
    return SHIPSIM_E_RANGE;
  const double scale = sqrt(sea->hs * sea->hs / 16.0 / energy);
  for (unsigned i = 0; i < n; i++) {
    out[i].amplitude *= scale;
    out[i].phase = 2.0 * SHIPSIM_PI * shipsim_random_uniform(&random);
    out[i].direction = towards;
  }
  if (sea->spreading_s > 0.0) {
    spread_table *table = malloc(sizeof *table);
    unsigned *order = malloc(n * sizeof *order);
    if (table == NULL || order == NULL) {
      free(table);
      free(order);
      return SHIPSIM_E_NOMEM;
    }
    spread_table_build(table, sea->spreading_s);
    for (unsigned i = 0; i < n; i++)
      order[i] = i;
    for (unsigned i = n - 1; i > 0; i--) { /* Fisher-Yates */
      unsigned j = shipsim_random_below(&random, i + 1);
      unsigned swap = order[i];
      order[i] = order[j];
      order[j] = swap;
    }
    for (unsigned i = 0; i < n; i++) {
      const double q = (order[i] + shipsim_random_uniform(&random)) / n;
      out[i].direction = shipsim_wrap_2pi(towards + spread_table_inverse(table, q));
    }
    free(order);
    free(table);
  }
  return SHIPSIM_OK;
}

shipsim_wave_field *shipsim_wave_field_create(const shipsim_sea_system_config *systems,
                                              unsigned count, double depth, uint64_t seed,
                                              shipsim_diagnostic *diag)
{
  if (count > SHIPSIM_MAX_SEA_SYSTEMS) {
    shipsim_diagnostic_set(diag, "sea", "%u sea systems, at most %d are supported", count,
                           SHIPSIM_MAX_SEA_SYSTEMS);
    return NULL;
  }
  shipsim_wave_field *f = calloc(1, sizeof *f);
  if (f == NULL)
    goto nomem;
  unsigned total = 0;
  for (unsigned i = 0; i < count; i++) {
    shipsim_diagnostic local;
    shipsim_diagnostic_clear(&local);
    if (shipsim_sea_system_check(&systems[i], depth, &local) != SHIPSIM_OK) {
      shipsim_diagnostic_set(diag, NULL, "%s", local.message);
      if (diag != NULL)
        snprintf(diag->field, sizeof diag->field, "sea[%u].%.100s", i, local.field);
      goto fail;
    }
    f->systems[i] = with_defaults(&systems[i], i, seed);
    if (f->systems[i].spectrum != SHIPSIM_SPECTRUM_NONE)
      total += f->systems[i].components;
  }
  f->system_count = count;
  if (total > 0) {
    f->components = calloc(total, sizeof *f->components);
    if (f->components == NULL)
      goto nomem;
  }
  for (unsigned i = 0; i < count; i++) {
    if (f->systems[i].spectrum == SHIPSIM_SPECTRUM_NONE)
      continue;
    int rc = realise(&f->systems[i], depth, f->components + f->count);
    if (rc == SHIPSIM_E_NOMEM)
      goto nomem;
    if (rc != SHIPSIM_OK) {
      shipsim_diagnostic_set(diag, NULL, "the spectrum has no energy for these values");
      if (diag != NULL)
        snprintf(diag->field, sizeof diag->field, "sea[%u].spectrum", i);
      goto fail;
    }
    f->count += f->systems[i].components;
  }
  return f;

nomem:
  shipsim_diagnostic_set(diag, "sea", "out of memory realising the wave field");
fail:
  shipsim_wave_field_destroy(&f);
  return NULL;
}

void shipsim_wave_field_destroy(shipsim_wave_field **field)
{
  if (field == NULL || *field == NULL)
    return;
  free((*field)->components);
  free(*field);
  *field = NULL;
}

unsigned shipsim_wave_field_count(const shipsim_wave_field *field)
{
  return field->count;
}

const shipsim_wave_component *shipsim_wave_field_components(const shipsim_wave_field *field)
{
  return field->components;
}

unsigned shipsim_wave_field_system_count(const shipsim_wave_field *field)
{
  return field->system_count;
}

const shipsim_sea_system_config *shipsim_wave_field_systems(const shipsim_wave_field *field)
{
  return field->systems;
}

double shipsim_wave_field_elevation(const shipsim_wave_field *field, double north, double east,
                                    double t)
{
  double zeta = 0.0;
  for (unsigned i = 0; i < field->count; i++) {
    const shipsim_wave_component *c = &field->components[i];
    zeta += c->amplitude * cos(c->omega * t -
                               c->wavenumber * (north * cos(c->direction) + east * sin(c->direction)) +
                               c->phase);
  }
  return zeta;
}
