/*
 * dp_console.c — sensor intake, modes and the control step of the DP console
 * (shipsim/dp_console.h). The alarms are in dp_alarms.c.
 *
 * Measurements:
 *   position of the body origin from the antenna: p = y_antenna - [R(phi, theta, psi) r]_ne
 *   (roll and pitch from the MRU when it is valid, else 0; psi from the gyro) — a 20 m
 *   mast at 2 deg of roll moves the antenna 0.7 m;
 *   a GNSS fix is rejected when its quality is INVALID or DEGRADED, when it repeats
 *   exactly freeze_count times (a live receiver's noise never does: frozen output), or
 *   when it lies farther than gate = gnss_gate + 0.1 m/s x (time since the last accepted
 *   fix) from the observer's prediction (a jump; the gate widens so that dead reckoning
 *   that has drifted accepts a good fix again);
 *   a gyro reading is refused when its quality is INVALID or DEGRADED, or when the same
 *   heading and rate of turn repeat exactly freeze_count times (frozen; not at a rate of
 *   exactly 0, which a gyro configured without noise gives for real at rest), or when it
 *   lies farther than gyro_gate + 0.5 deg/s x (time since the last accepted one) from the
 *   observer's heading (a jump);
 *   a reading counts for gnss_hold / gyro_hold seconds (zero-order hold between fixes);
 *   after that its channel dead-reckons, after sensor_timeout without an accepted reading
 *   (none came, or all were refused) it is alarmed as lost; when
 *   it returns the estimate is put on it and the reference brings the vessel back
 *   (reacquire()).
 * Force the observer sees: tau = B(alpha_fb) K n_fb |n_fb| from the thrusters' rpm and
 * azimuth feedback (as a DP system computes it from its thruster feedback; else the last
 * demand) plus the wind load estimated from the wind sensor (a measured disturbance, so
 * that the bias is left with current and wave drift, and dead reckoning does not take the
 * feed-forward that counters a gust for a push).
 * Wind feed-forward: the model's wind load at the apparent wind, low-passed with
 * wind_filter_time.
 */
#include "shipsim/dp_console.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dp_internal.h"
#include "shipsim/scalar_math.h"
#include "shipsim/vector3.h"

#define GATE_GROWTH 0.1     /* m per s since the last accepted fix */
#define GYRO_GATE_GROWTH (0.5 * SHIPSIM_DEG)   /* rad per s since the last accepted heading */

void shipsim_dp_settings_default(shipsim_dp_settings *s)
{
  s->position_warning = 3.0;
  s->position_alarm = 5.0;
  s->heading_warning = 3.0 * SHIPSIM_DEG;
  s->heading_alarm = 5.0 * SHIPSIM_DEG;
  s->gnss_hold = 1.0;
  s->gyro_hold = 0.5;
  s->sensor_timeout = 3.0;
  s->saturation_time = 5.0;
  s->gnss_gate = 10.0;
  s->gyro_gate = 5.0 * SHIPSIM_DEG;
  s->freeze_count = 4;
  s->joystick_ramp = 5.0;
  s->wind_filter_time = 2.0;
  s->arrival_distance = 0.2;
  s->arrival_heading = 0.2 * SHIPSIM_DEG;
}

void shipsim_dp_console_init(shipsim_dp_console *c, const shipsim_dp_model *model,
                             const shipsim_dp_settings *settings,
                             const shipsim_dp_controller_gains *controller,
                             const shipsim_dp_reference_limits *reference,
                             const shipsim_dp_observer_gains *observer)
{
  memset(c, 0, sizeof *c);
  c->model = *model;
  if (settings != NULL)
    c->settings = *settings;
  else
    shipsim_dp_settings_default(&c->settings);
  shipsim_dp_observer_init(&c->observer, model, observer);
  shipsim_dp_controller_init(&c->controller, model, controller);
  if (reference != NULL)
    c->reference.limits = *reference;
  else
    shipsim_dp_reference_limits_default(&c->reference.limits);
  c->mode = SHIPSIM_DP_STANDBY;
  c->gnss_time = c->gyro_time = c->mru_time = c->wind_time = -1e9;
  c->started = -1e9;
  c->saturated_since = -1.0;
  c->in_command = true;
  c->met_since = -1.0;
  c->gnss_last_north = c->gnss_last_east = NAN;
  c->gyro_last_heading = c->gyro_last_rate = NAN;
}

