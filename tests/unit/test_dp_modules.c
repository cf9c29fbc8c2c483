/*
 * test_dp_modules.c — the DP console's pure modules on their own, with the OSV model:
 *   - observer: converges on a fixed measurement, filters a wave-frequency oscillation
 *     out of the low-frequency estimate, estimates a constant bias force, dead-reckons
 *     when the measurement is dropped;
 *   - reference model: reaches the target without overshoot within its speed limit, and
 *     takes the short way round in heading;
 *   - controller: opposes an error, and the bumpless preset makes the next output equal to
 *     the thrust in force;
 *   - console: an armed auto mode engages with the first estimate; GNSS readings that are
 *     frozen, degraded or far off are refused, and refused for sensor_timeout they are
 *     lost; a frozen gyro is refused and lost likewise, a noiseless one at rest is not;
 *     alarms rise and clear with hysteresis;
 *     the saturation warning waits 5 s to rise and 5 s with the demand met to clear, and
 *     is not raised while azimuths that are still turning fall short of a light demand;
 *   - line protocol: every verb parses, bad lines are refused with a reason.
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

#include "shipsim/config.h"
#include "shipsim/dp_console.h"
#include "shipsim/dp_protocol.h"
#include "shipsim/scalar_math.h"

static shipsim_vessel_config *osv;
static shipsim_dp_model model;

static int load(void **state)
{
  (void)state;
  char path[1024];
  const char *config = getenv("SHIPSIM_CONFIG_DIR");
  snprintf(path, sizeof path, "%s/vessels/osv.yaml", config != NULL ? config : "config");
  if (shipsim_config_load_vessel(path, &osv, NULL) != SHIPSIM_OK)
    return -1;
  return shipsim_dp_model_from_vessel(osv, &model) == SHIPSIM_OK ? 0 : -1;
}

static int unload(void **state)
{
  (void)state;
  shipsim_config_free_vessel(&osv);
  return 0;
}

static void test_observer_wave_filter(void **state)
{
  (void)state;
  shipsim_dp_observer obs;
  shipsim_dp_observer_init(&obs, &model, NULL);
  const double start[3] = {0.0, 0.0, 0.0};
  shipsim_dp_observer_set(&obs, start);
  const bool valid[3] = {true, true, true};
  const double tau[3] = {0.0, 0.0, 0.0};
  const double w0 = obs.gains.wave_frequency;
  /* low-frequency position 5 m north plus a 1 m wave-frequency oscillation at the peak */
  double worst_lf = 0.0;
  for (int k = 0; k < 6000; k++) {
    const double t = 0.1 * k;
    const double y[3] = {5.0 + 1.0 * sin(w0 * t), 0.0, 0.0};
    shipsim_dp_observer_step(&obs, 0.1, y, valid, tau);
    if (t > 300.0)
      worst_lf = fmax(worst_lf, fabs(obs.eta[0] - 5.0));
  }
  /* the estimate sits on 5 m; the wave motion is in xi, not in eta */
  assert_true(worst_lf < 0.25);
  assert_true(fabs(obs.nu[0]) < 0.05);
}

static void test_observer_bias_and_dead_reckoning(void **state)
{
  (void)state;
  shipsim_dp_observer obs;
  shipsim_dp_observer_init(&obs, &model, NULL);
  const double start[3] = {0.0, 0.0, 0.0};
  shipsim_dp_observer_set(&obs, start);
  /* the vessel is held at the origin by 50 kN of thrust north against a current: the
   * observer must find a bias of -50 kN to explain why it does not move */
  const bool valid[3] = {true, true, true};
  const double tau[3] = {50e3, 0.0, 0.0};
  const double y[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 100000; k++)
    shipsim_dp_observer_step(&obs, 0.1, y, valid, tau);
  assert_true(fabs(obs.bias[0] + 50e3) < 5e3);
  /* now the GNSS is lost: with bias and thrust in balance the estimate stays put */
  const bool lost[3] = {false, false, true};
  for (int k = 0; k < 600; k++)
    shipsim_dp_observer_step(&obs, 0.1, y, lost, tau);
  assert_true(hypot(obs.eta[0], obs.eta[1]) < 0.5);
  /* and with the thrust doubled it dead-reckons forward, as the vessel would go */
  const double more[3] = {100e3, 0.0, 0.0};
  for (int k = 0; k < 600; k++)
    shipsim_dp_observer_step(&obs, 0.1, y, lost, more);
  assert_true(obs.eta[0] > 1.0 && obs.nu[0] > 0.0);
}

