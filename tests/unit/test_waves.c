/*
 * test_waves.c — the sea as the core realises it (shipsim/waves.h), checked against what
 * it must be:
 *   - a 3-hour record at a point returns its requested Hs (4 sqrt(m0)) and Tp within 3 %
 *     for every spectrum (PM, ITTC, JONSWAP, Torsethaugen), long- and short-crested, and a
 *     wind sea plus swell together carries both energies;
 *   - the cos-2s spreading function integrates to one, and the realised directions have the
 *     mean direction cosine s / (s + 1) that it implies;
 *   - the component layout does not repeat: the autocorrelation stays low from 10 minutes
 *     to 6 hours, where the same amplitudes at equal spacing repeat after 2 pi / d_omega;
 *   - same seed, same sea (bit for bit); different seed, a different sea;
 *   - dispersion (deep and finite depth) and the Doppler shift of the encounter frequency;
 *   - seas that linear theory cannot serve (breaking, too steep, depth-limited) are refused.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/scalar_math.h"
#include "shipsim/waves.h"
#include "spectral_analysis.h"
#include "test_assert.h"

#define G 9.81

static shipsim_sea_system_config sea(shipsim_wave_spectrum spectrum, double hs, double tp)
{
  shipsim_sea_system_config s;
  memset(&s, 0, sizeof s);
  s.spectrum = spectrum;
  s.hs = hs;
  s.tp = tp;
  return s;
}

static shipsim_wave_field *make(const shipsim_sea_system_config *systems, unsigned count,
                                double depth, uint64_t seed)
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_wave_field *f = shipsim_wave_field_create(systems, count, depth, seed, &diag);
  if (f == NULL)
    fail_msg("field refused: %s: %s", diag.field, diag.message);
  return f;
}

/* A 3-hour record at (north, east), sampled every 0.25 s: Hs = 4 sigma and Tp measured. */
static void measure(const shipsim_wave_field *f, double north, double east, double *hs,
                    double *tp)
{
  const double dt = 0.25;
  const size_t n = (size_t)(3 * 3600 / dt);
  double *x = malloc(n * sizeof *x);
  assert_non_null(x);
  for (size_t i = 0; i < n; i++)
    x[i] = shipsim_wave_field_elevation(f, north, east, (double)i * dt);
  shipsim_record_stats stats;
  shipsim_record_analyse(x, n, dt, 8192, &stats);
  free(x);
  *hs = 4.0 * stats.sigma;
  *tp = stats.peak_period;
}

static void expect_hs_tp(shipsim_sea_system_config s, double expected_tp)
{
  shipsim_wave_field *f = make(&s, 1, 0.0, 11);
  double hs, tp;
  measure(f, 120.0, -40.0, &hs, &tp);
  print_message("      spectrum %d Hs %.2f Tp %.2f: measured Hs %.4f m, Tp %.4f s\n", (int)s.spectrum,
                s.hs, expected_tp, hs, tp);
  assert_near(hs, s.hs, 0.03 * s.hs);
  assert_near(tp, expected_tp, 0.03 * expected_tp);
  shipsim_wave_field_destroy(&f);
}

static void test_record_pierson_moskowitz(void **state)
{
  (void)state;
  expect_hs_tp(sea(SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ, 2.0, 5.0), 5.0);  /* the tug's case */
  /* Fully developed: Tp = 15.66 sqrt(Hs / g). */
  expect_hs_tp(sea(SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ, 2.0, 0.0), 15.66 * sqrt(2.0 / G));
}

static void test_record_ittc(void **state)
{
  (void)state;
  expect_hs_tp(sea(SHIPSIM_SPECTRUM_ITTC, 3.0, 8.0), 8.0);
}

