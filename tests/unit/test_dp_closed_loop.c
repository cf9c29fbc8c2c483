/*
 * test_dp_closed_loop.c — the DP console in a closed loop with the core physics and the
 * server's sensor models, in-process (dp_sim.h: the bench's code path; the DDS path is
 * tests/dp/dp_lockstep.yaml). The OSV of MSS osv.m; weather all from the north (000):
 * a JONSWAP sea Hs 2.5 m Tp 8 s, wind 12 m/s with NORSOK gusts, current 0.5 m/s (the core's
 * environment and seakeeping). Deterministic (seeded).
 *   - station keeping: footprint p95 <= 2 m, heading p95 <= 1 deg over 10 minutes;
 *   - a 10 m position step settles within 120 s with < 10 % overshoot, a 10 deg heading
 *     step within 120 s with < 5 %;
 *   - losing the largest thruster (the 655 kN port azimuth): footprint p95 <= 5 m;
 *   - a 60 s GNSS dropout: alarmed, dead reckoning stays within the alarm circle, the
 *     alarm clears and the vessel returns when the fix does;
 *   - a 120 s gyro freeze in weather from 45 deg: refused and alarmed, heading dead
 *     reckoning keeps her within the position and heading alarm limits, the alarms clear
 *     when the gyro lives again;
 *   - auto-position to joystick and back: no jump in the thrust demand (from one control
 *     step to the next within 1 % (to joystick) / 2 % (to auto, the braking ramp of a
 *     drifting vessel) of the capacity per DOF, each thruster within 10 % of its own).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "dp_trials.h"
#include "shipsim/config.h"
#include "shipsim/scalar_math.h"

static shipsim_vessel_config *osv;

static int load(void **state)
{
  (void)state;
  char path[1024];
  const char *config = getenv("SHIPSIM_CONFIG_DIR");
  snprintf(path, sizeof path, "%s/vessels/osv.yaml", config != NULL ? config : "config");
  return shipsim_config_load_vessel(path, &osv, NULL) == SHIPSIM_OK ? 0 : -1;
}

static int unload(void **state)
{
  (void)state;
  shipsim_config_free_vessel(&osv);
  return 0;
}

static shipsim_dp_sim_options weather(void)
{
  shipsim_dp_sim_options o = {
      .vessel = osv,
      .weather = {.hs = 2.5, .wind_speed = 12.0, .current_speed = 0.5, .direction = 0.0,
                  .gusts = true},
      .heading = 0.0, .seed = 3, .wind_feedforward = true};
  return o;
}

static void test_station_keeping(void **state)
{
  (void)state;
  shipsim_dp_sim_options o = weather();
  shipsim_dp_keeping_result r;
  char error[256];
  assert_int_equal(shipsim_dp_trial_keeping(&o, 120.0, 600.0, -1, &r, error, sizeof error), SHIPSIM_OK);
  print_message("station keeping: footprint p95 %.2f m, heading p95 %.3f deg, max %.2f m\n",
                r.footprint_p95, r.heading_p95 / SHIPSIM_DEG, r.max_excursion);
  assert_true(r.footprint_p95 <= 2.0);
  assert_true(r.heading_p95 <= 1.0 * SHIPSIM_DEG);
}

static void test_steps(void **state)
{
  (void)state;
  shipsim_dp_sim_options o = weather();
  shipsim_dp_step_result p, h;
  char error[256];
  assert_int_equal(shipsim_dp_trial_step(&o, SHIPSIM_DP_STEP_POSITION, 10.0, 120.0, 300.0, &p,
                                         error, sizeof error), SHIPSIM_OK);
  assert_int_equal(shipsim_dp_trial_step(&o, SHIPSIM_DP_STEP_HEADING, 10.0 * SHIPSIM_DEG, 120.0,
                                         300.0, &h, error, sizeof error), SHIPSIM_OK);
  print_message("10 m step: settle %.1f s, overshoot %.1f %%; 10 deg step: settle %.1f s, "
                "overshoot %.1f %%\n", p.settle_time, 100.0 * p.overshoot, h.settle_time,
                100.0 * h.overshoot);
  /* Measured (deterministic, seeded): 59.4 s / 2.9 % and 49.3 s / 1.1 %. The bounds keep
   * the console at least as good as the source material's GA-tuned PID (about 100 s to
   * its target heading) with room for a different compiler's rounding, and catch a
   * tuning that loses half its speed or doubles its overshoot. */
  assert_true(p.settle_time <= 90.0);
  assert_true(p.overshoot < 0.05);
  assert_true(h.settle_time <= 90.0);
  assert_true(h.overshoot < 0.03);
}