static void test_reference_model(void **state)
{
  (void)state;
  shipsim_dp_reference ref;
  shipsim_dp_reference_limits_default(&ref.limits);
  const double start[3] = {0.0, 0.0, 350.0 * SHIPSIM_DEG - 2.0 * SHIPSIM_PI};
  shipsim_dp_reference_reset(&ref, start);
  ref.target[0] = 10.0;
  ref.target[2] = 10.0 * SHIPSIM_DEG; /* 20 deg to starboard through north */
  double max_speed = 0.0, max_north = 0.0, min_heading_step = 0.0, last_heading = ref.position[2];
  for (int k = 0; k < 3000; k++) {
    shipsim_dp_reference_step(&ref, 0.1);
    max_speed = fmax(max_speed, fabs(ref.velocity[0]));
    max_north = fmax(max_north, ref.position[0]);
    const double step = remainder(ref.position[2] - last_heading, 2.0 * SHIPSIM_PI);
    min_heading_step = fmin(min_heading_step, step);
    last_heading = ref.position[2];
  }
  assert_true(fabs(ref.position[0] - 10.0) < 1e-3);
  assert_true(max_north < 10.0 + 1e-3);                 /* no overshoot */
  assert_true(max_speed <= ref.limits.max_speed[0] + 1e-12);
  assert_true(fabs(remainder(ref.position[2] - 10.0 * SHIPSIM_DEG, 2.0 * SHIPSIM_PI)) < 1e-4);
  assert_true(min_heading_step > -1e-9);                /* never turned to port */
}

static void test_controller_and_preset(void **state)
{
  (void)state;
  shipsim_dp_controller c;
  shipsim_dp_controller_init(&c, &model, NULL);
  shipsim_dp_reference ref;
  shipsim_dp_reference_limits_default(&ref.limits);
  const double zero[3] = {0.0, 0.0, 0.0};
  shipsim_dp_reference_reset(&ref, zero);
  const bool all[3] = {true, true, true}, none[3] = {false, false, false};
  /* 2 m north of the setpoint heading east: the controller pushes south, i.e. to starboard */
  const double eta[3] = {2.0, 0.0, 90.0 * SHIPSIM_DEG};
  double tau[3];
  ref.position[2] = ref.target[2] = 90.0 * SHIPSIM_DEG;
  shipsim_dp_controller_step(&c, eta, zero, &ref, zero, all, none, 0.1, tau);
  assert_true(tau[1] > 0.0 && fabs(tau[0]) < 1.0);
  /* preset: the next output equals the thrust in force */
  const double in_force[3] = {120e3, -40e3, 3e6};
  shipsim_dp_controller_preset(&c, eta, zero, &ref, zero, all, in_force);
  shipsim_dp_controller_step(&c, eta, zero, &ref, zero, all, none, 0.0, tau);
  for (int i = 0; i < 3; i++)
    assert_true(fabs(tau[i] - in_force[i]) < 1e-6 * fmax(1.0, fabs(in_force[i])));
}

/* Feed a console GNSS + gyro readings for the body origin at (n, e, psi), the gyro's rate
 * of turn `rate`. */
static void feed_turning(shipsim_dp_console *c, double t, double n, double e, double psi,
                         double rate)
{
  const double *r = c->model.gnss_antenna;
  shipsim_dp_console_gyro(c, t, SHIPSIM_QUALITY_NORMAL, psi, rate);
  shipsim_dp_console_mru(c, t, SHIPSIM_QUALITY_NORMAL, 0.0, 0.0);
  shipsim_dp_console_gnss(c, t, SHIPSIM_QUALITY_DIFFERENTIAL,
                          n + cos(psi) * r[0] - sin(psi) * r[1] + 1e-9 * t,
                          e + sin(psi) * r[0] + cos(psi) * r[1]);
}

/* The same with a gyro reading 0 rad/s (a noiseless gyro at rest). */
static void feed(shipsim_dp_console *c, double t, double n, double e, double psi)
{
  feed_turning(c, t, n, e, psi, 0.0);
}

/* A console on the OSV, fed the origin heading north at t = 0, then put in auto-position;
 * returns what set_mode returned. */
