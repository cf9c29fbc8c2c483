/*
 * test_environment.c — the environment object (shipsim/environment.h):
 *   - wind and current changes ramp linearly as vectors; sea and gust changes ramp in energy
 *     (sum a^2/2 moves linearly), a change of Hs alone keeps the components, a new sea
 *     fades the old one out and is settled when the ramp ends;
 *   - a refused change (a sea that breaks, a new water depth) changes nothing;
 *   - gusts have the variance of their spectrum within the band, and the same seed gives
 *     the same gusts; the current's slow variation has the standard deviation asked for;
 *   - one check with one set of words for every environment value.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/environment.h"
#include "shipsim/scalar_math.h"
#include "shipsim/wind.h"
#include "test_assert.h"

static shipsim_environment *make(const shipsim_environment_config *c, uint64_t seed)
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_environment *e = shipsim_environment_create(c, seed, &diag);
  if (e == NULL)
    fail_msg("environment refused: %s: %s", diag.field, diag.message);
  return e;
}

static shipsim_sea_system_config jonswap(double hs, double tp, double from_deg)
{
  shipsim_sea_system_config s;
  memset(&s, 0, sizeof s);
  s.spectrum = SHIPSIM_SPECTRUM_JONSWAP;
  s.hs = hs;
  s.tp = tp;
  s.direction_deg = from_deg;
  return s;
}

static double energy(const shipsim_environment *e, double t)
{
  const unsigned n = shipsim_environment_wave_count(e);
  double *a = malloc((n > 0 ? n : 1) * sizeof *a);
  assert_non_null(a);
  shipsim_environment_wave_amplitudes(e, t, a);
  double m0 = 0.0;
  for (unsigned i = 0; i < n; i++)
    m0 += 0.5 * a[i] * a[i];
  free(a);
  return m0;
}

static void test_wind_and_current_ramp_as_vectors(void **state)
{
  (void)state;
  shipsim_environment_config c = {.wind_speed = 10.0, .wind_direction_deg = 0.0,
                                  .current_speed = 1.0, .current_direction_deg = 350.0};
  shipsim_environment *e = make(&c, 1);
  shipsim_environment_config target = c;
  target.wind_speed = 20.0;
  target.wind_direction_deg = 90.0;
  target.current_direction_deg = 10.0;
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_environment_change(e, &target, 100.0, 60.0, &diag), SHIPSIM_OK);
  shipsim_environment_sample s;
  shipsim_environment_sample_at(e, 100.0, &s);
  assert_near(s.wind_speed, 10.0, 1e-12);
  shipsim_environment_sample_at(e, 130.0, &s);
  assert_near(s.wind_mean_speed, hypot(5.0, 10.0), 1e-9);     /* (10, 0) -> (0, 20) halfway */
  assert_near(s.wind_direction, atan2(10.0, 5.0), 1e-9);
  assert_near(s.ramp_remaining, 30.0, 1e-9);
  assert_near(s.current_direction, 0.0, 1e-9);    /* through north, not the long way round */
  assert_near(s.current_speed, cos(10.0 * SHIPSIM_DEG), 1e-9);
  shipsim_environment_sample_at(e, 200.0, &s);
  assert_near(s.wind_speed, 20.0, 1e-9);
  assert_near(s.wind_direction, 90.0 * SHIPSIM_DEG, 1e-9);
  assert_near(s.ramp_remaining, 0.0, 0.0);
  shipsim_environment_destroy(&e);
}

static void test_sea_changes_ramp_in_energy(void **state)
{
  (void)state;
  shipsim_environment_config c = {.sea_count = 1};
  c.sea[0] = jonswap(2.0, 8.0, 270.0);
  shipsim_environment *e = make(&c, 5);
  const unsigned n = shipsim_environment_wave_count(e);
  const uint64_t revision = shipsim_environment_revision(e);
  assert_int_equal(n, SHIPSIM_DEFAULT_WAVE_COMPONENTS);
  assert_near(4.0 * sqrt(energy(e, 0.0)), 2.0, 1e-9);

  /* Hs alone: the same components, their amplitudes ramp. */
  shipsim_environment_config higher = c;
  higher.sea[0].hs = 4.0;
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_environment_change(e, &higher, 100.0, 100.0, &diag), SHIPSIM_OK);
  assert_int_equal(shipsim_environment_wave_count(e), n);
  assert_true(shipsim_environment_revision(e) != revision);
  assert_near(energy(e, 150.0), 0.5 * (4.0 / 16.0) + 0.5 * (16.0 / 16.0), 1e-9);
  assert_near(energy(e, 100.0), 0.25, 1e-9);
  assert_near(energy(e, 250.0), 1.0, 1e-9);

  /* A new sea from elsewhere: old and new together during the ramp, then the old is gone. */
  shipsim_environment_config swell = higher;
  swell.sea[0] = jonswap(3.0, 13.0, 180.0);
  assert_int_equal(shipsim_environment_change(e, &swell, 300.0, 50.0, &diag), SHIPSIM_OK);
  assert_int_equal(shipsim_environment_wave_count(e), 2 * n);
  assert_near(energy(e, 325.0), 0.5 * 1.0 + 0.5 * 9.0 / 16.0, 1e-9);
  const uint64_t during = shipsim_environment_revision(e);
  shipsim_environment_settle(e, 340.0);          /* ramp not over: nothing happens */
  assert_int_equal(shipsim_environment_wave_count(e), 2 * n);
  shipsim_environment_settle(e, 350.0);
  assert_int_equal(shipsim_environment_wave_count(e), n);
  assert_true(shipsim_environment_revision(e) != during);
  assert_near(4.0 * sqrt(energy(e, 400.0)), 3.0, 1e-9);
  /* The elevation follows the amplitudes: calm again at once. */
  shipsim_environment_config calm = swell;
  calm.sea_count = 0;
  assert_int_equal(shipsim_environment_change(e, &calm, 500.0, 0.0, &diag), SHIPSIM_OK);
  assert_int_equal(shipsim_environment_wave_count(e), 0);
  assert_near(shipsim_environment_wave_elevation(e, 0.0, 0.0, 501.0), 0.0, 0.0);
  shipsim_environment_destroy(&e);
}