static void test_thruster_loss(void **state)
{
  (void)state;
  shipsim_dp_sim_options o = weather();
  shipsim_dp_keeping_result r;
  char error[256];
  assert_int_equal(shipsim_dp_trial_keeping(&o, 120.0, 600.0, 3, &r, error, sizeof error), SHIPSIM_OK);
  print_message("after losing the 655 kN azimuth: footprint p95 %.2f m, max %.2f m\n",
                r.footprint_p95, r.max_excursion);
  assert_true(r.footprint_p95 <= 5.0);
  assert_true(r.utilisation_max[3] == 0.0);
}

static bool alarm_seen(shipsim_dp_console *c, shipsim_dp_alarm which, bool active)
{
  bool seen = false;
  shipsim_dp_alarm_event e;
  while (shipsim_dp_console_take_event(c, &e))
    if (e.alarm == which && e.active == active)
      seen = true;
  return seen;
}

static void test_gnss_dropout_and_recovery(void **state)
{
  (void)state;
  shipsim_dp_sim_options o = weather();
  char error[256];
  shipsim_dp_sim *sim = shipsim_dp_sim_create(&o, error, sizeof error);
  assert_non_null(sim);
  shipsim_dp_console *c = shipsim_dp_sim_console(sim);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 200.0), SHIPSIM_OK);
  alarm_seen(c, SHIPSIM_DP_ALARM_GNSS_LOST, true);
  shipsim_dp_sim_sensor_fault(sim, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_DROPOUT, 0.0);
  double worst = 0.0;
  bool raised = false;
  for (double t = 200.0; t < 260.0; t += 1.0) {
    assert_int_equal(shipsim_dp_sim_run_until(sim, t), SHIPSIM_OK);
    raised = raised || alarm_seen(c, SHIPSIM_DP_ALARM_GNSS_LOST, true);
    shipsim_vessel_state st;
    shipsim_dp_sim_state(sim, &st);
    worst = fmax(worst, hypot(st.eta[0], st.eta[1]));
  }
  assert_true(raised);
  print_message("GNSS dropout: worst %.2f m while dead reckoning\n", worst);
  assert_true(worst < c->settings.position_alarm);
  shipsim_dp_sim_sensor_fault(sim, SHIPSIM_SENSOR_GNSS, 0, SHIPSIM_SENSOR_FAULT_NONE, 0.0);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 262.0), SHIPSIM_OK);
  assert_true(alarm_seen(c, SHIPSIM_DP_ALARM_GNSS_LOST, false));
  assert_int_equal(shipsim_dp_sim_run_until(sim, 360.0), SHIPSIM_OK);
  shipsim_vessel_state st;
  shipsim_dp_sim_state(sim, &st);
  print_message("GNSS dropout: worst %.2f m while dead reckoning, %.2f m 100 s after\n", worst,
                hypot(st.eta[0], st.eta[1]));
  assert_true(hypot(st.eta[0], st.eta[1]) < 2.0);
  shipsim_dp_sim_destroy(&sim);
}

/* The instructor freezes the gyro (gyro_freeze: the last heading and rate repeated,
 * quality normal) in weather from 45 deg, which turns a vessel that loses her heading:
 * the console refuses the frozen readings (gyro_rejected), dead-reckons the heading and
 * raises gyro_lost; she stays on station while it lasts, and the alarms clear when the
 * gyro lives again. (Taken as good, the frozen heading had the controller hold a heading
 * she no longer had; she drove off hundreds of metres with no alarm.) */