static bool usable(shipsim_sensor_quality q)
{
  return q != SHIPSIM_QUALITY_INVALID && q != SHIPSIM_QUALITY_DEGRADED;
}

/* The measured position of the body origin from an antenna fix. */
static void origin_from_antenna(const shipsim_dp_console *c, double north, double east,
                                double out[2])
{
  const double *r = c->model.gnss_antenna;
  const double psi = c->time - c->gyro_time < c->settings.gyro_hold ? c->heading
                                                                    : c->observer.eta[2];
  const bool mru = c->time - c->mru_time < c->settings.gyro_hold;
  const double phi = mru ? c->roll : 0.0, theta = mru ? c->pitch : 0.0;
  double rotation[9], offset[3];
  shipsim_rotation_zyx(phi, theta, psi, rotation);
  shipsim_mat3_vec(rotation, r, offset);
  out[0] = north - offset[0];
  out[1] = east - offset[1];
}

void shipsim_dp_console_gnss(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                             double north, double east)
{
  const bool finite = isfinite(north) && isfinite(east);
  if (!finite || q == SHIPSIM_QUALITY_INVALID) {
    c->gnss_same = 0;
    return;
  }
  if (north == c->gnss_last_north && east == c->gnss_last_east)
    c->gnss_same++;
  else
    c->gnss_same = 0;
  c->gnss_last_north = north;
  c->gnss_last_east = east;
  bool reject = !usable(q) || c->gnss_same + 1 >= c->settings.freeze_count;
  if (!reject && c->observer.initialised) {
    double p[2];
    origin_from_antenna(c, north, east, p);
    const double predicted_n = c->observer.eta[0] + c->observer.xi[3];
    const double predicted_e = c->observer.eta[1] + c->observer.xi[4];
    const double gate = c->settings.gnss_gate + GATE_GROWTH * (time - c->gnss_time);
    if (hypot(p[0] - predicted_n, p[1] - predicted_e) > gate)
      reject = true;
  }
  c->gnss_rejected = reject;
  /* a refused fix does not count as a reading: gnss_time (the last accepted one) is what
   * the gate widens with, what dead reckoning and reacquisition go by and what gnss_lost
   * is raised on, so a receiver that goes on sending frozen or jumped fixes is alarmed as
   * lost after sensor_timeout as one that sends nothing */
  if (reject)
    return;
  c->gnss_north = north;
  c->gnss_east = east;
  c->gnss_time = time;
}

void shipsim_dp_console_gyro(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                             double heading, double rate_of_turn)
{
  if (!isfinite(heading) || q == SHIPSIM_QUALITY_INVALID) {
    c->gyro_same = 0;
    return;
  }
  const double rate = isfinite(rate_of_turn) ? rate_of_turn : 0.0;
  /* Frozen output, as for the GNSS: the same heading AND rate of turn freeze_count times
   * in a row (a frozen gyro repeats its last reading with its quality normal; a live
   * one's noise never repeats exactly, in either). Except at a rate of exactly zero: the
   * noise of a vessel file may be set to 0 (sensors: noise, rate_noise), and such a gyro
   * on a vessel at rest repeats (heading, 0) for real. A gyro that freezes while it reads
   * exactly 0 rad/s is therefore not detected; with any rate noise configured that
   * reading has probability zero. */
  if (heading == c->gyro_last_heading && rate == c->gyro_last_rate && rate != 0.0)
    c->gyro_same++;
  else
    c->gyro_same = 0;
  c->gyro_last_heading = heading;
  c->gyro_last_rate = rate;
  /* refused readings do not count: the heading dead-reckons after gyro_hold and gyro_lost
   * rises sensor_timeout after the last accepted one */
  c->gyro_rejected = !usable(q) || c->gyro_same + 1 >= c->settings.freeze_count;
  /* a jump, as for the GNSS: a heading farther from the estimate (low-frequency plus wave
   * yaw) than gyro_gate + 0.5 deg/s x (time since the last accepted one) is refused. A
   * single gyro cannot tell a jump from a real turn that fast, so after sensor_timeout it
   * is alarmed as lost and, once the gate has widened to it, taken (gyro_lost tells the
   * operator to check it against the magnetic compass) */
  if (!c->gyro_rejected && c->observer.initialised) {
    const double predicted = c->observer.eta[2] + c->observer.xi[5];
    const double gate = c->settings.gyro_gate + GYRO_GATE_GROWTH * (time - c->gyro_time);
    if (fabs(shipsim_wrap_pi(heading - predicted)) > gate)
      c->gyro_rejected = true;
  }
  if (c->gyro_rejected)
    return;
  c->heading = heading;
  c->rate_of_turn = rate;
  c->gyro_time = time;
}