static void test_refused_change_changes_nothing(void **state)
{
  (void)state;
  shipsim_environment_config c = {.wind_speed = 8.0, .water_depth = 50.0, .sea_count = 1};
  c.sea[0] = jonswap(2.0, 8.0, 0.0);
  shipsim_environment *e = make(&c, 9);
  const uint64_t revision = shipsim_environment_revision(e);
  const double before = shipsim_environment_wave_elevation(e, 10.0, 10.0, 42.0);
  shipsim_diagnostic diag;
  shipsim_environment_config steep = c;
  steep.sea[0] = jonswap(9.0, 6.0, 0.0);
  assert_int_equal(shipsim_environment_change(e, &steep, 10.0, 30.0, &diag), SHIPSIM_E_RANGE);
  assert_string_equal(diag.field, "sea[0].hs");
  shipsim_environment_config deeper = c;
  deeper.water_depth = 80.0;
  assert_int_equal(shipsim_environment_change(e, &deeper, 10.0, 30.0, &diag), SHIPSIM_E_RANGE);
  assert_string_equal(diag.field, "water_depth");
  assert_non_null(strstr(diag.message, "scenario value"));
  assert_int_equal(shipsim_environment_change(e, &c, 10.0, 4000.0, &diag), SHIPSIM_E_RANGE);
  assert_string_equal(diag.field, "ramp_time");
  assert_true(shipsim_environment_revision(e) == revision);
  assert_true(shipsim_environment_wave_elevation(e, 10.0, 10.0, 42.0) == before);
  shipsim_environment_sample s;
  shipsim_environment_sample_at(e, 20.0, &s);
  assert_near(s.wind_speed, 8.0, 0.0);
  assert_near(s.ramp_remaining, 0.0, 0.0);
  shipsim_environment_destroy(&e);
}

/* The gust variance the spectrum puts in the realised band [1/3600, 1] Hz. */
static double band_variance(shipsim_gust_spectrum kind, double u)
{
  const int n = 20000;
  const double lo = log(1.0 / 3600.0), hi = log(1.0);
  double sum = 0.0;
  for (int i = 0; i < n; i++) {
    const double f = exp(lo + (i + 0.5) * (hi - lo) / n);
    sum += shipsim_gust_spectrum_density(kind, u, f) * f * (hi - lo) / n;
  }
  return sum;
}

static void test_gusts(void **state)
{
  (void)state;
  static const shipsim_gust_spectrum kinds[] = {SHIPSIM_GUST_NORSOK, SHIPSIM_GUST_HARRIS,
                                                SHIPSIM_GUST_DAVENPORT};
  for (size_t k = 0; k < 3; k++) {
    shipsim_environment_config c = {.wind_speed = 15.0, .wind_direction_deg = 200.0,
                                    .gust_spectrum = kinds[k]};
    shipsim_environment *e = make(&c, 3), *same = make(&c, 3), *other = make(&c, 4);
    double sum = 0.0, sum2 = 0.0;
    const int n = 6 * 3600;
    bool differs = false;
    for (int i = 0; i < n; i++) {
      shipsim_environment_sample s, s2, s3;
      shipsim_environment_sample_at(e, (double)i, &s);
      shipsim_environment_sample_at(same, (double)i, &s2);
      shipsim_environment_sample_at(other, (double)i, &s3);
      assert_true(s.wind_speed == s2.wind_speed);
      differs = differs || s.wind_speed != s3.wind_speed;
      assert_near(s.wind_direction, 200.0 * SHIPSIM_DEG, 1e-12);   /* gusts are along the mean */
      assert_near(s.wind_mean_speed, 15.0, 1e-12);
      sum += s.wind_speed;
      sum2 += s.wind_speed * s.wind_speed;
    }
    const double mean = sum / n, sigma = sqrt(sum2 / n - mean * mean);
    const double expected = sqrt(band_variance(kinds[k], 15.0));
    print_message("      gust spectrum %d: mean %.3f m/s, sigma %.3f m/s (spectrum %.3f)\n",
                  (int)kinds[k], mean, sigma, expected);
    assert_true(differs);
    assert_near(mean, 15.0, 0.04 * 15.0);
    assert_near(sigma, expected, 0.12 * expected);
    shipsim_environment_destroy(&e);
    shipsim_environment_destroy(&same);
    shipsim_environment_destroy(&other);
  }
  shipsim_environment_config steady = {.wind_speed = 15.0};
  shipsim_environment *e = make(&steady, 3);
  shipsim_environment_sample s;
  shipsim_environment_sample_at(e, 1234.5, &s);
  assert_near(s.wind_speed, 15.0, 0.0);
  assert_near(s.wind_gust, 0.0, 0.0);
  shipsim_environment_destroy(&e);
}

