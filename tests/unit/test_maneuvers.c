/*
 * test_maneuvers.c — the shipped vessels through the code paths of shipsim-validate
 * (library shipsim_validate), on the core alone:
 *   - straight running at the shaft speed the equilibrium search finds: du/dt ~ 0,
 *   - port/starboard mirror symmetry of the symmetric vessels (turning, zigzag),
 *   - the steering gear (and the pods' azimuth gear) never exceed their rate or angle,
 *   - a crash stop and a crash start take the shaft through all four quadrants without a
 *     jump in thrust,
 *   - every shipped vessel meets, or fails, the IMO MSC.137(76) criteria as
 *     docs/validation.md says: the table below is the doc's table.
 * Vessel files come from $SHIPSIM_CONFIG_DIR/vessels (set by ctest). No wall clock.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "test_assert.h"
#include "validate.h"
#include "shipsim/scalar_math.h"

static void run(validate_manoeuvre manoeuvre, const validate_options *o, validate_result *r)
{
  validate_error error = {0};
  validate_result_init(r);
  if (manoeuvre(o, r, &error) != 0)
    fail_msg("%s: %s", o->vessel, error.message);
}

static validate_options options(const char *vessel)
{
  validate_options o;
  validate_options_init(&o);
  o.vessel = vessel;
  return o;
}

/* ---- equilibrium ----------------------------------------------------------------------- */

/* At the approach the equilibrium search has found the throttle that holds the asked
 * speed, and after the straight run the surge acceleration of the core's right-hand side
 * is below 1e-5 m/s^2 (1 mm/s gained or lost in 100 s). */
static void test_straight_running_equilibrium(void **state)
{
  (void)state;
  const struct { const char *vessel; double knots; } cases[] = {
      {"s175", 14.0}, {"kvlcc2", 15.5}, {"kvlcc2_l7", 2.29}, {"osv", 8.0},
      {"rescue_tug", 12.0}, {"heavy_lift", 10.0}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    validate_options o = options(cases[i].vessel);
    o.speed_kn = cases[i].knots;
    o.rudder_deg = 0.0;
    validate_result r;
    run(validate_initial_turning, &o, &r);
    print_message("      %-10s %5.2f kn: rpm %7.2f P/D %.3f du/dt %.2e m/s^2\n", cases[i].vessel,
                  cases[i].knots, r.rpm, r.pitch_ratio, r.approach_acceleration);
    assert_near(r.speed, cases[i].knots * 1852.0 / 3600.0, 1e-9);
    assert_near(r.approach_acceleration, 0.0, 1e-5);
    /* with the helm amidships the ship held its course and speed */
    const validate_sample *last = validate_last(&r);
    assert_near(validate_heading_change(&r, last), 0.0, 1e-6);
    assert_near(last->u, r.speed, 1e-3 * r.speed);
    validate_result_free(&r);
  }
}

/* ---- mirror symmetry ------------------------------------------------------------------- */

/* A symmetric ship turned to port draws the mirror image of its starboard turn. */
static void expect_mirror(const char *vessel, validate_manoeuvre manoeuvre, double rudder)
{
  validate_options o = options(vessel);
  o.rudder_deg = rudder;
  validate_result a, b;
  o.side = 1;
  run(manoeuvre, &o, &a);
  o.side = -1;
  run(manoeuvre, &o, &b);
  assert_int_equal(a.series.count, b.series.count);
  for (size_t i = 0; i < a.series.count; i++) {
    const validate_sample *x = &a.series.samples[i], *y = &b.series.samples[i];
    double along_x, across_x, along_y, across_y;
    validate_track(&a, x, &along_x, &across_x);
    validate_track(&b, y, &along_y, &across_y);
    assert_near(along_y, along_x, 1e-6 * a.length);
    assert_near(across_y, -across_x, 1e-6 * a.length);
    assert_near(validate_heading_change(&b, y), -validate_heading_change(&a, x), 1e-8);
    assert_near(y->helm, -x->helm, 1e-12);
  }
  const double pairs[4][2] = {{a.advance_L, b.advance_L},
                              {a.tactical_diameter_L, b.tactical_diameter_L},
                              {a.overshoot1_deg, b.overshoot1_deg},
                              {a.overshoot2_deg, b.overshoot2_deg}};
  for (int i = 0; i < 4; i++) {
    assert_true(isfinite(pairs[i][0]) == isfinite(pairs[i][1]));
    if (isfinite(pairs[i][0]))
      assert_near(pairs[i][1], pairs[i][0], 1e-6);
  }
  validate_result_free(&a);
  validate_result_free(&b);
}

static void test_mirror_symmetry(void **state)
{
  (void)state;
  expect_mirror("s175", validate_turning, 35.0);
  expect_mirror("s175", validate_zigzag, 10.0);
  expect_mirror("rescue_tug", validate_turning, 35.0);
  expect_mirror("heavy_lift", validate_zigzag, 20.0);
  expect_mirror("osv", validate_turning, 35.0);
}