void shipsim_dp_console_mru(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                            double roll, double pitch)
{
  if (!usable(q) || !isfinite(roll) || !isfinite(pitch))
    return;
  c->roll = roll;
  c->pitch = pitch;
  c->mru_time = time;
}

void shipsim_dp_console_wind(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                             double apparent_speed, double apparent_direction)
{
  if (!usable(q) || !isfinite(apparent_speed) || !isfinite(apparent_direction))
    return;
  c->wind_speed = apparent_speed;
  c->wind_direction = apparent_direction;
  c->wind_time = time;
}

void shipsim_dp_console_sample(shipsim_dp_console *c, const shipsim_sensor_sample *s)
{
  const double t = (double)s->time_ns * 1e-9;
  switch (s->kind) {
  case SHIPSIM_SENSOR_GNSS:
    shipsim_dp_console_gnss(c, t, s->quality, s->value.gnss.north, s->value.gnss.east);
    return;
  case SHIPSIM_SENSOR_GYRO:
    shipsim_dp_console_gyro(c, t, s->quality, s->value.gyro.heading, s->value.gyro.rate_of_turn);
    return;
  case SHIPSIM_SENSOR_MRU:
    shipsim_dp_console_mru(c, t, s->quality, s->value.mru.roll, s->value.mru.pitch);
    return;
  case SHIPSIM_SENSOR_WIND:
  case SHIPSIM_SENSOR_KIND_COUNT:
    shipsim_dp_console_wind(c, t, s->quality, s->value.wind.apparent_speed,
                            s->value.wind.apparent_direction);
    return;
  }
}

void shipsim_dp_console_feedback(shipsim_dp_console *c, unsigned count, const double rpm[],
                                 const double azimuth[], const bool failed[])
{
  for (unsigned i = 0; i < count && i < c->model.thruster_count; i++) {
    c->feedback_rpm[i] = rpm[i];
    c->feedback_azimuth[i] = azimuth[i];
    c->feedback_failed[i] = failed[i];
  }
  c->have_feedback = true;
}

void shipsim_dp_console_server(shipsim_dp_console *c, bool silent)
{
  c->server_silent = silent;
}


void shipsim_dp_console_set_thruster(shipsim_dp_console *c, unsigned i, bool in_use)
{
  if (i < SHIPSIM_DP_MAX_THRUSTERS)
    c->operator_off[i] = !in_use;
}

void shipsim_dp_console_set_joystick(shipsim_dp_console *c, double surge, double sway,
                                     double yaw)
{
  const double in[3] = {surge, sway, yaw};
  for (int i = 0; i < 3; i++)
    c->joystick[i] = !isfinite(in[i]) ? 0.0 : (in[i] > 1.0 ? 1.0 : (in[i] < -1.0 ? -1.0 : in[i]));
}

static bool has_estimate(const shipsim_dp_console *c)
{
  return c->observer.initialised;
}

/* The DOFs the controller holds in a mode. */
static void active_dofs(shipsim_dp_mode mode, bool active[3])
{
  const bool pos = mode == SHIPSIM_DP_AUTO_POSITION || mode == SHIPSIM_DP_MOVE;
  active[0] = active[1] = pos;
  active[2] = pos || mode == SHIPSIM_DP_AUTO_HEADING;
}

static void joystick_tau(const shipsim_dp_console *c, double tau[3])
{
  for (int i = 0; i < 3; i++)
    tau[i] = c->joystick[i] * c->controller.capacity[i];
}