static void test_current_varies_slowly(void **state)
{
  (void)state;
  shipsim_environment_config c = {.current_speed = 1.0, .current_direction_deg = 45.0,
                                  .current_speed_variation = 0.2,
                                  .current_direction_variation_deg = 10.0,
                                  .current_variation_time = 600.0};
  shipsim_environment *e = make(&c, 21);
  const int n = 48 * 360;   /* 48 h every 10 s */
  double speed = 0.0, speed2 = 0.0, direction = 0.0, direction2 = 0.0, step = 0.0;
  shipsim_environment_sample previous;
  shipsim_environment_sample_at(e, 0.0, &previous);
  for (int i = 0; i < n; i++) {
    shipsim_environment_sample s;
    shipsim_environment_sample_at(e, 10.0 * i, &s);
    speed += s.current_speed;
    speed2 += s.current_speed * s.current_speed;
    const double d = remainder(s.current_direction - 45.0 * SHIPSIM_DEG, 2.0 * SHIPSIM_PI);
    direction += d;
    direction2 += d * d;
    step = fmax(step, fabs(s.current_speed - previous.current_speed));
    assert_near(hypot(s.current_north, s.current_east), s.current_speed, 1e-12);
    previous = s;
  }
  const double mean = speed / n, sigma = sqrt(speed2 / n - mean * mean);
  const double dmean = direction / n, dsigma = sqrt(direction2 / n - dmean * dmean);
  print_message("      current speed %.3f +- %.3f m/s, direction %+.2f +- %.2f deg, largest "
                "change in 10 s %.4f m/s\n", mean, sigma, dmean / SHIPSIM_DEG, dsigma / SHIPSIM_DEG,
                step);
  assert_near(mean, 1.0, 0.05);
  assert_near(sigma, 0.2, 0.15 * 0.2);
  assert_near(dsigma, 10.0 * SHIPSIM_DEG, 0.15 * 10.0 * SHIPSIM_DEG);
  assert_true(step < 0.05);   /* slowly variable: no jumps */
  shipsim_environment_destroy(&e);
}

static void expect_field(shipsim_environment_config c, const char *field, const char *words)
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  assert_int_equal(shipsim_environment_config_check(&c, &diag), SHIPSIM_E_RANGE);
  if (strcmp(diag.field, field) != 0 || strstr(diag.message, words) == NULL)
    fail_msg("refused as '%s': '%s'; expected '%s' saying '%s'", diag.field, diag.message,
             field, words);
  assert_null(shipsim_environment_create(&c, 1, &diag));
}

static void test_check(void **state)
{
  (void)state;
  expect_field((shipsim_environment_config){.wind_speed = 80.0}, "wind_speed",
               "between 0 and 70 m/s, got 80");
  expect_field((shipsim_environment_config){.gust_spectrum = (shipsim_gust_spectrum)7},
               "gust_spectrum", "unknown");
  expect_field((shipsim_environment_config){.gust_components = 5}, "gust_components",
               "from 10 to 1000");
  expect_field((shipsim_environment_config){.current_speed = -1.0}, "current_speed",
               "between 0 and 5");
  expect_field((shipsim_environment_config){.current_variation_time = 10.0},
               "current_variation_time", "from 60 to 86400 s");
  expect_field((shipsim_environment_config){.current_direction_variation_deg = 120.0},
               "current_direction_variation_deg", "between 0 and 90");
  expect_field((shipsim_environment_config){.water_depth = -3.0}, "water_depth",
               "0 (deep water)");
  expect_field((shipsim_environment_config){.water_depth = 20000.0}, "water_depth",
               "at most 11000 m");
  expect_field((shipsim_environment_config){.sea_count = 5}, "sea", "at most 4");
  shipsim_environment_config shallow = {.water_depth = 6.0, .sea_count = 2};
  shallow.sea[0] = jonswap(1.0, 6.0, 0.0);
  shallow.sea[1] = jonswap(3.0, 9.0, 0.0);
  expect_field(shallow, "sea[1].hs", "breaks in 6 m");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_wind_and_current_ramp_as_vectors),
    cmocka_unit_test(test_sea_changes_ramp_in_energy),
    cmocka_unit_test(test_refused_change_changes_nothing),
    cmocka_unit_test(test_gusts),
    cmocka_unit_test(test_current_varies_slowly),
    cmocka_unit_test(test_check),
  };
  return cmocka_run_group_tests_name("environment", tests, NULL, NULL);
}
