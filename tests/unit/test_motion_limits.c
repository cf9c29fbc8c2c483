/*
 * test_motion_limits.c — the building blocks of the motion driver: the discrete filters
 * match their continuous responses, the soft limit is smooth and bounded, the
 * second-order limiter never breaks its limits and passes a feasible target unchanged,
 * and the engage ramp is a minimum-jerk quintic.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "motion_filter.h"
#include "motion_limits.h"
#include "ramp.h"
#include "test_assert.h"

static void lowpass_matches_the_continuous_step_response(void **state)
{
  (void)state;
  /* w^2 / (s + w)^2 from rest, unit step: y = 1 - (1 + w t) e^(-w t). */
  const double w = 2.0, h = 0.005;
  shipsim_motion_filter f;
  assert_true(shipsim_motion_filter_lowpass(&f, w, 1.0, h));
  for (int k = 1; k <= 2000; k++) {
    double y = shipsim_motion_filter_step(&f, 1.0), t = k * h;
    assert_near(y, 1.0 - (1.0 + w * t) * exp(-w * t), 1e-12);
  }
}

static void highpass_angle_washes_out_a_sustained_rate(void **state)
{
  (void)state;
  /* s / (s + w)^2 on a unit rate step: angle = t e^(-w t), back to 0. */
  const double w = 0.3, h = 0.005;
  shipsim_motion_filter f;
  assert_true(shipsim_motion_filter_highpass_angle(&f, w, 1.0, h));
  double y = 0.0;
  for (int k = 1; k <= 40000; k++) {
    y = shipsim_motion_filter_step(&f, 1.0);
    double t = k * h;
    assert_near(y, t * exp(-w * t), 1e-10);
  }
  assert_near(y, 0.0, 1e-3);
}

static void highpass_position_returns_to_neutral_after_a_sustained_acceleration(void **state)
{
  (void)state;
  const double h = 0.002;
  shipsim_motion_filter f;
  assert_true(shipsim_motion_filter_highpass_position(&f, 1.5, 1.0, 0.3, h));
  double peak = 0.0, y = 0.0;
  for (int k = 1; k <= 60 * 500; k++) {
    y = shipsim_motion_filter_step(&f, 1.0);
    peak = fmax(peak, fabs(y));
  }
  assert_true(peak > 0.1);      /* it moved: the onset is cued */
  assert_near(y, 0.0, 1e-6);    /* and came back */
}

static void settle_gives_the_steady_state(void **state)
{
  (void)state;
  shipsim_motion_filter f;
  assert_true(shipsim_motion_filter_highpass_position(&f, 2.5, 1.0, 0.3, 0.005));
  shipsim_motion_filter_settle(&f, 3.0);
  for (int k = 0; k < 100; k++)
    assert_near(shipsim_motion_filter_step(&f, 3.0), 0.0, 1e-15);
  assert_true(shipsim_motion_filter_lowpass(&f, 2.0, 1.0, 0.005));
  shipsim_motion_filter_settle(&f, 0.2);
  for (int k = 0; k < 100; k++)
    assert_near(shipsim_motion_filter_step(&f, 0.2), 0.2, 1e-15);
}

static void filters_refuse_a_step_too_coarse(void **state)
{
  (void)state;
  shipsim_motion_filter f;
  assert_false(shipsim_motion_filter_lowpass(&f, 200.0, 1.0, 0.01));
  assert_false(shipsim_motion_filter_highpass_angle(&f, -1.0, 1.0, 0.01));
}

static void soft_limit_is_smooth_and_bounded(void **state)
{
  (void)state;
  const double limit = 0.2, knee = 0.7;
  double previous = shipsim_motion_soft_limit(-1.0, limit, knee, NULL);
  double previous_slope = 0.0;
  for (int k = -9999; k <= 10000; k++) {
    double x = k * 1e-4;
    bool compressed = false;
    double y = shipsim_motion_soft_limit(x, limit, knee, &compressed);
    assert_true(fabs(y) < limit);
    assert_true(compressed == (fabs(x) > knee * limit));
    if (!compressed)
      assert_true(y == x);
    double slope = (y - previous) / 1e-4;
    assert_true(slope > 0.0 && slope <= 1.0 + 1e-9);
    if (k > -9999)
      assert_true(fabs(slope - previous_slope) < 0.02); /* no corner: the slope is continuous */
    previous = y;
    previous_slope = slope;
  }
}

static double uniform(uint64_t *seed, double low, double high)
{
  *seed = *seed * 6364136223846793005ull + 1442695040888963407ull;
  return low + (high - low) * (double)(*seed >> 11) * (1.0 / 9007199254740992.0);
}

