/*
 * test_vessel_dynamics.c — the rigid body and the Fossen model against analytic results:
 *   - terminal speed under a constant thrust equals the root of the damping law,
 *   - free heave and roll decays have the natural periods that mass, added mass and
 *     restoring imply (damped period with damping, T_n without),
 *   - with damping removed, energy is conserved to the integrator's tolerance,
 *   - the steering gear moves at its rate and no faster; the shaft at its rpm rate.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "shipsim/vessel.h"
#include "test_assert.h"
#include "test_support.h"

static shipsim_vessel *make(test_vessel *tv, double rtol)
{
  shipsim_diagnostic diag;
  shipsim_integrator_options opt = {.relative_tolerance = rtol, .absolute_tolerance = rtol * 1e-2};
  shipsim_vessel *v = shipsim_vessel_create(&tv->config, &opt, &diag);
  assert_non_null(v);
  return v;
}

static void run(shipsim_vessel *v, double seconds, double dt)
{
  long n = lround(seconds / dt);
  for (long i = 0; i < n; i++)
    assert_int_equal(shipsim_vessel_step(v, dt, NULL), SHIPSIM_OK);
}

static void test_terminal_speed(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  shipsim_vessel *v = make(&tv, 1e-8);
  const double thrust = 2.0e5;
  const double force[6] = {thrust, 0, 0, 0, 0, 0};
  shipsim_vessel_set_external_force(v, force);
  run(v, 2000.0, 0.5);
  /* X = d1 u + d2 u|u|  =>  u = (-d1 + sqrt(d1^2 + 4 d2 X)) / (2 d2) */
  const double d1 = tv.fossen.linear_damping[0][0], d2 = tv.fossen.quadratic_damping[0];
  const double expected = (-d1 + sqrt(d1 * d1 + 4.0 * d2 * thrust)) / (2.0 * d2);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  assert_near(st.nu[0], expected, expected * 1e-5);
  assert_near(st.nu[1], 0.0, 1e-9);
  assert_near(st.nu_dot[0], 0.0, 1e-6);
  shipsim_vessel_destroy(&v);
}

/* Period from the mean spacing of upward zero crossings of component `index` of eta. */
static double measure_period(shipsim_vessel *v, int index, double duration, double dt)
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  double previous = st.eta[index], first = -1.0, last = -1.0;
  int crossings = 0;
  long n = lround(duration / dt);
  for (long i = 0; i < n; i++) {
    assert_int_equal(shipsim_vessel_step(v, dt, NULL), SHIPSIM_OK);
    shipsim_vessel_get_state(v, &st);
    double x = st.eta[index];
    if (previous < 0.0 && x >= 0.0) {
      double t = st.time - dt * x / (x - previous); /* linear interpolation of the crossing */
      if (first < 0.0)
        first = t;
      last = t;
      crossings++;
    }
    previous = x;
  }
  assert_true(crossings >= 3);
  return (last - first) / (crossings - 1);
}

static void test_heave_decay_period(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  const shipsim_particulars *p = &tv.config.particulars;
  const double m33 = p->mass + tv.fossen.added_mass[2][2];
  const double c33 = p->water_density * SHIPSIM_GRAVITY * p->waterplane_area;
  const double d33 = tv.fossen.linear_damping[2][2];
  const double omega_n = sqrt(c33 / m33);
  const double zeta = d33 / (2.0 * sqrt(m33 * c33));
  const double damped_period = 2.0 * SHIPSIM_PI / (omega_n * sqrt(1.0 - zeta * zeta));

  shipsim_vessel *v = make(&tv, 1e-8);
  const double eta[6] = {0, 0, 0.5, 0, 0, 0};
  shipsim_vessel_set_state(v, 0.0, eta, NULL, NULL);
  double measured = measure_period(v, 2, 8.0 * damped_period, 0.02);
  assert_near(measured, damped_period, damped_period * 0.002);
  shipsim_vessel_destroy(&v);

  /* Undamped: exactly T_n. */
  tv.fossen.linear_damping[2][2] = 0.0;
  v = make(&tv, 1e-8);
  shipsim_vessel_set_state(v, 0.0, eta, NULL, NULL);
  measured = measure_period(v, 2, 8.0 * 2.0 * SHIPSIM_PI / omega_n, 0.02);
  assert_near(measured, 2.0 * SHIPSIM_PI / omega_n, 2.0 * SHIPSIM_PI / omega_n * 0.002);
  shipsim_vessel_destroy(&v);
}