int shipsim_dp_console_set_mode(shipsim_dp_console *c, shipsim_dp_mode mode, char *why,
                                unsigned why_size)
{
  const shipsim_dp_mode old = c->mode;
  if (mode == old)
    return SHIPSIM_OK;
  bool was[3], now[3];
  active_dofs(old, was);
  active_dofs(mode, now);
  if ((now[0] || now[2]) && !has_estimate(c)) {
    /* armed: engaged at the first step with an estimate */
    c->pending_mode = mode;
    c->mode_pending = true;
    snprintf(why, why_size, "%s armed: waiting for a GNSS fix and a heading",
             shipsim_dp_mode_name(mode));
    return SHIPSIM_OK;
  }
  c->mode_pending = false;
  if (mode == SHIPSIM_DP_MOVE) {
    snprintf(why, why_size, "give a setpoint in auto-position to move");
    return SHIPSIM_E_STATE;
  }
  const double *eta = c->observer.eta, *nu = c->observer.nu;
  /* the reference starts where the vessel is and as it moves (so the derivative term does
   * not see a jump), then brings it to rest on the setpoint; DOFs already held keep their
   * path */
  const double moving[3] = {cos(eta[2]) * nu[0] - sin(eta[2]) * nu[1],
                            sin(eta[2]) * nu[0] + cos(eta[2]) * nu[1], nu[2]};
  for (int i = 0; i < 3; i++) {
    if (now[i] && !was[i]) {
      /* with x_d'' = -omega x_d' the reference model starts with no jerk: its output
       * then changes smoothly from the first step (the integral takes up the rest) */
      const double w = c->reference.limits.omega[i], a_max = c->reference.limits.max_acceleration[i];
      const double a = -w * moving[i];
      c->reference.target[i] = c->reference.position[i] = eta[i];
      c->reference.velocity[i] = moving[i];
      c->reference.acceleration[i] = a > a_max ? a_max : (a < -a_max ? -a_max : a);
    }
  }
  bool newly[3];
  for (int i = 0; i < 3; i++)
    newly[i] = now[i] && !was[i];
  if (newly[0] || newly[1] || newly[2])
    shipsim_dp_controller_preset(&c->controller, eta, nu, &c->reference, c->wind_load, newly,
                                 c->tau);
  if (!now[0] || !now[2]) {
    memcpy(c->ramp_from, c->tau, sizeof c->ramp_from);
    c->ramp_start = c->time;
  }
  c->mode = mode;
  return SHIPSIM_OK;
}

int shipsim_dp_console_set_setpoint(shipsim_dp_console *c, double north, double east,
                                    double heading, char *why, unsigned why_size)
{
  if (!isfinite(north) || !isfinite(east) || !isfinite(heading)) {
    snprintf(why, why_size, "the setpoint must be finite");
    return SHIPSIM_E_RANGE;
  }
  if (c->mode == SHIPSIM_DP_AUTO_HEADING) {
    c->reference.target[2] = shipsim_wrap_pi(heading);
    return SHIPSIM_OK;
  }
  if (c->mode != SHIPSIM_DP_AUTO_POSITION && c->mode != SHIPSIM_DP_MOVE) {
    snprintf(why, why_size, "a setpoint is for auto-position or auto-heading (now %s)",
             shipsim_dp_mode_name(c->mode));
    return SHIPSIM_E_STATE;
  }
  c->reference.target[0] = north;
  c->reference.target[1] = east;
  c->reference.target[2] = shipsim_wrap_pi(heading);
  c->mode = SHIPSIM_DP_MOVE;
  return SHIPSIM_OK;
}

/* tau the thrusters gave, from their feedback (or the last demand). */
static void applied_tau(const shipsim_dp_console *c, double tau[3])
{
  if (!c->have_feedback) {
    memcpy(tau, c->tau, 3 * sizeof *tau);
    return;
  }
  tau[0] = tau[1] = tau[2] = 0.0;
  for (unsigned j = 0; j < c->model.thruster_count; j++) {
    const shipsim_dp_thruster *t = &c->model.thrusters[j];
    if (c->feedback_failed[j])
      continue;
    const double thrust = shipsim_dp_rpm_to_thrust(t, c->feedback_rpm[j]);
    const double a = t->kind == SHIPSIM_DP_AZIMUTH ? c->feedback_azimuth[j]
                     : t->kind == SHIPSIM_DP_TUNNEL ? SHIPSIM_PI / 2.0 : 0.0;
    tau[0] += thrust * cos(a);
    tau[1] += thrust * sin(a);
    tau[2] += thrust * (t->x * sin(a) - t->y * cos(a));
  }
}

