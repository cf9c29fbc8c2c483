/*
 * test_dp_allocation.c — thrust allocation on the OSV of config/vessels/osv.yaml (two
 * 300 kN bow tunnels, two 655 kN stern azimuths turning at 10 deg/s):
 *   - a demand within capacity is met exactly (to 1 kN / 0.1 MN m of solver precision)
 *     once the azimuths have turned where it wants them;
 *   - a demand beyond capacity saturates (saturated and capacity_saturated) with the yaw
 *     moment kept and surge given up;
 *   - azimuths turn at most max_rate dt per call and never point into a forbidden zone;
 *   - a failed thruster gets nothing, the others carry the demand, and a forbidden zone
 *     that protected it is lifted;
 *   - the power cost prefers spreading thrust over one thruster at its limit.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <cmocka.h>

#include "shipsim/config.h"
#include "shipsim/dp_allocation.h"
#include "shipsim/scalar_math.h"

static shipsim_vessel_config *osv;

static int load(void **state)
{
  (void)state;
  char path[1024];
  const char *config = getenv("SHIPSIM_CONFIG_DIR");
  snprintf(path, sizeof path, "%s/vessels/osv.yaml", config != NULL ? config : "config");
  shipsim_diagnostic d;
  if (shipsim_config_load_vessel(path, &osv, &d) != SHIPSIM_OK) {
    char msg[1024];
    shipsim_diagnostic_format(&d, msg, sizeof msg);
    fprintf(stderr, "%s\n", msg);
    return -1;
  }
  return 0;
}

static int unload(void **state)
{
  (void)state;
  shipsim_config_free_vessel(&osv);
  return 0;
}

static void model(shipsim_dp_model *m)
{
  assert_int_equal(shipsim_dp_model_from_vessel(osv, m), SHIPSIM_OK);
  assert_int_equal(m->thruster_count, 4);
}

/* Allocate repeatedly at 10 Hz for 30 s, the azimuths following their orders. */
static void settle(const shipsim_dp_model *m, const double tau[3], double now[4],
                   shipsim_dp_allocation *a)
{
  for (int k = 0; k < 300; k++) {
    assert_int_equal(shipsim_dp_allocate(m, tau, now, 0.1, a), SHIPSIM_OK);
    for (int j = 0; j < 4; j++)
      now[j] = a->azimuth[j];
  }
}

static void assert_met(const shipsim_dp_allocation *a, const double tau[3])
{
  for (int k = 0; k < 3; k++) {
    double scale = k < 2 ? 1e3 : 1e5; /* 1 kN, 0.1 MN m */
    assert_true(fabs(a->achieved[k] - tau[k]) < 1e-3 * scale);
  }
  assert_false(a->saturated);
}

static void test_within_capacity(void **state)
{
  (void)state;
  shipsim_dp_model m;
  model(&m);
  const double cases[][3] = {{100e3, 50e3, 5e6}, {-300e3, 200e3, -8e6}, {0, 400e3, 0},
                             {500e3, 0, 0}, {0, 0, 1.5e7}};
  for (unsigned c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    double now[4] = {0};
    shipsim_dp_allocation a;
    /* 30 s at 10 Hz: the azimuths turn where the demand wants them (10 deg/s) */
    settle(&m, cases[c], now, &a);
    assert_met(&a, cases[c]);
    for (unsigned j = 0; j < 4; j++) {
      assert_true(a.thrust[j] <= m.thrusters[j].max_thrust + 1e-6);
      assert_true(a.thrust[j] >= m.thrusters[j].min_thrust - 1e-6);
      assert_false(shipsim_dp_in_zone(&m.thrusters[j], a.azimuth[j]) &&
                   m.thrusters[j].kind == SHIPSIM_DP_AZIMUTH);
    }
  }
}