static void test_record_jonswap(void **state)
{
  (void)state;
  expect_hs_tp(sea(SHIPSIM_SPECTRUM_JONSWAP, 4.0, 10.0), 10.0);
  shipsim_sea_system_config peaked = sea(SHIPSIM_SPECTRUM_JONSWAP, 4.0, 10.0);
  peaked.gamma = 6.0;
  expect_hs_tp(peaked, 10.0);
  /* Short-crested: the point record keeps its Hs and Tp. */
  shipsim_sea_system_config spread = sea(SHIPSIM_SPECTRUM_JONSWAP, 6.0, 11.0);
  spread.spreading_s = 10.0;
  spread.direction_deg = 225.0;
  expect_hs_tp(spread, 11.0);
}

static void test_record_torsethaugen(void **state)
{
  (void)state;
  expect_hs_tp(sea(SHIPSIM_SPECTRUM_TORSETHAUGEN, 4.0, 10.0), 10.0);   /* wind sea dominates */
  expect_hs_tp(sea(SHIPSIM_SPECTRUM_TORSETHAUGEN, 3.0, 15.0), 15.0);   /* swell dominates */
}

static void test_regular_wave(void **state)
{
  (void)state;
  shipsim_sea_system_config s = sea(SHIPSIM_SPECTRUM_REGULAR, 2.0, 4.5);
  shipsim_wave_field *f = make(&s, 1, 0.0, 3);
  assert_int_equal(shipsim_wave_field_count(f), 1);
  const shipsim_wave_component *c = shipsim_wave_field_components(f);
  assert_near(c->amplitude, 1.0, 1e-15);
  assert_near(c->omega, 2.0 * SHIPSIM_PI / 4.5, 1e-15);
  assert_near(c->wavenumber, c->omega * c->omega / G, 1e-15);
  assert_near(c->direction, SHIPSIM_PI, 1e-15);   /* from north: travelling south */
  double hs, tp;
  measure(f, 0.0, 0.0, &hs, &tp);
  assert_near(hs / 4.0 * 2.0 * sqrt(2.0), 2.0, 0.01);   /* H = 2 sqrt(2) sigma */
  assert_near(tp, 4.5, 0.03 * 4.5);
  shipsim_wave_field_destroy(&f);
}

static void test_wind_sea_and_swell(void **state)
{
  (void)state;
  shipsim_sea_system_config both[2] = {sea(SHIPSIM_SPECTRUM_JONSWAP, 3.0, 7.0),
                                       sea(SHIPSIM_SPECTRUM_JONSWAP, 2.0, 14.0)};
  both[0].direction_deg = 270.0;
  both[1].direction_deg = 200.0;
  both[1].gamma = 5.0;
  shipsim_wave_field *f = make(both, 2, 0.0, 5);
  assert_int_equal(shipsim_wave_field_count(f), 2 * SHIPSIM_DEFAULT_WAVE_COMPONENTS);
  assert_int_equal(shipsim_wave_field_system_count(f), 2);
  const shipsim_sea_system_config *realised = shipsim_wave_field_systems(f);
  assert_true(realised[0].seed != 0 && realised[1].seed != 0 && realised[0].seed != realised[1].seed);
  double hs, tp;
  measure(f, 0.0, 0.0, &hs, &tp);
  assert_near(hs, sqrt(3.0 * 3.0 + 2.0 * 2.0), 0.03 * sqrt(13.0));   /* energies add */
  /* The swell carries the energy of its own system: its components sum to Hs 2 m. */
  const shipsim_wave_component *c = shipsim_wave_field_components(f);
  double m0 = 0.0;
  for (unsigned i = SHIPSIM_DEFAULT_WAVE_COMPONENTS; i < 2 * SHIPSIM_DEFAULT_WAVE_COMPONENTS; i++) {
    m0 += 0.5 * c[i].amplitude * c[i].amplitude;
    assert_near(c[i].direction, 20.0 * SHIPSIM_DEG, 1e-12);
  }
  assert_near(4.0 * sqrt(m0), 2.0, 1e-9);
  shipsim_wave_field_destroy(&f);
}