void shipsim_dp_console_command(shipsim_dp_console *c, bool in_command)
{
  const bool regained = in_command && !c->in_command;
  c->in_command = in_command;
  if (!regained || !c->observer.initialised)
    return;
  bool active[3];
  active_dofs(c->mode, active);
  if (!active[0] && !active[2])
    return;
  /* as on reacquiring a sensor: the reference restarts at the vessel, moving as it moves,
   * and travels back to the target; the integral takes up the thrust in force */
  const double *eta = c->observer.eta, *nu = c->observer.nu;
  const double moving[3] = {cos(eta[2]) * nu[0] - sin(eta[2]) * nu[1],
                            sin(eta[2]) * nu[0] + cos(eta[2]) * nu[1], nu[2]};
  for (int i = 0; i < 3; i++) {
    if (!active[i])
      continue;
    c->reference.position[i] = eta[i];
    c->reference.velocity[i] = moving[i];
    c->reference.acceleration[i] = 0.0;
  }
  double in_force[3];
  applied_tau(c, in_force);
  shipsim_dp_controller_preset(&c->controller, eta, nu, &c->reference, c->wind_load, active,
                               in_force);
  memcpy(c->tau, in_force, sizeof c->tau);
  if (c->mode == SHIPSIM_DP_AUTO_POSITION)
    c->mode = SHIPSIM_DP_MOVE;
}

static void update_wind(shipsim_dp_console *c, double dt)
{
  double target[3] = {0.0, 0.0, 0.0};
  if (c->time - c->wind_time < c->settings.sensor_timeout)
    shipsim_dp_wind_load(&c->model, c->wind_speed, c->wind_direction, target);
  const double a = c->settings.wind_filter_time > 0.0
                       ? 1.0 - exp(-dt / c->settings.wind_filter_time) : 1.0;
  for (int i = 0; i < 3; i++)
    c->wind_load[i] += a * (target[i] - c->wind_load[i]);
}

/* Measurements for the observer now: y (body origin NED, heading) and which count. */
static void measurement(shipsim_dp_console *c, double y[3], bool valid[3])
{
  const bool gyro = c->time - c->gyro_time < c->settings.gyro_hold;
  const bool gnss = c->time - c->gnss_time < c->settings.gnss_hold;
  double p[2] = {0.0, 0.0};
  if (gnss)
    origin_from_antenna(c, c->gnss_north, c->gnss_east, p);
  y[0] = p[0];
  y[1] = p[1];
  y[2] = gyro ? c->heading : 0.0;
  valid[0] = valid[1] = gnss;
  valid[2] = gyro;
}

/*
 * A position or heading reference that returns after a loss (dead reckoning for longer
 * than sensor_timeout) is taken up without a kick: the estimate is put on the new fix
 * (velocity and bias kept, the wave states cleared) and, in the auto modes, the reference
 * starts from there too and travels back to the setpoint at its speed limit (a MOVE).
 * Fed through the observer instead, a dead-reckoning error of a few metres would drive
 * the velocity estimate and the derivative term hard and the vessel would overshoot.
 */
static void reacquire(shipsim_dp_console *c, const double y[3], const bool valid[3])
{
  const bool position = valid[0] && c->position_lost;
  const bool heading = valid[2] && c->heading_lost;
  c->position_lost = !valid[0] && c->time - c->gnss_time > c->settings.sensor_timeout;
  c->heading_lost = !valid[2] && c->time - c->gyro_time > c->settings.sensor_timeout;
  if (!position && !heading)
    return;
  bool active[3];
  active_dofs(c->mode, active);
  for (int i = 0; i < 3; i++) {
    if (!(i < 2 ? position : heading))
      continue;
    c->observer.eta[i] = y[i];
    c->observer.xi[i] = c->observer.xi[3 + i] = 0.0;
    if (active[i]) {
      c->reference.position[i] = y[i];
      c->reference.velocity[i] = c->reference.acceleration[i] = 0.0;
    }
  }
  if (c->mode == SHIPSIM_DP_AUTO_POSITION)
    c->mode = SHIPSIM_DP_MOVE;
}