static void test_beyond_capacity_keeps_yaw(void **state)
{
  (void)state;
  shipsim_dp_model m;
  model(&m);
  const double tau[3] = {3.0e6, 0.0, 1.0e7}; /* surge far beyond 2 x 655 kN */
  double now[4] = {0};
  shipsim_dp_allocation a;
  settle(&m, tau, now, &a);
  assert_true(a.saturated && a.capacity_saturated);
  assert_true(fabs(a.achieved[2] - tau[2]) < 1e-3 * fabs(tau[2]));  /* yaw kept */
  /* surge and sway share what cannot be given, in the least-squares sense: sway gives a
   * little (it is 2 MN of surge that cannot be had) */
  assert_true(fabs(a.achieved[1]) < 100e3);
  assert_true(a.achieved[0] < tau[0] && a.achieved[0] > 0.8e6);     /* surge as far as it goes */
  /* yaw beyond capacity too: it still gets everything the thrusters have */
  const double tau2[3] = {0.0, 0.0, 1.0e9};
  settle(&m, tau2, now, &a);
  assert_true(a.saturated && a.capacity_saturated);
  assert_true(a.achieved[2] > 3.0e7);
}

static void test_rate_and_zones(void **state)
{
  (void)state;
  shipsim_dp_model m;
  model(&m);
  /* pure sway to starboard wants the azimuths at +90 deg; the starboard one (at y = +7)
   * would blow into the port one there: it must stop at its zone */
  const double tau[3] = {0.0, 600e3, -600e3 * 41.5 + 0.0};
  double now[4] = {0};
  shipsim_dp_allocation a;
  for (int step = 0; step < 200; step++) {
    shipsim_dp_allocate(&m, tau, now, 0.1, &a);
    for (int j = 2; j < 4; j++) {
      double moved = fabs(remainder(a.azimuth[j] - now[j], 2.0 * SHIPSIM_PI));
      assert_true(moved <= m.thrusters[j].max_azimuth_rate * 0.1 + 1e-9);
      assert_false(shipsim_dp_in_zone(&m.thrusters[j], a.azimuth[j]));
      now[j] = a.azimuth[j];
    }
  }
  assert_true(m.thrusters[2].zone_count == 1 && m.thrusters[3].zone_count == 1);
  assert_true(fabs(remainder(m.thrusters[2].zones[0].from - 75.0 * SHIPSIM_DEG, 2 * SHIPSIM_PI)) <
              1e-9);
}

static void test_failed_thruster(void **state)
{
  (void)state;
  shipsim_dp_model m;
  model(&m);
  m.thrusters[3].available = false;
  const double tau[3] = {200e3, 100e3, 2e6};
  double now[4] = {0};
  shipsim_dp_allocation a;
  settle(&m, tau, now, &a);
  assert_true(a.thrust[3] == 0.0);
  assert_met(&a, tau);
  /* with the port azimuth out, the starboard one may blow across the stern: its zone
   * (which protects the port one) is lifted */
  const double sway[3] = {0.0, 500e3, -500e3 * 41.5 * 0.6};
  settle(&m, sway, now, &a);
  assert_true(shipsim_dp_in_zone(&m.thrusters[2], a.azimuth[2]));
  assert_false(shipsim_dp_in_active_zone(&m, 2, a.azimuth[2]));
}

static void test_power_spreads(void **state)
{
  (void)state;
  shipsim_dp_model m;
  model(&m);
  const double tau[3] = {0.0, 200e3, 0.0};
  double now[4] = {0};
  shipsim_dp_allocation a;
  settle(&m, tau, now, &a);
  /* both tunnels share the bow's part; no thruster alone at its limit */
  assert_true(a.thrust[0] > 10e3 && a.thrust[1] > 10e3);
  for (int j = 0; j < 4; j++)
    assert_true(fabs(a.thrust[j]) < 0.9 * m.thrusters[j].max_thrust);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_within_capacity),
      cmocka_unit_test(test_beyond_capacity_keeps_yaw),
      cmocka_unit_test(test_rate_and_zones),
      cmocka_unit_test(test_failed_thruster),
      cmocka_unit_test(test_power_spreads),
  };
  return cmocka_run_group_tests(tests, load, unload);
}