static void test_roll_decay_period(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  tv.fossen.linear_damping[3][3] = 0.0;
  const shipsim_particulars *p = &tv.config.particulars;
  const double m44 = p->mass * p->gyration[0] * p->gyration[0] + tv.fossen.added_mass[3][3];
  const double c44 = p->water_density * SHIPSIM_GRAVITY * (p->mass / p->water_density) *
                     p->gm_transverse;
  const double period = 2.0 * SHIPSIM_PI * sqrt(m44 / c44);
  shipsim_vessel *v = make(&tv, 1e-8);
  const double eta[6] = {0, 0, 0, 2.0 * SHIPSIM_DEG, 0, 0};
  shipsim_vessel_set_state(v, 0.0, eta, NULL, NULL);
  double measured = measure_period(v, 3, 6.0 * period, 0.02);
  /* small-angle period; at 2 deg the sin(phi)cos(phi) restoring lengthens it by < 0.1 % */
  assert_near(measured, period, period * 0.003);
  shipsim_vessel_destroy(&v);
}

static double energy(const test_vessel *tv, const shipsim_vessel_state *st)
{
  double mass[36];
  shipsim_rigid_body_mass(&tv->config.particulars, mass);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      mass[6 * i + j] += tv->fossen.added_mass[i][j];
  double kinetic = 0.0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      kinetic += 0.5 * st->nu[i] * mass[6 * i + j] * st->nu[j];
  const shipsim_particulars *p = &tv->config.particulars;
  double potential = 0.5 * p->water_density * SHIPSIM_GRAVITY * p->waterplane_area *
                     st->eta[2] * st->eta[2];
  return kinetic + potential;
}

static void test_energy_conserved_without_damping(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  memset(tv.fossen.linear_damping, 0, sizeof tv.fossen.linear_damping);
  memset(tv.fossen.quadratic_damping, 0, sizeof tv.fossen.quadratic_damping);
  /* C_RB only: with the CG at the origin and a diagonal inertia, heave and yaw do not
   * excite roll or pitch, so the energy is exactly kinetic + heave potential. (C_A would
   * add Munk moments in roll and pitch, whose potential this sum does not hold.) */
  shipsim_vessel *v = make(&tv, 1e-9);
  const double eta[6] = {0, 0, 0.3, 0, 0, 0};
  const double nu[6] = {3.0, 1.0, 0.2, 0, 0, 0.02};
  shipsim_vessel_set_state(v, 0.0, eta, nu, NULL);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  const double e0 = energy(&tv, &st);
  run(v, 600.0, 0.1);
  shipsim_vessel_get_state(v, &st);
  const double e1 = energy(&tv, &st);
  assert_near(e1, e0, e0 * 1e-6);
  /* ... and the motion really was lively (the test must be able to fail). */
  assert_true(fabs(st.nu[0] - 3.0) > 0.1 || fabs(st.nu[1] - 1.0) > 0.1);
  shipsim_vessel_destroy(&v);
}

static void test_damping_dissipates(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  shipsim_vessel *v = make(&tv, 1e-8);
  const double nu[6] = {3.0, 1.0, 0.2, 0, 0, 0.02};
  shipsim_vessel_set_state(v, 0.0, NULL, nu, NULL);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  double e0 = energy(&tv, &st);
  run(v, 600.0, 0.1);
  shipsim_vessel_get_state(v, &st);
  assert_true(energy(&tv, &st) < 0.1 * e0);
  shipsim_vessel_destroy(&v);
}

/* The Coriolis terms do no work: nu^T C(nu) nu = 0 for any nu, for C_RB (with an offset
 * CG) and for C_A of a symmetric added-mass matrix (Fossen 2021, ch. 3 and 6). */