static int start_auto_position(shipsim_dp_console *c)
{
  shipsim_dp_console_init(c, &model, NULL, NULL, NULL, NULL);
  shipsim_dp_orders o;
  char why[160];
  feed(c, 0.0, 0.0, 0.0, 0.0);
  shipsim_dp_console_step(c, 0.0, 0.1, &o);
  return shipsim_dp_console_set_mode(c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why);
}

static void test_console_arming_and_gnss_tests(void **state)
{
  (void)state;
  shipsim_dp_console c;
  shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
  char why[160];
  assert_int_equal(shipsim_dp_console_set_mode(&c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why),
                   SHIPSIM_OK);
  assert_true(c.mode_pending);
  assert_int_equal(c.mode, SHIPSIM_DP_STANDBY);
  shipsim_dp_orders o;
  feed(&c, 0.0, 3.0, 4.0, 0.5);
  shipsim_dp_console_step(&c, 0.1, 0.1, &o);
  assert_int_equal(c.mode, SHIPSIM_DP_AUTO_POSITION);
  assert_true(o.command);
  assert_true(fabs(c.reference.target[0] - 3.0) < 1e-6 && fabs(c.reference.target[1] - 4.0) < 1e-6);
  /* a fix 30 m off the estimate is a jump: refused */
  shipsim_dp_console_gnss(&c, 0.2, SHIPSIM_QUALITY_DIFFERENTIAL, 33.0, 4.0);
  assert_true(c.gnss_rejected);
  /* a degraded one is refused; a good one accepted again */
  shipsim_dp_console_gnss(&c, 0.3, SHIPSIM_QUALITY_DEGRADED, 3.0, 4.0);
  assert_true(c.gnss_rejected);
  feed(&c, 0.4, 3.0, 4.0, 0.5);
  assert_false(c.gnss_rejected);
  /* the same fix again and again: frozen */
  for (int k = 0; k < 5; k++)
    shipsim_dp_console_gnss(&c, 0.5 + 0.5 * k, SHIPSIM_QUALITY_DIFFERENTIAL, 3.25, 4.25);
  assert_true(c.gnss_rejected);
}

/* A receiver that goes on sending fixes that are refused — frozen, or jumped off the
 * estimate — is as good as none: gnss_lost rises sensor_timeout after the last accepted
 * fix (not only the gnss_rejected warning), the position dead-reckons, and a good fix
 * is taken up again (reacquisition: the estimate put on it, a move back). */
static void test_console_refused_gnss_is_lost(void **state)
{
  (void)state;
  const double jump[2] = {0.0, 30.0};    /* frozen (no jump), then 30 m off */
  for (int k = 0; k < 2; k++) {
    shipsim_dp_console c;
    shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
    shipsim_dp_orders o;
    char why[160];
    double t = 0.0;
    for (; t < 2.0; t += 0.1) {
      feed(&c, t, 0.0, 0.0, 0.0);
      shipsim_dp_console_step(&c, t, 0.1, &o);
    }
    shipsim_dp_console_set_mode(&c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why);
    const double bad_from = t;
    const double *r = c.model.gnss_antenna;
    for (; t < 8.0; t += 0.1) {
      /* gyro and MRU fine; the GNSS at 2 Hz sends the same fix (frozen) or a jumped one
       * with its noise (so that it does not also look frozen) */
      shipsim_dp_console_gyro(&c, t, SHIPSIM_QUALITY_NORMAL, 0.0, 0.0);
      shipsim_dp_console_mru(&c, t, SHIPSIM_QUALITY_NORMAL, 0.0, 0.0);
      if (fmod(t + 1e-6, 0.5) < 0.05)
        shipsim_dp_console_gnss(&c, t, SHIPSIM_QUALITY_DIFFERENTIAL,
                                r[0] + jump[k] + (k == 1 ? 1e-3 * t : 0.0), r[1]);
      shipsim_dp_console_step(&c, t, 0.1, &o);
      /* not before sensor_timeout of bad fixes */
      if (t - bad_from < c.settings.sensor_timeout - 0.05)
        assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GNSS_LOST]);
    }
    /* the jumped fixes are refused at once, the frozen one from its 4th repeat (3.5 s);
     * 4.5 s later the last accepted one is past sensor_timeout: lost, dead reckoning */
    assert_true(c.gnss_rejected);
    assert_true(c.alarm_active[SHIPSIM_DP_ALARM_GNSS_LOST]);
    assert_true(c.position_lost);
    /* a good fix again (within the gate that has widened since the last accepted one) */
    feed(&c, t, 0.5, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    assert_false(c.gnss_rejected);
    assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GNSS_LOST]);
    assert_false(c.position_lost);
    assert_int_equal(c.mode, SHIPSIM_DP_MOVE);
    assert_true(fabs(c.observer.eta[0] - 0.5) < 0.05);
  }
}