void shipsim_dp_console_step(shipsim_dp_console *c, double time, double dt,
                             shipsim_dp_orders *orders)
{
  if (c->started < -1e8)
    c->started = time;
  c->time = time;
  for (unsigned j = 0; j < c->model.thruster_count; j++)
    c->model.thrusters[j].available = !c->feedback_failed[j] && !c->operator_off[j];

  double y[3];
  bool valid[3];
  measurement(c, y, valid);
  if (!c->observer.initialised) {
    if (valid[0] && valid[2]) {
      shipsim_dp_observer_set(&c->observer, y);
      if (c->mode_pending) {
        char why[160];
        shipsim_dp_console_set_mode(c, c->pending_mode, why, sizeof why);
      }
    }
  } else {
    reacquire(c, y, valid);
    /* the observer's model gets the thrust and the wind load the wind sensor tells of (a
     * measured disturbance): otherwise, dead reckoning, it would take the feed-forward
     * thrust that holds her against a gust for a push and see her move */
    update_wind(c, dt);
    double tau_applied[3];
    applied_tau(c, tau_applied);
    for (int i = 0; i < 3; i++)
      tau_applied[i] += c->wind_load[i];
    shipsim_dp_observer_step(&c->observer, dt, y, valid, tau_applied);
  }
  if (!c->observer.initialised)
    update_wind(c, dt);

  bool active[3];
  active_dofs(c->mode, active);
  if (c->mode == SHIPSIM_DP_AUTO_HEADING) {
    /* surge and sway are the operator's: the reference follows the vessel there */
    for (int i = 0; i < 2; i++) {
      c->reference.target[i] = c->reference.position[i] = c->observer.eta[i];
      c->reference.velocity[i] = c->reference.acceleration[i] = 0.0;
    }
  }
  if (active[2])
    shipsim_dp_reference_step(&c->reference, dt);

  double tau[3] = {0.0, 0.0, 0.0};
  if (active[0] || active[2]) {
    bool saturated[3];
    for (int i = 0; i < 3; i++)
      saturated[i] = !c->in_command ||   /* nothing it orders is given: hold the integral */
                     (c->allocation.saturated &&
                      fabs(c->allocation.shortfall[i]) > 0.01 * c->controller.capacity[i]);
    shipsim_dp_controller_step(&c->controller, c->observer.eta, c->observer.nu, &c->reference,
                               c->wind_load, active, saturated, dt, tau);
  }
  double joy[3];
  joystick_tau(c, joy);
  const double ramp = c->settings.joystick_ramp > 0.0
                          ? 1.0 - (time - c->ramp_start) / c->settings.joystick_ramp : 0.0;
  for (int i = 0; i < 3; i++) {
    if (active[i] || c->mode == SHIPSIM_DP_STANDBY)
      continue;
    tau[i] = joy[i] + (ramp > 0.0 ? ramp * (c->ramp_from[i] - joy[i]) : 0.0);
  }
  if (c->mode == SHIPSIM_DP_STANDBY)
    tau[0] = tau[1] = tau[2] = 0.0;
  memcpy(c->tau, tau, sizeof c->tau);

  double now[SHIPSIM_DP_MAX_THRUSTERS];
  for (unsigned j = 0; j < c->model.thruster_count; j++)
    now[j] = c->have_feedback ? c->feedback_azimuth[j] : c->allocation.azimuth[j];
  shipsim_dp_allocate(&c->model, tau, now, dt, &c->allocation);

  if (c->mode == SHIPSIM_DP_MOVE) {
    const double d = hypot(c->reference.target[0] - c->reference.position[0],
                           c->reference.target[1] - c->reference.position[1]);
    const double h = fabs(shipsim_wrap_pi(c->reference.target[2] - c->reference.position[2]));
    const double v = hypot(c->reference.velocity[0], c->reference.velocity[1]);
    if (d < c->settings.arrival_distance && h < c->settings.arrival_heading && v < 0.01)
      c->mode = SHIPSIM_DP_AUTO_POSITION;
  }
  shipsim__dp_alarms_update(c);

  memset(orders, 0, sizeof *orders);
  orders->command = c->mode != SHIPSIM_DP_STANDBY;
  orders->count = c->model.thruster_count;
  for (unsigned j = 0; j < c->model.thruster_count; j++) {
    orders->rpm[j] = c->allocation.rpm[j];
    orders->azimuth[j] = c->allocation.azimuth[j];
  }
}

void shipsim_dp_console_deviation(const shipsim_dp_console *c, double *distance, double *heading)
{
  *distance = hypot(c->observer.eta[0] - c->reference.position[0],
                    c->observer.eta[1] - c->reference.position[1]);
  *heading = shipsim_wrap_pi(c->observer.eta[2] - c->reference.position[2]);
}

static const char *const mode_names[] = {"standby", "joystick", "auto-heading",
                                         "auto-position", "move"};

const char *shipsim_dp_mode_name(shipsim_dp_mode mode)
{
  return (unsigned)mode <= SHIPSIM_DP_MOVE ? mode_names[mode] : "?";
}

int shipsim_dp_mode_parse(const char *text)
{
  for (int i = 0; i <= (int)SHIPSIM_DP_MOVE; i++)
    if (strcmp(text, mode_names[i]) == 0)
      return i;
  return -1;
}
