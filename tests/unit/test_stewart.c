/*
 * test_stewart.c — Stewart platform kinematics on the shipped hexapod: the neutral pose
 * gives the neutral leg lengths; inverse then forward kinematics returns the pose within
 * 1e-9 (m, rad) over the whole workspace; the Jacobian is the derivative of the inverse.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "motion_test_support.h"
#include "stewart.h"
#include "test_assert.h"
#include "shipsim/scalar_math.h"

#define ROUND_TRIP 1e-9

static void neutral_pose_gives_neutral_lengths(void **state)
{
  const shipsim_platform_config *c = *state;
  const double neutral[6] = {0, 0, 0, 0, 0, 0};
  double lengths[6];
  shipsim_stewart_inverse(&c->geometry, neutral, lengths, NULL);
  for (int i = 0; i < 6; i++) {
    assert_near(lengths[i], c->neutral_lengths[i], 1e-15);
    /* the file says every leg is 1.1105 m long at neutral, mid-stroke */
    assert_near(lengths[i], 1.1105, 5e-4);
    assert_near(lengths[i], 0.5 * (c->geometry.min_length + c->geometry.max_length), 5e-4);
  }
  /* and forward kinematics of those lengths, from a guess well off, is the neutral pose */
  double q[6] = {0.05, -0.04, 0.03, 5 * SHIPSIM_DEG, -4 * SHIPSIM_DEG, 6 * SHIPSIM_DEG};
  assert_true(shipsim_stewart_forward(&c->geometry, lengths, q, 1e-13, 20) > 0);
  for (int k = 0; k < 6; k++)
    assert_near(q[k], 0.0, 1e-12);
}

/* A fixed-seed generator so the sampled poses are the same on every run. */
static double uniform(uint64_t *seed, double low, double high)
{
  *seed = *seed * 6364136223846793005ull + 1442695040888963407ull;
  return low + (high - low) * (double)(*seed >> 11) * (1.0 / 9007199254740992.0);
}

static bool within_stroke(const shipsim_stewart_geometry *g, const double lengths[6])
{
  for (int i = 0; i < 6; i++)
    if (lengths[i] < g->min_length || lengths[i] > g->max_length)
      return false;
  return true;
}

/* Round trip of one pose; returns false if the pose is outside the stroke (not tested). */
static bool round_trip(const shipsim_stewart_geometry *g, const double pose[6], const double guess[6])
{
  double lengths[6], q[6], again[6];
  shipsim_stewart_inverse(g, pose, lengths, NULL);
  if (!within_stroke(g, lengths))
    return false;
  for (int k = 0; k < 6; k++)
    q[k] = guess[k];
  int iterations = shipsim_stewart_forward(g, lengths, q, 1e-13, 30);
  if (iterations < 0)
    fail_msg("no forward solution for pose %g %g %g %g %g %g", pose[0], pose[1], pose[2],
             pose[3], pose[4], pose[5]);
  for (int k = 0; k < 6; k++)
    assert_near(q[k], pose[k], ROUND_TRIP);
  shipsim_stewart_inverse(g, q, again, NULL);
  for (int i = 0; i < 6; i++)
    assert_near(again[i], lengths[i], ROUND_TRIP);
  return true;
}

/* Every pose of a 7^6 grid over the workspace box and a fifth beyond it, from the neutral
 * pose as the guess (the driver's worst case: it guesses the last pose reached). Most
 * corners of a 6-D box are out of any hexapod's reach; every pose within the stroke is
 * tested. */
static void round_trip_over_the_grid(void **state)
{
  const shipsim_platform_config *c = *state;
  const double neutral[6] = {0, 0, 0, 0, 0, 0};
  const int n = 7;
  double span[6];
  for (int k = 0; k < 6; k++)
    span[k] = 1.2 * c->workspace[k];
  unsigned long tested = 0, total = 0;
  int index[6] = {0, 0, 0, 0, 0, 0};
  for (;;) {
    double pose[6];
    for (int k = 0; k < 6; k++)
      pose[k] = span[k] * (2.0 * index[k] / (n - 1) - 1.0);
    tested += round_trip(&c->geometry, pose, neutral);
    total++;
    int k = 0;
    while (k < 6 && ++index[k] == n)
      index[k++] = 0;
    if (k == 6)
      break;
  }
  print_message("grid: %lu of %lu poses inside the stroke round-tripped within %g\n", tested,
                total, ROUND_TRIP);
  assert_true(tested > 2000);
}

/* Random poses, with the guess a nearby pose as in the driver's loop. */
static void round_trip_random_poses(void **state)
{
  const shipsim_platform_config *c = *state;
  uint64_t seed = 42;
  unsigned long tested = 0;
  for (int trial = 0; trial < 50000; trial++) {
    double pose[6], guess[6];
    for (int k = 0; k < 6; k++) {
      pose[k] = uniform(&seed, -1.3 * c->workspace[k], 1.3 * c->workspace[k]);
      guess[k] = pose[k] + uniform(&seed, -0.02, 0.02);
    }
    tested += round_trip(&c->geometry, pose, guess);
  }
  print_message("random: %lu poses inside the stroke round-tripped within %g\n", tested,
                ROUND_TRIP);
  assert_true(tested > 1000);
}

static void jacobian_is_the_derivative(void **state)
{
  const shipsim_platform_config *c = *state;
  const double pose[6] = {0.05, -0.08, 0.04, 6 * SHIPSIM_DEG, -9 * SHIPSIM_DEG, 12 * SHIPSIM_DEG};
  double jacobian[36];
  shipsim_stewart_jacobian(&c->geometry, pose, jacobian);
  for (int k = 0; k < 6; k++) {
    double plus[6], minus[6], lp[6], lm[6];
    for (int j = 0; j < 6; j++)
      plus[j] = minus[j] = pose[j];
    plus[k] += 1e-6;
    minus[k] -= 1e-6;
    shipsim_stewart_inverse(&c->geometry, plus, lp, NULL);
    shipsim_stewart_inverse(&c->geometry, minus, lm, NULL);
    for (int i = 0; i < 6; i++)
      assert_near(jacobian[6 * i + k], (lp[i] - lm[i]) / 2e-6, 1e-8);
  }
}

static void impossible_lengths_have_no_pose(void **state)
{
  const shipsim_platform_config *c = *state;
  const double lengths[6] = {0.3, 3.0, 0.3, 3.0, 0.3, 3.0};
  double q[6] = {0, 0, 0, 0, 0, 0};
  assert_int_equal(shipsim_stewart_forward(&c->geometry, lengths, q, 1e-12, 30), -1);
  for (int k = 0; k < 6; k++)
    assert_true(q[k] == 0.0); /* unchanged */
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(neutral_pose_gives_neutral_lengths),
      cmocka_unit_test(round_trip_over_the_grid),
      cmocka_unit_test(round_trip_random_poses),
      cmocka_unit_test(jacobian_is_the_derivative),
      cmocka_unit_test(impossible_lengths_have_no_pose),
  };
  return cmocka_run_group_tests(tests, motion_test_setup, motion_test_teardown);
}