static void test_spreading_integrates_to_one(void **state)
{
  (void)state;
  static const double exponents[] = {0.5, 1.0, 2.0, 5.0, 10.0, 25.0, 100.0};
  for (size_t e = 0; e < sizeof exponents / sizeof exponents[0]; e++) {
    const double s = exponents[e];
    const int n = 20000;
    double sum = 0.0, first = 0.0;
    for (int i = 0; i < n; i++) {
      const double theta = -SHIPSIM_PI + (i + 0.5) * 2.0 * SHIPSIM_PI / n;
      const double d = shipsim_wave_spreading(s, theta);
      sum += d * 2.0 * SHIPSIM_PI / n;
      first += d * cos(theta) * 2.0 * SHIPSIM_PI / n;
    }
    assert_near(sum, 1.0, 1e-7);
    assert_near(first, s / (s + 1.0), 1e-7);   /* E[cos theta] of cos-2s */
    assert_near(shipsim_wave_spreading(s, 0.3), shipsim_wave_spreading(s, -0.3), 1e-15);
    assert_near(shipsim_wave_spreading(s, 0.3 + 2.0 * SHIPSIM_PI), shipsim_wave_spreading(s, 0.3),
                1e-12);
  }
}

static void test_realised_directions_follow_spreading(void **state)
{
  (void)state;
  shipsim_sea_system_config s = sea(SHIPSIM_SPECTRUM_JONSWAP, 3.0, 9.0);
  s.spreading_s = 4.0;
  s.direction_deg = 300.0;
  s.components = 1000;
  shipsim_wave_field *f = make(&s, 1, 0.0, 17);
  const shipsim_wave_component *c = shipsim_wave_field_components(f);
  const double mean = (300.0 - 180.0) * SHIPSIM_DEG;   /* travelling towards */
  double first = 0.0, sine = 0.0;
  for (unsigned i = 0; i < 1000; i++) {
    first += cos(c[i].direction - mean) / 1000.0;
    sine += sin(c[i].direction - mean) / 1000.0;
  }
  assert_near(first, 4.0 / 5.0, 0.01);
  assert_near(sine, 0.0, 0.02);
  shipsim_wave_field_destroy(&f);
}

/* |R(tau)| / R(0) of the analytic signal of a set of components: |sum a^2 e^{i omega tau}| /
 * sum a^2 — the correlation of the wave groups, which is 1 when the record repeats up to a
 * shift of the carrier phase. */
static double autocorrelation(const shipsim_wave_component *c, unsigned n, const double *omega,
                              double tau)
{
  double re = 0.0, im = 0.0, r0 = 0.0;
  for (unsigned i = 0; i < n; i++) {
    const double power = c[i].amplitude * c[i].amplitude;
    re += power * cos(omega[i] * tau);
    im += power * sin(omega[i] * tau);
    r0 += power;
  }
  return hypot(re, im) / r0;
}

static void test_layout_does_not_repeat(void **state)
{
  (void)state;
  shipsim_sea_system_config s = sea(SHIPSIM_SPECTRUM_JONSWAP, 4.0, 10.0);
  shipsim_wave_field *f = make(&s, 1, 0.0, 23);
  const unsigned n = shipsim_wave_field_count(f);
  const shipsim_wave_component *c = shipsim_wave_field_components(f);
  double *omega = malloc(n * sizeof *omega), *equal = malloc(n * sizeof *equal);
  assert_non_null(omega);
  assert_non_null(equal);
  for (unsigned i = 0; i < n; i++)
    omega[i] = c[i].omega;
  double worst = 0.0;
  for (double tau = 600.0; tau <= 6.0 * 3600.0; tau += 0.5)
    worst = fmax(worst, fabs(autocorrelation(c, n, omega, tau)));
  print_message("      largest |R(tau)/R(0)| from 10 min to 6 h: %.3f\n", worst);
  assert_true(worst < 0.45);
  /* The same amplitudes at equal spacing repeat: R = 1 at 2 pi / d_omega. */
  const double d_omega = (omega[n - 1] - omega[0]) / (n - 1);
  for (unsigned i = 0; i < n; i++)
    equal[i] = omega[0] + i * d_omega;
  assert_true(autocorrelation(c, n, equal, 2.0 * SHIPSIM_PI / d_omega) > 0.99);
  free(omega);
  free(equal);
  shipsim_wave_field_destroy(&f);
}

