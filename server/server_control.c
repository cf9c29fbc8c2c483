/*
 * server_control.c — the instructor's simulation-control verbs: pause, resume, single
 * step, time scale, reset, environment changes (wind, current and the sea systems, ramped
 * over ramp_time; the session also announces the change with a NOTICE) and faults
 * (loading a scenario is in server_scenario.c). Each is answered with an event (ACK, or
 * REFUSED with the reason); a refused verb changes nothing. Verbs are taken from live
 * stations with the instructor's rights (role "instructor" or "script",
 * shipsim/authority.h) only.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "server.h"
#include "shipsim/authority.h"
#include "shipsim/environment.h"
#include "shipsim/faults.h"
#include "shipsim/scalar_math.h"

static void answer(shipsim_server *s, const shipsim_sim_command *c, bool ok,
                   shipsim_refusal_code code, const char *field, const char *format, ...)
    __attribute__((format(printf, 6, 7)));

static void answer(shipsim_server *s, const shipsim_sim_command *c, bool ok,
                   shipsim_refusal_code code, const char *field, const char *format, ...)
{
  char text[256];
  va_list ap;
  va_start(ap, format);
  vsnprintf(text, sizeof text, format, ap);
  va_end(ap);
  if (!ok) {
    shipsim_refusal why;
    shipsim_refuse(&why, code, field, "%s", text);
    shipsim_session_count_refusal(s->session, c->station_id, "", c->command_id,
                                  "SimulationControl", &why);
    return;
  }
  shipsim_event e;
  memset(&e, 0, sizeof e);
  e.severity = SHIPSIM_SEVERITY_INFO;
  e.kind = SHIPSIM_EVENT_ACK;
  snprintf(e.station_id, sizeof e.station_id, "%s", c->station_id);
  e.command_id = c->command_id;
  snprintf(e.topic, sizeof e.topic, "SimulationControl");
  snprintf(e.code, sizeof e.code, "applied");
  snprintf(e.text, sizeof e.text, "%s", text);
  shipsim_session_post_event(s->session, &e);
  s->status_dirty = true;
}

void shipsim_server_answer(shipsim_server *s, const shipsim_sim_command *c, bool ok,
                           shipsim_refusal_code code, const char *field, const char *format, ...)
{
  char text[256];
  va_list ap;
  va_start(ap, format);
  vsnprintf(text, sizeof text, format, ap);
  va_end(ap);
  answer(s, c, ok, code, field, "%s", text);
}

static bool paced(const shipsim_server *s)
{
  return s->options.clock == SHIPSIM_CLOCK_REALTIME || s->options.clock == SHIPSIM_CLOCK_SCALED;
}

static bool environment_finite(const shipsim_sim_command *c)
{
  bool finite = isfinite(c->wind_speed) && isfinite(c->wind_direction) &&
                isfinite(c->current_speed) && isfinite(c->current_direction) &&
                isfinite(c->ramp_time);
  for (unsigned i = 0; c->set_sea && i < c->sea_count && i < SHIPSIM_MAX_SEA_SYSTEMS; i++) {
    const shipsim_sea_system_config *sea = &c->sea[i];
    finite = finite && isfinite(sea->hs) && isfinite(sea->tp) && isfinite(sea->gamma) &&
             isfinite(sea->direction_deg) && isfinite(sea->spreading_s);
  }
  return finite;
}

/* The settings in force after the ramp, with what the command sets replaced. The session
 * checks the whole (shipsim_environment_config_check) and announces the change. */
static void set_environment(shipsim_server *s, const shipsim_sim_command *c)
{
  shipsim_environment_config target;
  shipsim_environment_settings(shipsim_session_environment(s->session), &target);
  if (c->set_wind) {
    target.wind_speed = c->wind_speed;
    target.wind_direction_deg = c->wind_direction * 180.0 / SHIPSIM_PI;
  }
  if (c->set_current) {
    target.current_speed = c->current_speed;
    target.current_direction_deg = c->current_direction * 180.0 / SHIPSIM_PI;
  }
  if (c->set_sea) {
    for (unsigned i = 0; i < c->sea_count && i < SHIPSIM_MAX_SEA_SYSTEMS; i++) {
      if ((int)c->sea[i].spectrum < 0) {
        answer(s, c, false, SHIPSIM_REFUSAL_MALFORMED, "environment.sea",
               "environment: sea[%u] has a spectrum this server does not know", i);
        return;
      }
      target.sea[i] = c->sea[i];
    }
    target.sea_count = c->sea_count;
  }
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  if (shipsim_session_change_environment(s->session, &target, c->ramp_time, &diag) != SHIPSIM_OK) {
    char field[80];
    snprintf(field, sizeof field, "environment.%.60s", diag.field);
    answer(s, c, false,
           environment_finite(c) ? SHIPSIM_REFUSAL_OUT_OF_RANGE : SHIPSIM_REFUSAL_NOT_FINITE,
           field, "environment: %s %s", diag.field, diag.message);
    return;
  }
  answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL,
         "environment changing over %.0f s: wind %.1f m/s from %.0f deg, current %.2f m/s "
         "towards %.0f deg, %u sea system(s)",
         c->ramp_time, target.wind_speed, fmod(target.wind_direction_deg + 360.0, 360.0),
         target.current_speed, fmod(target.current_direction_deg + 360.0, 360.0),
         target.sea_count);
}