static void test_gyro_freeze(void **state)
{
  (void)state;
  shipsim_dp_sim_options o = weather();
  o.weather.direction = 45.0 * SHIPSIM_DEG;
  char error[256];
  shipsim_dp_sim *sim = shipsim_dp_sim_create(&o, error, sizeof error);
  assert_non_null(sim);
  shipsim_dp_console *c = shipsim_dp_sim_console(sim);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 200.0), SHIPSIM_OK);
  alarm_seen(c, SHIPSIM_DP_ALARM_GYRO_LOST, true);
  shipsim_dp_sim_sensor_fault(sim, SHIPSIM_SENSOR_GYRO, 0, SHIPSIM_SENSOR_FAULT_FREEZE, 0.0);
  double worst = 0.0, worst_heading = 0.0;
  bool lost = false, rejected = false;
  for (double t = 201.0; t <= 320.0; t += 1.0) {
    assert_int_equal(shipsim_dp_sim_run_until(sim, t), SHIPSIM_OK);
    rejected = rejected || c->alarm_active[SHIPSIM_DP_ALARM_GYRO_REJECTED];
    lost = lost || c->alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST];
    shipsim_vessel_state st;
    shipsim_dp_sim_state(sim, &st);
    worst = fmax(worst, hypot(st.eta[0], st.eta[1]));
    worst_heading = fmax(worst_heading, fabs(remainder(st.eta[5], 2.0 * SHIPSIM_PI)));
  }
  print_message("gyro frozen 120 s: worst %.2f m, %.2f deg while dead reckoning\n", worst,
                worst_heading / SHIPSIM_DEG);
  assert_true(rejected && lost);
  assert_true(c->heading_lost);
  assert_true(worst < c->settings.position_alarm);
  assert_true(worst_heading < c->settings.heading_alarm);
  shipsim_dp_sim_sensor_fault(sim, SHIPSIM_SENSOR_GYRO, 0, SHIPSIM_SENSOR_FAULT_NONE, 0.0);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 322.0), SHIPSIM_OK);
  assert_false(c->alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
  assert_false(c->alarm_active[SHIPSIM_DP_ALARM_GYRO_REJECTED]);
  assert_false(c->heading_lost);
  shipsim_dp_sim_destroy(&sim);
}

static void test_joystick_to_auto_is_bumpless(void **state)
{
  (void)state;
  shipsim_dp_sim_options o = weather();
  o.manual = true;
  char error[256], why[160];
  shipsim_dp_sim *sim = shipsim_dp_sim_create(&o, error, sizeof error);
  assert_non_null(sim);
  shipsim_dp_console *c = shipsim_dp_sim_console(sim);
  double capacity[3];
  shipsim_dp_capacity(&c->model, capacity);
  /* on station in auto-position first, to learn what holds her against the weather */
  assert_int_equal(shipsim_dp_console_set_mode(c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why), SHIPSIM_OK);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 150.0), SHIPSIM_OK);
  /* auto -> joystick: the operator sets the stick to that thrust; the demand ramps from
   * the auto output to the stick's over 5 s, so it does not jump either */
  double before[3], after[3], thrust_before[4], thrust_after[4];
  memcpy(before, c->tau, sizeof before);
  shipsim_dp_console_set_joystick(c, before[0] / capacity[0], before[1] / capacity[1],
                                  before[2] / capacity[2]);
  assert_int_equal(shipsim_dp_console_set_mode(c, SHIPSIM_DP_JOYSTICK, why, sizeof why), SHIPSIM_OK);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 150.11), SHIPSIM_OK);
  for (int i = 0; i < 3; i++)
    assert_true(fabs(c->tau[i] - before[i]) < 0.01 * capacity[i]);
  /* she holds on the stick for a while, then the operator gives her back to the DP */
  assert_int_equal(shipsim_dp_sim_run_until(sim, 200.0), SHIPSIM_OK);
  assert_int_equal(c->mode, SHIPSIM_DP_JOYSTICK);
  memcpy(before, c->tau, sizeof before);
  memcpy(thrust_before, c->allocation.thrust, sizeof thrust_before);
  assert_int_equal(shipsim_dp_console_set_mode(c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why), SHIPSIM_OK);
  assert_int_equal(shipsim_dp_sim_run_until(sim, 200.11), SHIPSIM_OK);
  memcpy(after, c->tau, sizeof after);
  memcpy(thrust_after, c->allocation.thrust, sizeof thrust_after);
  print_message("joystick -> auto: tau %.0f/%.0f/%.0f -> %.0f/%.0f/%.0f\n", before[0], before[1],
                before[2], after[0], after[1], after[2]);
  /* she drifts on the stick: the DP starts braking her at once, so the demand moves by a
   * braking ramp (Kd omega v, about 1 % of the capacity per step), not by a jump */
  for (int i = 0; i < 3; i++)
    assert_true(fabs(after[i] - before[i]) < 0.02 * capacity[i]);
  for (int j = 0; j < 4; j++) {
    print_message("  thruster %d: %.0f -> %.0f N\n", j, thrust_before[j], thrust_after[j]);
    assert_true(fabs(thrust_after[j] - thrust_before[j]) < 0.1 * c->model.thrusters[j].max_thrust);
  }
  shipsim_dp_sim_destroy(&sim);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_station_keeping),
      cmocka_unit_test(test_steps),
      cmocka_unit_test(test_thruster_loss),
      cmocka_unit_test(test_gnss_dropout_and_recovery),
      cmocka_unit_test(test_gyro_freeze),
      cmocka_unit_test(test_joystick_to_auto_is_bumpless),
  };
  return cmocka_run_group_tests(tests, load, unload);
}