static void limiter_never_breaks_its_limits(void **state)
{
  (void)state;
  const double h = 0.002, low = 0.91, high = 1.31, V = 0.5, A = 8.0;
  shipsim_motion_limiter l;
  assert_true(shipsim_motion_limiter_init(&l, low, high, V, A, 30.0, h, 1.11));
  uint64_t seed = 7;
  double target = 1.11;
  unsigned seen = 0;
  for (int k = 0; k < 500000; k++) {
    /* a target that jumps anywhere, even far outside the stroke, every 0.1-1 s */
    if (k % 250 == 0 || uniform(&seed, 0.0, 1.0) < 0.002)
      target = uniform(&seed, 0.5, 1.7);
    seen |= shipsim_motion_limiter_step(&l, target);
    assert_true(l.position >= low - 1e-12 && l.position <= high + 1e-12);
    assert_true(fabs(l.velocity) <= V + 1e-12);
    assert_true(fabs(l.acceleration) <= A + 1e-12);
  }
  assert_int_equal(seen, SHIPSIM_LIMITER_STROKE | SHIPSIM_LIMITER_VELOCITY |
                             SHIPSIM_LIMITER_ACCELERATION);
}

static void limiter_passes_a_feasible_target_unchanged(void **state)
{
  (void)state;
  const double h = 0.005;
  shipsim_motion_limiter l;
  assert_true(shipsim_motion_limiter_init(&l, 0.91, 1.31, 0.5, 8.0, 30.0, h, 1.11));
  for (int k = 1; k <= 4000; k++) {
    double t = k * h, target = 1.11 + 0.1 * sin(0.6 * t) * (1.0 - exp(-t));
    assert_int_equal(shipsim_motion_limiter_step(&l, target), 0);
    assert_near(l.position, target, 1e-12);
  }
}

static void limiter_recovers_without_overshoot(void **state)
{
  (void)state;
  /* a step the legs cannot follow: they move at the limits, then arrive and stop */
  const double h = 0.005;
  shipsim_motion_limiter l;
  assert_true(shipsim_motion_limiter_init(&l, 0.91, 1.31, 0.5, 8.0, 30.0, h, 1.11));
  for (int k = 0; k < 400; k++) {
    shipsim_motion_limiter_step(&l, 1.25);
    assert_true(l.position <= 1.25 + 1e-9);
  }
  assert_near(l.position, 1.25, 1e-9);
  assert_near(l.velocity, 0.0, 1e-9);
}

/* ---- third order: the jerk bounded too ---- */

#define JERK 100.0
/* The finite difference of the accelerations is the jerk the limiter chose; allow for
 * the rounding of a / h (a ~ 8 m/s^2, h = 0.002: ~1e-11 m/s^3). */
#define JERK_TOLERANCE 1e-6

static void jerk_limiter_at(shipsim_motion_limiter *l, double h)
{
  assert_true(shipsim_motion_limiter_init(l, 0.91, 1.31, 0.5, 8.0, 30.0, h, 1.11));
  assert_true(shipsim_motion_limiter_set_jerk(l, JERK));
}

static void jerk_limiter_never_breaks_its_limits(void **state)
{
  (void)state;
  const double h = 0.002, low = 0.91, high = 1.31, V = 0.5, A = 8.0;
  shipsim_motion_limiter l;
  jerk_limiter_at(&l, h);
  uint64_t seed = 7;
  double target = 1.11, last_a = 0.0, peak_jerk = 0.0, peak_a = 0.0, peak_v = 0.0;
  unsigned seen = 0;
  for (int k = 0; k < 500000; k++) {
    if (k % 250 == 0 || uniform(&seed, 0.0, 1.0) < 0.002)
      target = uniform(&seed, 0.5, 1.7);
    seen |= shipsim_motion_limiter_step(&l, target);
    assert_true(l.position >= low - 1e-12 && l.position <= high + 1e-12);
    assert_true(fabs(l.velocity) <= V + 1e-12);
    assert_true(fabs(l.acceleration) <= A + 1e-12);
    const double jerk = fabs(l.acceleration - last_a) / h;
    assert_true(jerk <= JERK + JERK_TOLERANCE);
    peak_jerk = fmax(peak_jerk, jerk);
    peak_a = fmax(peak_a, fabs(l.acceleration));
    peak_v = fmax(peak_v, fabs(l.velocity));
    last_a = l.acceleration;
  }
  print_message("targets jumping anywhere: |v| %.4f, |a| %.4f, jerk %.4f m/s^3 (limit %.0f)\n",
                peak_v, peak_a, peak_jerk, JERK);
  assert_true(peak_v > 0.99 * V);   /* it did act hard */
  assert_int_equal(seen & SHIPSIM_LIMITER_STROKE, SHIPSIM_LIMITER_STROKE);
}

static void jerk_limiter_passes_a_feasible_target_unchanged(void **state)
{
  (void)state;
  const double h = 0.005;
  shipsim_motion_limiter l;
  jerk_limiter_at(&l, h);
  for (int k = 1; k <= 4000; k++) {
    double t = k * h, target = 1.11 + 0.1 * sin(0.6 * t) * (1.0 - exp(-t));
    assert_int_equal(shipsim_motion_limiter_step(&l, target), 0);
    assert_near(l.position, target, 1e-12);
  }
}