/* ---- steering gear --------------------------------------------------------------------- */

/* Each tick the helm moves by at most rate x tick and never beyond the stop. */
static void expect_gear_limits(const char *vessel, double rate_override)
{
  validate_options o = options(vessel);
  o.rudder_deg = 35.0;
  o.heading_deg = 10.0;
  o.rudder_rate_dps = rate_override;
  validate_result r;
  run(validate_zigzag, &o, &r);
  const double rate = rate_override * SHIPSIM_DEG;
  bool reached_stop = false;
  for (size_t i = 1; i < r.series.count; i++) {
    const double step = r.series.samples[i].helm - r.series.samples[i - 1].helm;
    if (fabs(step) > rate * r.tick * (1.0 + 1e-9))
      fail_msg("%s: helm moved %g deg in one tick of %g s (rate %g deg/s)", vessel,
               step / SHIPSIM_DEG, r.tick, rate_override);
    if (fabs(r.series.samples[i].helm) > 35.0 * SHIPSIM_DEG * (1.0 + 1e-12))
      fail_msg("%s: helm at %g deg, beyond the 35 deg stop", vessel,
               r.series.samples[i].helm / SHIPSIM_DEG);
    reached_stop = reached_stop || fabs(r.series.samples[i].helm) > 35.0 * SHIPSIM_DEG - 1e-9;
  }
  assert_true(reached_stop); /* the test must have pushed the gear to its limits */
  validate_result_free(&r);
}

static void test_steering_gear_limits(void **state)
{
  (void)state;
  expect_gear_limits("s175", 2.32);        /* IMO rate, the S-175's own */
  expect_gear_limits("kvlcc2", 1.0);       /* a slower gear than the file's */
  expect_gear_limits("heavy_lift", 5.0);   /* pods: the azimuth gear */
}

/* ---- crash stop through the four quadrants ---------------------------------------------- */

/*
 * S-175 at full ahead: full astern until the ship makes 1.5 m/s astern, then full ahead
 * until it makes way ahead again. The shaft passes through every quadrant of (n, V_A):
 * ahead/ahead, astern/ahead (crash stop), astern/astern, ahead/astern (crash start). On
 * a 0.05 s tick the shaft turns at most 0.1 rpm a tick; the thrust then changes by a few
 * kN a tick. No tick may change it by more than 0.5 % of the largest thrust of the run: a
 * switch between characteristics would.
 */
static void test_crash_stop_four_quadrants(void **state)
{
  (void)state;
  validate_options o = options("s175");
  o.tick = 0.05;
  validate_result r;
  validate_result_init(&r);
  validate_error error = {0};
  validate_ship *ship = validate_begin(&o, "crash stop", &r, &error);
  if (ship == NULL)
    fail_msg("%s", error.message);
  assert_true(validate_ship_telegraph(ship, validate_ship_full_astern_step(ship)));
  bool quadrant[4] = {false, false, false, false};
  bool going_ahead_again = false;
  for (long i = 0; i < 200000; i++) {
    assert_int_equal(validate_ship_step(ship, &r, &error), 0);
    const validate_sample *x = validate_last(&r);
    const int q = x->rpm >= 0.0 ? (x->u >= 0.0 ? 0 : 3) : (x->u >= 0.0 ? 1 : 2);
    quadrant[q] = true;
    if (!going_ahead_again && x->u < -1.5) {
      assert_true(validate_ship_telegraph(ship, 4));
      going_ahead_again = true;
    }
    if (going_ahead_again && x->u > 0.5)
      break;
  }
  validate_ship_close(&ship);
  for (int q = 0; q < 4; q++)
    if (!quadrant[q])
      fail_msg("quadrant %d never visited", q + 1);
  double largest = 0.0, largest_step = 0.0;
  for (size_t i = 1; i < r.series.count; i++) {
    largest = fmax(largest, fabs(r.series.samples[i].thrust));
    largest_step = fmax(largest_step, fabs(r.series.samples[i].thrust -
                                           r.series.samples[i - 1].thrust));
  }
  print_message("      largest thrust %.0f kN, largest change in one tick %.2f kN\n",
                largest / 1000.0, largest_step / 1000.0);
  assert_true(largest_step < 0.005 * largest);
  validate_result_free(&r);
}

/* ---- the IMO table of docs/validation.md ----------------------------------------------- */

typedef struct expectation {
  const char *vessel;
  const char *manoeuvre;   /* turning, initial, zigzag10, zigzag20, stopping */
  int side;
  double first, second;    /* advance & tactical diameter / run / overshoots / track reach */
  int pass;                /* imo_pass as the doc says */
} expectation;