static void test_same_seed_same_sea(void **state)
{
  (void)state;
  shipsim_sea_system_config s = sea(SHIPSIM_SPECTRUM_JONSWAP, 3.0, 8.0);
  s.spreading_s = 6.0;
  shipsim_wave_field *a = make(&s, 1, 0.0, 99), *b = make(&s, 1, 0.0, 99);
  shipsim_wave_field *other = make(&s, 1, 0.0, 100);
  const unsigned n = shipsim_wave_field_count(a);
  assert_int_equal(n, shipsim_wave_field_count(b));
  assert_memory_equal(shipsim_wave_field_components(a), shipsim_wave_field_components(b),
                      n * sizeof(shipsim_wave_component));
  /* Different seed: the elevations are (nearly) uncorrelated. */
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (int i = 0; i < 8000; i++) {
    const double t = 0.5 * i;
    const double za = shipsim_wave_field_elevation(a, 10.0, 20.0, t);
    const double zb = shipsim_wave_field_elevation(other, 10.0, 20.0, t);
    assert_true(za == shipsim_wave_field_elevation(b, 10.0, 20.0, t));
    ab += za * zb;
    aa += za * za;
    bb += zb * zb;
  }
  assert_true(fabs(ab / sqrt(aa * bb)) < 0.2);
  /* An explicit seed is used as given, and kept in the realised settings. */
  s.seed = 12345;
  shipsim_wave_field *explicit_seed = make(&s, 1, 0.0, 99);
  assert_true(shipsim_wave_field_systems(explicit_seed)[0].seed == 12345);
  assert_true(shipsim_wave_field_systems(a)[0].seed != 0);
  shipsim_wave_field_destroy(&a);
  shipsim_wave_field_destroy(&b);
  shipsim_wave_field_destroy(&other);
  shipsim_wave_field_destroy(&explicit_seed);
}

static void test_dispersion(void **state)
{
  (void)state;
  const double omega = 2.0 * SHIPSIM_PI / 8.0;
  assert_near(shipsim_wave_number(omega, 0.0), omega * omega / G, 1e-15);
  static const double depths[] = {2.0, 10.0, 30.0, 100.0};
  for (size_t i = 0; i < 4; i++) {
    const double h = depths[i], k = shipsim_wave_number(omega, h);
    assert_near(G * k * tanh(k * h), omega * omega, 1e-12);
    assert_true(k >= omega * omega / G);   /* shorter in shallow water */
  }
  /* Shallow-water limit: c = sqrt(g h). */
  const double slow = 2.0 * SHIPSIM_PI / 60.0, k = shipsim_wave_number(slow, 1.0);
  assert_near(slow / k, sqrt(G * 1.0), 0.01 * sqrt(G));
}

static void test_encounter_doppler(void **state)
{
  (void)state;
  const double omega = 2.0 * SHIPSIM_PI / 6.0, k = omega * omega / G, u = 5.0;
  /* Ship heading north at 5 m/s. Head seas travel south, following seas north. */
  const double head = shipsim_encounter_frequency(omega, k, u, 0.0, SHIPSIM_PI);
  const double following = shipsim_encounter_frequency(omega, k, u, 0.0, 0.0);
  const double beam = shipsim_encounter_frequency(omega, k, u, 0.0, 0.5 * SHIPSIM_PI);
  assert_near(head, omega + omega * omega * u / G, 1e-12);
  assert_near(following, omega - omega * omega * u / G, 1e-12);
  assert_near(beam, omega, 1e-12);
  assert_true(head > omega && following < omega);
  /* At 45 deg off the bow: omega + k U cos(45 deg). */
  assert_near(shipsim_encounter_frequency(omega, k, u, 0.0, SHIPSIM_PI + 0.25 * SHIPSIM_PI),
              omega + k * u * cos(0.25 * SHIPSIM_PI), 1e-12);
}