static void jerk_limiter_steps_with_bounded_jerk_and_no_overshoot(void **state)
{
  (void)state;
  /* the step of limiter_recovers_without_overshoot, at both rates: the old limiter
   * reversed its acceleration from +a_max to -a_max in one step, a jerk of 2 a_max / h
   * (3 200 m/s^3 at 200 Hz) */
  for (int r = 0; r < 2; r++) {
    const double h = r == 0 ? 0.005 : 0.002;
    shipsim_motion_limiter l;
    jerk_limiter_at(&l, h);
    double last_a = 0.0, peak_jerk = 0.0, peak_v = 0.0;
    for (int k = 0; k < (int)(2.0 / h); k++) {
      shipsim_motion_limiter_step(&l, 1.25);
      assert_true(l.position <= 1.25 + 1e-9);
      peak_jerk = fmax(peak_jerk, fabs(l.acceleration - last_a) / h);
      peak_v = fmax(peak_v, l.velocity);
      last_a = l.acceleration;
    }
    print_message("step at %.0f Hz: peak |v| %.3f m/s, jerk %.3f m/s^3\n", 1.0 / h, peak_v,
                  peak_jerk);
    assert_true(peak_v > 0.49); /* at full speed, so the limits shaped it */
    assert_true(peak_jerk <= JERK + JERK_TOLERANCE);
    assert_near(l.position, 1.25, 1e-9);
    assert_near(l.velocity, 0.0, 1e-9);
  }
}

static void ramp_is_a_minimum_jerk_quintic(void **state)
{
  (void)state;
  const double T = 3.0, h = 0.005;
  shipsim_ramp r;
  shipsim_ramp_init(&r, 0.0);
  shipsim_ramp_start(&r, 1.0, T);
  double peak_speed = 0.0, peak_jerk = 0.0, previous = 0.0;
  int steps = 0;
  while (shipsim_ramp_step(&r, h)) {
    assert_true(r.position >= previous - 1e-15 && r.position <= 1.0);
    previous = r.position;
    peak_speed = fmax(peak_speed, r.velocity);
    peak_jerk = fmax(peak_jerk, fabs(r.jerk));
    steps++;
  }
  assert_int_equal(steps, 599);
  assert_true(r.position == 1.0 && r.velocity == 0.0 && r.acceleration == 0.0);
  assert_near(peak_speed, 1.875 / T, 1e-4);
  assert_true(peak_jerk <= 60.0 / (T * T * T) + 1e-9);
}

static void ramp_reverses_with_continuous_velocity(void **state)
{
  (void)state;
  const double h = 0.005;
  shipsim_ramp r;
  shipsim_ramp_init(&r, 0.0);
  shipsim_ramp_start(&r, 1.0, 3.0);
  for (int k = 0; k < 200; k++)
    shipsim_ramp_step(&r, h);
  const double p = r.position, v = r.velocity, a = r.acceleration;
  shipsim_ramp_start(&r, 0.0, 3.0);
  shipsim_ramp_step(&r, h);
  /* continuous position, velocity and acceleration: only the jerk changes, and it stays
   * of the order of a ramp's own (60 / T^3 = 2.2 per s^3) */
  assert_near(r.position, p + v * h + 0.5 * a * h * h, 1e-6);
  assert_near(r.velocity, v + a * h, 1e-4);
  assert_true(fabs(r.jerk) < 5.0);
  while (shipsim_ramp_step(&r, h)) {
    assert_true(r.position > -0.05);
    assert_true(fabs(r.jerk) < 5.0);
  }
  assert_true(r.position == 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(lowpass_matches_the_continuous_step_response),
      cmocka_unit_test(highpass_angle_washes_out_a_sustained_rate),
      cmocka_unit_test(highpass_position_returns_to_neutral_after_a_sustained_acceleration),
      cmocka_unit_test(settle_gives_the_steady_state),
      cmocka_unit_test(filters_refuse_a_step_too_coarse),
      cmocka_unit_test(soft_limit_is_smooth_and_bounded),
      cmocka_unit_test(limiter_never_breaks_its_limits),
      cmocka_unit_test(limiter_passes_a_feasible_target_unchanged),
      cmocka_unit_test(limiter_recovers_without_overshoot),
      cmocka_unit_test(jerk_limiter_never_breaks_its_limits),
      cmocka_unit_test(jerk_limiter_passes_a_feasible_target_unchanged),
      cmocka_unit_test(jerk_limiter_steps_with_bounded_jerk_and_no_overshoot),
      cmocka_unit_test(ramp_is_a_minimum_jerk_quintic),
      cmocka_unit_test(ramp_reverses_with_continuous_velocity),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