/* At each vessel's full-ahead telegraph step, default tick. Same numbers as the doc. */
static const expectation table[] = {
    {"s175", "turning", 1, 3.146, 3.870, 1},
    {"s175", "initial", 1, 1.651, NAN, 1},
    {"s175", "zigzag10", 1, 6.553, 8.183, 1},
    {"s175", "zigzag20", 1, 16.205, NAN, 1},
    {"s175", "stopping", 1, 7.336, NAN, 1},
    {"kvlcc2", "turning", 1, 3.053, 3.112, 1},
    {"kvlcc2", "turning", -1, 3.064, 3.106, 1},
    {"kvlcc2", "initial", 1, 1.748, NAN, 1},
    {"kvlcc2", "zigzag10", 1, 4.873, 13.509, 1},
    {"kvlcc2", "zigzag10", -1, 7.009, 8.710, 1},
    {"kvlcc2", "zigzag20", 1, 10.464, NAN, 1},
    {"kvlcc2", "stopping", 1, 8.162, NAN, 1},
    {"kvlcc2_l7", "turning", 1, 3.055, 3.122, 1},
    {"kvlcc2_l7", "zigzag10", 1, 4.785, 13.112, 1},
    {"kvlcc2_l7", "zigzag20", 1, 10.316, NAN, 1},
    {"kvlcc2_l7", "stopping", 1, 8.087, NAN, 1},
    {"osv", "turning", 1, 10.661, 14.372, 0},
    {"osv", "initial", 1, 4.642, NAN, 0},
    {"osv", "zigzag10", 1, 0.689, 0.821, 1},
    {"osv", "zigzag20", 1, 0.987, NAN, 1},
    {"osv", "stopping", 1, 1.394, NAN, 1},
    {"rescue_tug", "turning", 1, 3.015, 3.455, 1},
    {"rescue_tug", "initial", 1, 1.439, NAN, 1},
    {"rescue_tug", "zigzag10", 1, 5.096, 5.354, 1},
    {"rescue_tug", "zigzag20", 1, 14.287, NAN, 1},
    {"rescue_tug", "stopping", 1, 2.548, NAN, 1},
    {"heavy_lift", "turning", 1, 3.897, 3.357, 1},
    {"heavy_lift", "initial", 1, 2.399, NAN, 1},
    {"heavy_lift", "zigzag10", 1, 16.132, 48.975, 0},
    {"heavy_lift", "zigzag20", 1, 20.761, NAN, 1},
    {"heavy_lift", "stopping", 1, 4.848, NAN, 1},
};

/* Within 0.5 % (0.01 absolute near zero): the runs are deterministic; the margin covers
 * other compilers and the sanitizer build, not a change of model. */
static void expect_figure(const char *what, const expectation *e, double value, double expected)
{
  if (isnan(expected))
    return;
  const double tolerance = fmax(0.005 * fabs(expected), 0.01);
  if (!(isfinite(value) && fabs(value - expected) <= tolerance))
    fail_msg("%s %s (%s): %s = %.4f, docs/validation.md says %.3f", e->vessel, e->manoeuvre,
             e->side > 0 ? "starboard" : "port", what, value, expected);
}

static void test_imo_table(void **state)
{
  (void)state;
  for (size_t i = 0; i < sizeof table / sizeof table[0]; i++) {
    const expectation *e = &table[i];
    validate_options o = options(e->vessel);
    o.side = e->side;
    validate_manoeuvre m = NULL;
    if (strcmp(e->manoeuvre, "turning") == 0) {
      m = validate_turning;
    } else if (strcmp(e->manoeuvre, "initial") == 0) {
      m = validate_initial_turning;
    } else if (strcmp(e->manoeuvre, "stopping") == 0) {
      m = validate_stopping;
    } else {
      m = validate_zigzag;
      o.rudder_deg = o.heading_deg = strcmp(e->manoeuvre, "zigzag10") == 0 ? 10.0 : 20.0;
    }
    validate_result r;
    run(m, &o, &r);
    double first = NAN, second = NAN;
    if (m == validate_turning) {
      first = r.advance_L;
      second = r.tactical_diameter_L;
    } else if (m == validate_initial_turning) {
      first = r.initial_turning_L;
    } else if (m == validate_stopping) {
      first = r.track_reach_L;
    } else {
      first = r.overshoot1_deg;
      second = r.overshoot2_deg;
    }
    expect_figure("first figure", e, first, e->first);
    expect_figure("second figure", e, second, e->second);
    if (r.imo_pass != e->pass)
      fail_msg("%s %s: imo_pass %d, docs/validation.md says %d", e->vessel, e->manoeuvre,
               r.imo_pass, e->pass);
    validate_result_free(&r);
  }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_straight_running_equilibrium),
      cmocka_unit_test(test_mirror_symmetry),
      cmocka_unit_test(test_steering_gear_limits),
      cmocka_unit_test(test_crash_stop_four_quadrants),
      cmocka_unit_test(test_imo_table),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