/* A frozen gyro (the instructor's gyro_freeze: the last heading and rate of turn repeated,
 * quality normal) is refused from its 4th repeat with the gyro_rejected warning, the
 * heading dead-reckons, gyro_lost rises sensor_timeout after the last accepted reading,
 * and a live reading is taken up again. A gyro without noise on a vessel at rest (the
 * same heading at exactly 0 rad/s, as a vessel file with noise: 0 gives) is not frozen. */
static void test_console_frozen_gyro(void **state)
{
  (void)state;
  shipsim_dp_console c;
  shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
  shipsim_dp_orders o;
  char why[160];
  const double rate = 2e-4;          /* rad/s, with the noise a live gyro has */
  double t = 0.0;
  for (; t < 2.0; t += 0.1) {
    feed_turning(&c, t, 0.0, 0.0, 0.2 + rate * t, rate);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    assert_false(c.gyro_rejected);
  }
  shipsim_dp_console_set_mode(&c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why);
  const double frozen_from = t, psi = 0.2 + rate * t;
  unsigned repeats = 0;
  for (; t < 8.0; t += 0.1) {
    feed_turning(&c, t, 0.0, 0.0, psi, rate);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    repeats++;
    /* the first freeze_count - 1 readings cannot be told from live ones */
    assert_true(c.gyro_rejected == (repeats >= c.settings.freeze_count));
    assert_true(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_REJECTED] == c.gyro_rejected);
    if (t - frozen_from < c.settings.sensor_timeout - 0.05)
      assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
  }
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
  assert_true(c.heading_lost);
  /* the gyro lives again: accepted, taken up (reacquisition), the alarms clear */
  const double live = 0.21;
  feed_turning(&c, t, 0.0, 0.0, live, rate);
  shipsim_dp_console_step(&c, t, 0.1, &o);
  assert_false(c.gyro_rejected);
  assert_false(c.heading_lost);
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_REJECTED]);
  assert_int_equal(c.mode, SHIPSIM_DP_MOVE);
  assert_true(fabs(c.observer.eta[2] - live) < 1e-3);

  /* noiseless and at rest: the same heading at 0 rad/s for 10 s is a live reading */
  shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
  for (t = 0.0; t < 10.0; t += 0.1) {
    feed(&c, t, 0.0, 0.0, 0.3);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    assert_false(c.gyro_rejected);
    assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
    assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_REJECTED]);
  }
}

static void test_console_alarms(void **state)
{
  (void)state;
  shipsim_dp_console c;
  start_auto_position(&c);
  shipsim_dp_orders o;
  /* the estimate is pushed 4 m off (warning, not alarm), then 6 m (alarm) */
  c.observer.eta[0] = 4.0;
  shipsim_dp_console_step(&c, 0.1, 0.0, &o);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_POSITION_WARNING]);
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_POSITION]);
  c.observer.eta[0] = 6.0;
  shipsim_dp_console_step(&c, 0.2, 0.0, &o);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_POSITION]);
  /* hysteresis: 4.7 m still in alarm (clears below 90 % of 5 m) */
  c.observer.eta[0] = 4.7;
  shipsim_dp_console_step(&c, 0.3, 0.0, &o);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_POSITION]);
  c.observer.eta[0] = 0.0;
  shipsim_dp_console_step(&c, 0.4, 0.0, &o);
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_POSITION]);
  /* sensors silent for more than 3 s: lost */
  shipsim_dp_console_step(&c, 10.0, 0.0, &o);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_GNSS_LOST]);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_WIND_LOST]);
  shipsim_dp_console_server(&c, true);
  shipsim_dp_console_step(&c, 10.1, 0.0, &o);
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_SERVER_LOST]);
  unsigned raised = 0, cleared = 0;
  shipsim_dp_alarm_event e;
  while (shipsim_dp_console_take_event(&c, &e))
    e.active ? raised++ : cleared++;
  assert_true(raised >= 6 && cleared >= 2);
}