static void test_coriolis_does_no_work(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  tv.config.particulars.cg[0] = -3.0;
  tv.config.particulars.cg[2] = 1.5;
  double added[36];
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      added[6 * i + j] = (i == j ? 1e6 * (i + 1) : 1e4 * (i + j + 1));
  const double nus[3][6] = {{3, 1, 0.2, 0.01, -0.02, 0.03},
                            {-1, 4, -0.5, 0.1, 0.05, -0.2},
                            {7, -0.3, 0.0, -0.04, 0.01, 0.005}};
  for (int k = 0; k < 3; k++) {
    double c_rb[6], c_a[6], work_rb = 0.0, work_a = 0.0, scale = 0.0;
    shipsim_rigid_body_coriolis(&tv.config.particulars, nus[k], c_rb);
    shipsim_added_mass_coriolis(added, nus[k], c_a);
    for (int i = 0; i < 6; i++) {
      work_rb += nus[k][i] * c_rb[i];
      work_a += nus[k][i] * c_a[i];
      scale += fabs(nus[k][i] * c_rb[i]) + fabs(nus[k][i] * c_a[i]);
    }
    assert_true(scale > 0.0);
    assert_near(work_rb, 0.0, 1e-12 * scale);
    assert_near(work_a, 0.0, 1e-12 * scale);
  }
}

static void test_steering_gear_rate(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, true);
  shipsim_vessel *v = make(&tv, 1e-6);
  shipsim_vessel_set_rudder_order(v, 0, 20.0 * SHIPSIM_DEG);
  const double rate = tv.rudder.max_rate_deg_s * SHIPSIM_DEG, dt = 0.02;
  shipsim_vessel_state st;
  double previous = 0.0;
  for (int i = 1; i <= 600; i++) {
    assert_int_equal(shipsim_vessel_step(v, dt, NULL), SHIPSIM_OK);
    shipsim_vessel_get_state(v, &st);
    double angle = st.actuators.rudders[0].angle;
    assert_true(angle - previous <= rate * dt * (1.0 + 1e-12));
    double expected = fmin(20.0 * SHIPSIM_DEG, rate * dt * i);
    assert_near(angle, expected, 1e-9);
    previous = angle;
  }
  assert_near(st.actuators.rudders[0].angle, 20.0 * SHIPSIM_DEG, 1e-12);
  /* Orders beyond the gear's limit are held at the limit. */
  shipsim_vessel_set_rudder_order(v, 0, 80.0 * SHIPSIM_DEG);
  run(v, 60.0, dt);
  shipsim_vessel_get_state(v, &st);
  assert_near(st.actuators.rudders[0].angle, 35.0 * SHIPSIM_DEG, 1e-12);
  shipsim_vessel_destroy(&v);
}

static void test_propeller_pushes_and_rudder_turns(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, true);
  shipsim_vessel *v = make(&tv, 1e-6);
  shipsim_vessel_set_propulsor_order(v, 0, 120.0, 0.0, 0.0);
  run(v, 300.0, 0.1);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  assert_near(st.actuators.propulsors[0].rpm, 120.0, 1e-12);
  assert_true(st.nu[0] > 2.0);                     /* under way ahead */
  assert_true(st.actuators.propulsors[0].thrust > 0.0);
  assert_true(st.actuators.propulsors[0].power > 0.0);
  /* Starboard helm turns the ship to starboard (positive yaw rate). */
  shipsim_vessel_set_rudder_order(v, 0, 20.0 * SHIPSIM_DEG);
  run(v, 60.0, 0.1);
  shipsim_vessel_get_state(v, &st);
  assert_true(st.nu[5] > 0.0);
  shipsim_vessel_destroy(&v);
}

static void test_bad_state_refused(void **state)
{
  (void)state;
  test_vessel tv;
  test_vessel_init(&tv, false);
  shipsim_vessel *v = make(&tv, 1e-6);
  const double bad[6] = {0, NAN, 0, 0, 0, 0};
  assert_int_equal(shipsim_vessel_set_state(v, 0.0, bad, NULL, NULL), SHIPSIM_E_INVALID);
  assert_int_equal(shipsim_vessel_step(v, -1.0, NULL), SHIPSIM_E_INVALID);
  shipsim_vessel_destroy(&v);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_terminal_speed),
      cmocka_unit_test(test_heave_decay_period),
      cmocka_unit_test(test_roll_decay_period),
      cmocka_unit_test(test_energy_conserved_without_damping),
      cmocka_unit_test(test_damping_dissipates),
      cmocka_unit_test(test_coriolis_does_no_work),
      cmocka_unit_test(test_steering_gear_rate),
      cmocka_unit_test(test_propeller_pushes_and_rudder_turns),
      cmocka_unit_test(test_bad_state_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
