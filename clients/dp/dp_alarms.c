/*
 * dp_alarms.c — the DP console's alarms (shipsim/dp_console.h): each is raised when its
 * condition starts and cleared when it ends, and every change is queued as an event.
 *
 *   alarm              raised when                                       kind
 *   position_warning   deviation from the reference > position_warning  warning
 *   position           deviation > position_alarm                        alarm
 *   heading_warning    |heading deviation| > heading_warning             warning
 *   heading            |heading deviation| > heading_alarm               alarm
 *   saturation         the demand is beyond the thrusters' capacity      warning
 *                      (allocation.capacity_saturated: not while azimuths
 *                      only turn) for more than saturation_time; clears
 *                      when it has been within capacity
 *                      for saturation_time again (an off-delay, so that a
 *                      thruster set working near its limit does not
 *                      raise and clear the warning every few seconds:
 *                      ISA-18.2 / IEC 62682 alarm chatter)
 *   gnss_lost          no accepted GNSS fix for sensor_timeout (none     alarm
 *                      came, or every one was refused)
 *   gnss_rejected      the last GNSS reading was refused (degraded,      warning
 *                      frozen, or off the estimate by more than the gate)
 *   gyro_lost          no accepted heading for sensor_timeout (none      alarm
 *                      came, or every one was refused)
 *   gyro_rejected      the last gyro reading was refused (degraded, or   warning
 *                      frozen: heading and rate repeated exactly)
 *   wind_lost          no valid wind reading for sensor_timeout          warning
 *   mru_lost           no valid MRU reading for sensor_timeout           warning
 *   thruster_failed    a thruster reports failure                        alarm
 *   server_lost        the server's state no longer arrives              alarm
 *   no_control         an active mode, but another station (or nobody)   alarm
 *                      holds the thrusters: no orders are given
 * Deviation alarms apply in the modes that hold them (position: auto-position and move;
 * heading: those and auto-heading) and clear at 90 % of their limit (hysteresis).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dp_internal.h"
#include "shipsim/scalar_math.h"

#define HYSTERESIS 0.9

static const char *const names[SHIPSIM_DP_ALARM_COUNT] = {
    "position_warning", "position", "heading_warning", "heading", "saturation",
    "gnss_lost", "gnss_rejected", "gyro_lost", "gyro_rejected", "wind_lost", "mru_lost",
    "thruster_failed", "server_lost", "no_control"};

static const bool is_alarm[SHIPSIM_DP_ALARM_COUNT] = {
    false, true, false, true, false, true, false, true, false, false, false, true, true, true};

const char *shipsim_dp_alarm_name(shipsim_dp_alarm alarm)
{
  return (unsigned)alarm < SHIPSIM_DP_ALARM_COUNT ? names[alarm] : "?";
}

static void post(shipsim_dp_console *c, shipsim_dp_alarm a, bool active, const char *text)
{
  if (c->event_count == SHIPSIM_DP_EVENT_QUEUE) {
    c->event_head = (c->event_head + 1) % SHIPSIM_DP_EVENT_QUEUE;
    c->event_count--;
  }
  shipsim_dp_alarm_event *e = &c->events[(c->event_head + c->event_count) % SHIPSIM_DP_EVENT_QUEUE];
  e->alarm = a;
  e->active = active;
  e->is_alarm = is_alarm[a];
  e->time = c->time;
  snprintf(e->text, sizeof e->text, "%s", text);
  c->event_count++;
}

/* Set alarm a to `on` (with a text for a rise). */
static void set(shipsim_dp_console *c, shipsim_dp_alarm a, bool on, const char *text)
{
  if (c->alarm_active[a] == on)
    return;
  c->alarm_active[a] = on;
  char line[160];
  snprintf(line, sizeof line, "%s %s%s%s", names[a], on ? "raised" : "cleared",
           on && text[0] != '\0' ? ": " : "", on ? text : "");
  post(c, a, on, line);
}

/* Level alarm with hysteresis: on above limit, off below HYSTERESIS limit. */
static void level(shipsim_dp_console *c, shipsim_dp_alarm a, bool applies, double value,
                  double limit, const char *text)
{
  if (!applies) {
    set(c, a, false, "");
    return;
  }
  if (value > limit)
    set(c, a, true, text);
  else if (value < HYSTERESIS * limit)
    set(c, a, false, "");
}

bool shipsim_dp_console_take_event(shipsim_dp_console *c, shipsim_dp_alarm_event *out)
{
  if (c->event_count == 0)
    return false;
  *out = c->events[c->event_head];
  c->event_head = (c->event_head + 1) % SHIPSIM_DP_EVENT_QUEUE;
  c->event_count--;
  return true;
}