/* With no thruster in use every demand saturates: the warning rises after the 5 s of
 * saturation_time, and once the thrusters are back it stays until the demand has been met
 * for 5 s (off-delay), so a set working near its limit does not chatter. */
static void test_console_saturation_off_delay(void **state)
{
  (void)state;
  shipsim_dp_console c;
  start_auto_position(&c);
  shipsim_dp_orders o;
  for (unsigned j = 0; j < model.thruster_count; j++)
    shipsim_dp_console_set_thruster(&c, j, false);
  double t = 0.0;
  for (; t < 4.9; t += 0.1) {
    feed(&c, t, 1.0, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    assert_true(c.allocation.saturated && c.allocation.capacity_saturated);
    assert_false(c.alarm_active[SHIPSIM_DP_ALARM_SATURATION]);
  }
  for (; t < 6.0; t += 0.1) {
    feed(&c, t, 1.0, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
  }
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_SATURATION]);
  for (unsigned j = 0; j < model.thruster_count; j++)
    shipsim_dp_console_set_thruster(&c, j, true);
  /* the thrusters back, the demand is within their capacity again
   * (capacity_saturated, what the warning goes by; while the azimuths turn back
   * `saturated` may stay a little longer): count the demand as met from the last step
   * that was beyond capacity */
  const double back = t;
  double met_from = -1.0;
  bool cleared = false;
  for (; t < back + 15.0; t += 0.1) {
    feed(&c, t, 0.0, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    if (c.allocation.capacity_saturated)
      met_from = -1.0;
    else if (met_from < 0.0)
      met_from = t;
    const bool active = c.alarm_active[SHIPSIM_DP_ALARM_SATURATION];
    if (!active && !cleared) {
      /* it clears only when the demand has been met for the 5 s */
      assert_true(met_from >= 0.0 && t - met_from >= 4.95);
      cleared = true;
    }
    assert_false(cleared && active); /* and once cleared it stays so */
  }
  assert_true(cleared);
  assert_true(met_from >= 0.0 && met_from < back + 5.0);
  unsigned raised = 0;
  shipsim_dp_alarm_event e;
  while (shipsim_dp_console_take_event(&c, &e))
    raised += e.alarm == SHIPSIM_DP_ALARM_SATURATION && e.active;
  assert_int_equal(raised, 1);
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_SATURATION]);
}

/* The operator pushes the stick to 30 % ahead while both azimuths point astern: they
 * take 18 s to turn round at 10 deg/s, and meanwhile cannot give the surge at the angles
 * they have reached (allocation.saturated, which holds the integral) although the thrusters
 * are far from their capacity (capacity_saturated false): no saturation warning. The
 * same with all thrusters out is beyond capacity and warned of. */
static void test_console_turning_is_not_saturation(void **state)
{
  (void)state;
  shipsim_dp_console c;
  shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
  shipsim_dp_orders o;
  char why[160];
  double rpm[SHIPSIM_DP_MAX_THRUSTERS] = {0.0}, azimuth[SHIPSIM_DP_MAX_THRUSTERS] = {0.0};
  bool failed[SHIPSIM_DP_MAX_THRUSTERS] = {false};
  for (unsigned j = 0; j < model.thruster_count; j++)
    azimuth[j] = model.thrusters[j].kind == SHIPSIM_DP_AZIMUTH ? SHIPSIM_PI : SHIPSIM_PI / 2.0;
  assert_int_equal(shipsim_dp_console_set_mode(&c, SHIPSIM_DP_JOYSTICK, why, sizeof why),
                   SHIPSIM_OK);
  shipsim_dp_console_set_joystick(&c, 0.3, 0.0, 0.0);
  unsigned turning = 0;
  double t = 0.0;
  for (; t < 15.0; t += 0.1) {
    feed(&c, t, 0.0, 0.0, 0.0);
    /* the thrusters do what they were ordered (the azimuths at their rate limit) */
    shipsim_dp_console_feedback(&c, model.thruster_count, rpm, azimuth, failed);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    for (unsigned j = 0; j < model.thruster_count; j++) {
      rpm[j] = o.rpm[j];
      azimuth[j] = o.azimuth[j];
    }
    turning += c.allocation.saturated;
    assert_false(c.allocation.capacity_saturated);
    assert_false(c.alarm_active[SHIPSIM_DP_ALARM_SATURATION]);
  }
  /* they were short all the while they turned (the case the warning was raised for) */
  assert_true(turning > 100);
  for (unsigned j = 0; j < model.thruster_count; j++)
    shipsim_dp_console_set_thruster(&c, j, false);
  for (double end = t + 6.0; t < end; t += 0.1) {
    feed(&c, t, 0.0, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    assert_true(c.allocation.saturated && c.allocation.capacity_saturated);
  }
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_SATURATION]);
}