static void fault(shipsim_server *s, const shipsim_sim_command *c, bool inject)
{
  const shipsim_fault_order order = {.vessel_id = c->fault_vessel_id,
                                     .kind = (shipsim_fault_kind)c->fault_kind,
                                     .target = c->fault_target,
                                     .value = c->fault_value};
  char text[256];
  shipsim_refusal why;
  int rc = inject ? shipsim_session_inject_fault(s->session, &order, text, sizeof text, &why)
                  : shipsim_session_clear_fault(s->session, &order, text, sizeof text, &why);
  if (rc != SHIPSIM_OK)
    answer(s, c, false, why.code, why.field, "%s", why.text);
  else
    answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "%s", text);
}

void shipsim_server_on_command(const shipsim_sim_command *c, void *context)
{
  shipsim_server *s = context;
  const shipsim_station *st = shipsim_session_find_station(s->session, c->station_id);
  if (st == NULL || !st->alive) {
    answer(s, c, false, SHIPSIM_REFUSAL_UNKNOWN_STATION, "station_id",
           "station '%.64s' has not announced itself with a heartbeat", c->station_id);
    return;
  }
  if (!shipsim_station_is_instructor(st)) {
    answer(s, c, false, SHIPSIM_REFUSAL_NO_AUTHORITY, "station_id",
           "only an instructor runs the simulation; station '%.64s' has role '%.32s'",
           c->station_id, st->role);
    return;
  }
  const double now = shipsim_clock_now();
  switch (c->action) {
  case SHIPSIM_SIM_PAUSE:
    if (s->state == SHIPSIM_RUN_PAUSED) {
      answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "already paused");
      return;
    }
    s->state = SHIPSIM_RUN_PAUSED;
    answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "paused at %.3f s",
           (double)shipsim_session_time_ns(s->session) * 1e-9);
    return;
  case SHIPSIM_SIM_RESUME:
    if (s->state != SHIPSIM_RUN_PAUSED) {
      answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "already running");
      return;
    }
    s->state = SHIPSIM_RUN_RUNNING;
    s->pending_steps = 0;
    shipsim_clock_rebase(&s->clock, now, shipsim_session_time_ns(s->session));
    answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "resumed at %.3f s",
           (double)shipsim_session_time_ns(s->session) * 1e-9);
    return;
  case SHIPSIM_SIM_STEP:
    if (s->state != SHIPSIM_RUN_PAUSED) {
      answer(s, c, false, SHIPSIM_REFUSAL_STATE, "action",
             "single steps are possible only while paused");
      return;
    }
    if (c->step_count < 1 || c->step_count > 100000) {
      answer(s, c, false, SHIPSIM_REFUSAL_OUT_OF_RANGE, "step_count",
             "step_count must be from 1 to 100000, got %u", c->step_count);
      return;
    }
    s->pending_steps += c->step_count;
    answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "stepping %u tick(s)", c->step_count);
    return;
  case SHIPSIM_SIM_SET_TIME_SCALE:
    if (!paced(s)) {
      answer(s, c, false, SHIPSIM_REFUSAL_STATE, "time_scale",
             "the time scale applies to realtime and scaled clocks, not to this server's clock");
      return;
    }
    if (!isfinite(c->time_scale)) {
      answer(s, c, false, SHIPSIM_REFUSAL_NOT_FINITE, "time_scale", "time_scale is not finite");
      return;
    }
    if (c->time_scale < 0.01 || c->time_scale > 1000.0) {
      answer(s, c, false, SHIPSIM_REFUSAL_OUT_OF_RANGE, "time_scale",
             "time_scale must be from 0.01 to 1000, got %g", c->time_scale);
      return;
    }
    s->clock.scale = c->time_scale;
    s->options.time_scale = c->time_scale;
    s->options.clock = c->time_scale == 1.0 ? SHIPSIM_CLOCK_REALTIME : SHIPSIM_CLOCK_SCALED;
    shipsim_clock_rebase(&s->clock, now, shipsim_session_time_ns(s->session));
    answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "time scale %g", c->time_scale);
    return;
  case SHIPSIM_SIM_RESET:
    shipsim_session_reset(s->session);
    shipsim_bridge_lockstep_restart(s->bridge);
    shipsim_clock_rebase(&s->clock, now, 0);
    answer(s, c, true, SHIPSIM_REFUSAL_NONE, NULL, "reset to the start of '%s'",
           s->scenario->name);
    return;
  case SHIPSIM_SIM_SET_ENVIRONMENT:
    set_environment(s, c);
    return;
  case SHIPSIM_SIM_LOAD_SCENARIO:
    shipsim_server_load_scenario(s, c);
    return;
  case SHIPSIM_SIM_INJECT_FAULT:
    fault(s, c, true);
    return;
  case SHIPSIM_SIM_CLEAR_FAULT:
    fault(s, c, false);
    return;
  case SHIPSIM_SIM_UNKNOWN:
    break;
  }
  answer(s, c, false, SHIPSIM_REFUSAL_OUT_OF_RANGE, "action", "unknown simulation action");
}