void shipsim__dp_alarms_update(shipsim_dp_console *c)
{
  const shipsim_dp_settings *s = &c->settings;
  const double t = c->time;
  char text[128];
  double distance, heading;
  shipsim_dp_console_deviation(c, &distance, &heading);
  const bool position = c->mode == SHIPSIM_DP_AUTO_POSITION || c->mode == SHIPSIM_DP_MOVE;
  const bool hold_heading = position || c->mode == SHIPSIM_DP_AUTO_HEADING;
  snprintf(text, sizeof text, "%.1f m off the setpoint", distance);
  level(c, SHIPSIM_DP_ALARM_POSITION_WARNING, position, distance, s->position_warning, text);
  level(c, SHIPSIM_DP_ALARM_POSITION, position, distance, s->position_alarm, text);
  snprintf(text, sizeof text, "heading %.1f deg off", heading * 180.0 / SHIPSIM_PI);
  level(c, SHIPSIM_DP_ALARM_HEADING_WARNING, hold_heading, fabs(heading), s->heading_warning, text);
  level(c, SHIPSIM_DP_ALARM_HEADING, hold_heading, fabs(heading), s->heading_alarm, text);

  /* capacity_saturated, not saturated: azimuths that are still turning to a new demand
   * fall short for a while with the thrusters lightly loaded (the anti-windup needs to
   * know; the operator is told only when the thrusters' capacity is exceeded) */
  const bool saturated = c->allocation.capacity_saturated && c->mode != SHIPSIM_DP_STANDBY;
  if (saturated) {
    if (c->saturated_since < 0.0)
      c->saturated_since = t;
    c->met_since = -1.0;
  } else {
    if (c->met_since < 0.0)
      c->met_since = t;
    c->saturated_since = -1.0;
  }
  snprintf(text, sizeof text, "thrusters short by %.0f kN, %.0f kN, %.0f kN m",
           c->allocation.shortfall[0] / 1e3, c->allocation.shortfall[1] / 1e3,
           c->allocation.shortfall[2] / 1e3);
  if (c->mode == SHIPSIM_DP_STANDBY)
    set(c, SHIPSIM_DP_ALARM_SATURATION, false, "");
  else if (saturated && t - c->saturated_since >= s->saturation_time)
    set(c, SHIPSIM_DP_ALARM_SATURATION, true, text);
  else if (!saturated && t - c->met_since >= s->saturation_time)
    set(c, SHIPSIM_DP_ALARM_SATURATION, false, "");

  /* a sensor that has never reported counts as lost once the console has run for the
   * timeout */
  const double since_start = t - c->started;
  const bool grace = since_start < s->sensor_timeout;
  set(c, SHIPSIM_DP_ALARM_GNSS_LOST, !grace && t - c->gnss_time > s->sensor_timeout,
      "no valid GNSS fix: dead reckoning");
  set(c, SHIPSIM_DP_ALARM_GNSS_REJECTED, c->gnss_rejected,
      "GNSS fix refused (degraded, frozen or off the estimate)");
  set(c, SHIPSIM_DP_ALARM_GYRO_LOST, !grace && t - c->gyro_time > s->sensor_timeout,
      "no valid heading: heading dead reckoning");
  set(c, SHIPSIM_DP_ALARM_GYRO_REJECTED, c->gyro_rejected,
      "gyro reading refused (degraded or frozen)");
  set(c, SHIPSIM_DP_ALARM_WIND_LOST, !grace && t - c->wind_time > s->sensor_timeout,
      "no valid wind reading: no wind feed-forward");
  set(c, SHIPSIM_DP_ALARM_MRU_LOST, !grace && t - c->mru_time > s->sensor_timeout,
      "no valid roll and pitch: antenna lever arm uncorrected");
  bool failed = false;
  unsigned which = 0;
  for (unsigned j = 0; j < c->model.thruster_count; j++)
    if (c->feedback_failed[j] && !failed) {
      failed = true;
      which = j;
    }
  snprintf(text, sizeof text, "%s reports failure", failed ? c->model.thrusters[which].name : "");
  set(c, SHIPSIM_DP_ALARM_THRUSTER_FAILED, failed, text);
  set(c, SHIPSIM_DP_ALARM_SERVER_LOST, c->server_silent, "no vessel state from the server");
  set(c, SHIPSIM_DP_ALARM_NO_CONTROL, c->mode != SHIPSIM_DP_STANDBY && !c->in_command,
      "another station or nobody holds the thrusters: no orders given ('control' asks)");
}