static void expect_refused(shipsim_sea_system_config s, double depth, const char *field,
                           const char *words)
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  assert_int_equal(shipsim_sea_system_check(&s, depth, &diag), SHIPSIM_E_RANGE);
  if (strcmp(diag.field, field) != 0 || strstr(diag.message, words) == NULL)
    fail_msg("refused as '%s': '%s'; expected field '%s' saying '%s'", diag.field,
             diag.message, field, words);
  assert_null(shipsim_wave_field_create(&s, 1, depth, 1, &diag));
}

static void test_refusals(void **state)
{
  (void)state;
  shipsim_diagnostic diag;
  expect_refused(sea(SHIPSIM_SPECTRUM_REGULAR, 6.0, 4.5), 0.0, "hs", "Miche limit");
  expect_refused(sea(SHIPSIM_SPECTRUM_JONSWAP, 8.0, 7.0), 0.0, "hs", "steeper");
  expect_refused(sea(SHIPSIM_SPECTRUM_JONSWAP, 4.0, 10.0), 8.0, "hs", "breaks in 8 m");
  expect_refused(sea(SHIPSIM_SPECTRUM_REGULAR, 2.0, 12.0), 2.4, "hs", "depth-limited");
  expect_refused(sea(SHIPSIM_SPECTRUM_JONSWAP, -1.0, 10.0), 0.0, "hs", "must be > 0");
  expect_refused(sea(SHIPSIM_SPECTRUM_ITTC, 2.0, 0.0), 0.0, "tp", "from 2 to 30 s");
  shipsim_sea_system_config s = sea(SHIPSIM_SPECTRUM_ITTC, 2.0, 6.0);
  s.gamma = 3.3;
  expect_refused(s, 0.0, "gamma", "jonswap spectrum only");
  s = sea(SHIPSIM_SPECTRUM_JONSWAP, 2.0, 6.0);
  s.gamma = 9.0;
  expect_refused(s, 0.0, "gamma", "from 1 to 7");
  s = sea(SHIPSIM_SPECTRUM_REGULAR, 1.0, 6.0);
  s.spreading_s = 4.0;
  expect_refused(s, 0.0, "spreading_s", "long-crested");
  s = sea(SHIPSIM_SPECTRUM_JONSWAP, 2.0, 6.0);
  s.components = 3;
  expect_refused(s, 0.0, "components", "from 8 to 1000");
  s = sea(SHIPSIM_SPECTRUM_JONSWAP, 2.0, 6.0);
  s.direction_deg = NAN;
  expect_refused(s, 0.0, "direction_deg", "finite");
  /* The field names the system at fault. */
  shipsim_sea_system_config two[2] = {sea(SHIPSIM_SPECTRUM_JONSWAP, 2.0, 8.0),
                                      sea(SHIPSIM_SPECTRUM_REGULAR, 9.0, 4.0)};
  assert_null(shipsim_wave_field_create(two, 2, 0.0, 1, &diag));
  assert_string_equal(diag.field, "sea[1].hs");
  /* Deep enough water serves the same sea. */
  assert_int_equal(shipsim_sea_system_check(&two[0], 40.0, &diag), SHIPSIM_OK);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_record_pierson_moskowitz),
    cmocka_unit_test(test_record_ittc),
    cmocka_unit_test(test_record_jonswap),
    cmocka_unit_test(test_record_torsethaugen),
    cmocka_unit_test(test_regular_wave),
    cmocka_unit_test(test_wind_sea_and_swell),
    cmocka_unit_test(test_spreading_integrates_to_one),
    cmocka_unit_test(test_realised_directions_follow_spreading),
    cmocka_unit_test(test_layout_does_not_repeat),
    cmocka_unit_test(test_same_seed_same_sea),
    cmocka_unit_test(test_dispersion),
    cmocka_unit_test(test_encounter_doppler),
    cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests_name("waves", tests, NULL, NULL);
}