/* Out of command (the instructor took the thrusters) an active mode raises no_control and
 * holds its integral; back in command the first demand is the thrust in force (bumpless)
 * and auto-position travels back to its setpoint. */
static void test_console_out_of_command(void **state)
{
  (void)state;
  shipsim_dp_console c;
  assert_int_equal(start_auto_position(&c), SHIPSIM_OK);
  shipsim_dp_orders o;
  double t = 0.1;
  for (; t < 5.0; t += 0.1) {
    feed(&c, t, 0.0, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
  }
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_NO_CONTROL]);
  shipsim_dp_console_command(&c, false);
  double held[3];
  memcpy(held, c.controller.integral, sizeof held);
  for (; t < 20.0; t += 0.1) {   /* the vessel is pushed 3 m north meanwhile */
    feed(&c, t, 3.0 * (t - 5.0) / 15.0, 0.0, 0.0);
    shipsim_dp_console_step(&c, t, 0.1, &o);
  }
  assert_true(c.alarm_active[SHIPSIM_DP_ALARM_NO_CONTROL]);
  for (int i = 0; i < 3; i++)
    assert_true(c.controller.integral[i] == held[i]);
  /* the thrusters were giving 50 kN ahead from the other station's orders */
  double rpm[SHIPSIM_DP_MAX_THRUSTERS] = {0}, azimuth[SHIPSIM_DP_MAX_THRUSTERS] = {0};
  bool failed[SHIPSIM_DP_MAX_THRUSTERS] = {false};
  unsigned azimuth_index = 0;
  for (unsigned j = 0; j < model.thruster_count; j++)
    if (model.thrusters[j].kind == SHIPSIM_DP_AZIMUTH)
      azimuth_index = j;
  const shipsim_dp_thruster *az = &model.thrusters[azimuth_index];
  double lo = 0.0, hi = az->max_rpm;   /* the rpm that gives 50 kN */
  for (int k = 0; k < 60; k++) {
    const double mid = 0.5 * (lo + hi);
    if (shipsim_dp_rpm_to_thrust(az, mid) < 50e3)
      lo = mid;
    else
      hi = mid;
  }
  rpm[azimuth_index] = lo;
  shipsim_dp_console_feedback(&c, model.thruster_count, rpm, azimuth, failed);
  shipsim_dp_console_command(&c, true);
  /* (one azimuth pointing ahead, off the centreline: its moment too) */
  assert_true(fabs(c.tau[0] - 50e3) < 1.0 && fabs(c.tau[1]) < 1.0 &&
              fabs(c.tau[2] + az->y * 50e3) < 1.0);
  assert_int_equal(c.mode, SHIPSIM_DP_MOVE);   /* back to the setpoint it kept */
  feed(&c, t, 3.0, 0.0, 0.0);
  shipsim_dp_console_step(&c, t, 0.1, &o);
  assert_false(c.alarm_active[SHIPSIM_DP_ALARM_NO_CONTROL]);
  /* the first demand continues from the thrust in force: within 10 % of one azimuth */
  assert_true(fabs(c.tau[0] - 50e3) < 0.1 * az->max_thrust);
  assert_true(fabs(c.reference.target[0]) < 1e-9);
}

/* A gyro that jumps 10 deg: refused (gyro_rejected), alarmed as lost after 3 s while the
 * heading dead-reckons, taken once the gate has widened to it (5 + 0.5 deg/s: 10 s); a
 * small real change is taken at once. */
static void test_console_gyro_jump(void **state)
{
  (void)state;
  shipsim_dp_console c;
  shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
  shipsim_dp_orders o;
  char why[160];
  double t = 0.0;
  for (; t < 30.0; t += 0.1) {
    feed(&c, t, 0.0, 0.0, 1e-6 * t);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    if (t < 0.05)
      shipsim_dp_console_set_mode(&c, SHIPSIM_DP_AUTO_POSITION, why, sizeof why);
  }
  assert_false(c.gyro_rejected);
  const double jumped = 10.0 * SHIPSIM_DEG;
  const double start = t;
  bool lost_seen = false, taken = false;
  double taken_after = -1.0;
  for (; t < start + 20.0; t += 0.1) {
    const double psi = jumped + 1e-6 * t;
    feed(&c, t, 0.0, 0.0, psi);
    shipsim_dp_console_step(&c, t, 0.1, &o);
    if (t - start < 2.9) {
      assert_true(c.gyro_rejected);
      assert_false(c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST]);
      assert_true(fabs(c.observer.eta[2]) < 1.0 * SHIPSIM_DEG);   /* dead reckoning */
    }
    lost_seen |= c.alarm_active[SHIPSIM_DP_ALARM_GYRO_LOST];
    if (!taken && !c.gyro_rejected) {
      taken = true;
      taken_after = t - start;
    }
  }
  assert_true(lost_seen);
  assert_true(taken && taken_after > 8.0 && taken_after < 12.0);
  /* a 1 deg change is inside the gate: taken at once */
  const double psi = c.observer.eta[2] + 1.0 * SHIPSIM_DEG;
  feed(&c, t, 0.0, 0.0, psi);
  assert_false(c.gyro_rejected);
}

static void test_protocol(void **state)
{
  (void)state;
  shipsim_dp_command cmd;
  char error[200];
  assert_int_equal(shipsim_dp_command_parse("mode auto-position", &cmd, error, sizeof error), SHIPSIM_OK);
  assert_int_equal(cmd.verb, SHIPSIM_DP_VERB_MODE);
  assert_int_equal(cmd.mode, SHIPSIM_DP_AUTO_POSITION);
  assert_int_equal(shipsim_dp_command_parse("at 120.5 move 10 -2", &cmd, error, sizeof error), SHIPSIM_OK);
  assert_true(cmd.scheduled && cmd.at == 120.5 && cmd.verb == SHIPSIM_DP_VERB_MOVE);
  assert_true(cmd.value[0] == 10.0 && cmd.value[1] == -2.0);
  assert_int_equal(shipsim_dp_command_parse("joystick 0.5 0 -0.25", &cmd, error, sizeof error), SHIPSIM_OK);
  assert_int_equal(shipsim_dp_command_parse("thruster 3 off", &cmd, error, sizeof error), SHIPSIM_OK);
  assert_true(cmd.index == 3 && !cmd.on);
  assert_int_equal(shipsim_dp_command_parse("limits heading 2 4", &cmd, error, sizeof error), SHIPSIM_OK);
  assert_int_equal(shipsim_dp_command_parse("# a comment", &cmd, error, sizeof error), SHIPSIM_OK);
  assert_int_equal(cmd.verb, SHIPSIM_DP_VERB_NONE);
  const char *bad[] = {"mode sideways", "joystick 2 0 0", "move 1", "heading north",
                       "limits position 5 3", "thruster 1 maybe", "fly", "at -1 status"};
  for (unsigned k = 0; k < sizeof bad / sizeof bad[0]; k++)
    assert_int_equal(shipsim_dp_command_parse(bad[k], &cmd, error, sizeof error), SHIPSIM_E_INVALID);
  shipsim_dp_console c;
  shipsim_dp_console_init(&c, &model, NULL, NULL, NULL, NULL);
  shipsim_dp_command_parse("setpoint 1 2 3", &cmd, error, sizeof error);
  char reply[200];
  assert_int_equal(shipsim_dp_command_apply(&c, &cmd, reply, sizeof reply), SHIPSIM_E_STATE);
  char json[4096];
  shipsim_dp_status_json(&c, json, sizeof json);
  assert_non_null(strstr(json, "\"mode\": \"standby\""));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_observer_wave_filter),
      cmocka_unit_test(test_observer_bias_and_dead_reckoning),
      cmocka_unit_test(test_reference_model),
      cmocka_unit_test(test_controller_and_preset),
      cmocka_unit_test(test_console_arming_and_gnss_tests),
      cmocka_unit_test(test_console_refused_gnss_is_lost),
      cmocka_unit_test(test_console_frozen_gyro),
      cmocka_unit_test(test_console_alarms),
      cmocka_unit_test(test_console_saturation_off_delay),
      cmocka_unit_test(test_console_turning_is_not_saturation),
      cmocka_unit_test(test_console_out_of_command),
      cmocka_unit_test(test_console_gyro_jump),
      cmocka_unit_test(test_protocol),
  };
  return cmocka_run_group_tests(tests, load, unload);
}
