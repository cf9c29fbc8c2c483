/*
 * session.c — a training session: vessels, environment, clock, timeline and command
 * intake (shipsim/session.h). Stations and the event queue are in session_stations.c.
 *
 * One tick (shipsim_session_step):
 *   1. timeline events due at the current time are applied (through the same intake
 *      as network commands, as station "timeline"),
 *   2. steering (session_steering.c) moves the rudder order in non-follow-up and
 *      autopilot modes; faults (faults.c) act on the actuators,
 *   3. every vessel advances one tick in the environment, holding the loads of its
 *      seakeeping (wind, wave drift, wave roll moment),
 *   4. time advances by exactly tick_ns, and each vessel's seakeeping makes its pass at the
 *      new time: the wave-frequency motion reported now and the loads for the next tick.
 * Intake validates every field before anything changes: a command is applied whole or
 * not at all.
 */
#include "shipsim/session.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "session_internal.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"

static void set_initial_state(shipsim_session *s, unsigned i)
{
  const shipsim_scenario_vessel *sv = &s->scenario->vessels[i];
  const shipsim_initial_state *init = &sv->initial;
  shipsim_vessel *v = s->vessels[i];
  const double heading = shipsim_wrap_2pi(init->heading_deg * SHIPSIM_DEG);
  const double eta[6] = {init->north, init->east, 0.0, 0.0, 0.0, heading};
  /* initial.speed is through the water: over ground the current comes on top. */
  shipsim_environment_sample env;
  shipsim_environment_sample_at(s->environment, 0.0, &env);
  double nu_c[6];
  shipsim_current_in_body(eta, env.current_north, env.current_east, nu_c);
  const double nu[6] = {init->speed + nu_c[0], nu_c[1], 0.0, 0.0, 0.0, 0.0};
  shipsim_actuator_state a;
  shipsim_actuators_init(sv->config, &a);
  for (unsigned r = 0; r < a.rudder_count; r++) {
    a.rudders[r].angle = init->rudder_deg * SHIPSIM_DEG;
    a.rudders[r].order = init->rudder_deg * SHIPSIM_DEG;
  }
  for (unsigned p = 0; p < a.propulsor_count; p++) {
    double rpm = 0.0, pitch = 0.0;
    if (init->telegraph_step != 0 &&
        shipsim_telegraph_lookup(sv->config, p, init->telegraph_step, &rpm, &pitch) == SHIPSIM_OK) {
      a.propulsors[p].rpm = a.propulsors[p].rpm_order = rpm;
      a.propulsors[p].pitch_ratio = a.propulsors[p].pitch_ratio_order = pitch;
    }
  }
  shipsim_vessel_set_state(v, 0.0, eta, nu, &a);
  shipsim_vessel_set_environment(v, s->environment);
  static const double zero[6] = {0};
  shipsim_vessel_set_external_force(v, zero);
  shipsim__steering_reset(s, i);
}

/* The seakeeping pass of vessel i at the session's time. */
static int update_seakeeping(shipsim_session *s, unsigned i)
{
  shipsim_vessel_motion *m = &s->motion[i];
  shipsim_vessel_get_state(s->vessels[i], &m->low_frequency);
  int rc = shipsim_seakeeping_update(s->seakeeping[i], s->environment, &s->sample,
                                     (double)s->time_ns * 1e-9, &m->low_frequency, &m->wave,
                                     &m->loads);
  shipsim_seakeeping_total(&m->low_frequency, &m->wave, m->eta, m->nu, m->nu_dot);
  shipsim_vessel_set_environment_force(s->vessels[i], m->loads.total);
  return rc;
}

static int update_all_seakeeping(shipsim_session *s)
{
  int result = SHIPSIM_OK;
  shipsim_environment_sample_at(s->environment, (double)s->time_ns * 1e-9, &s->sample);
  for (unsigned i = 0; i < s->vessel_count; i++) {
    int rc = update_seakeeping(s, i);
    if (rc != SHIPSIM_OK)
      result = rc;
  }
  s->loads_stale = false;
  return result;
}

shipsim_session *shipsim_session_create(const shipsim_scenario *scenario,
                                        shipsim_diagnostic *diag)
{
  if (scenario->vessel_count == 0 || !(scenario->rates.tick_hz > 0.0)) {
    shipsim_diagnostic_set(diag, "vessels", "a session needs at least one vessel and a tick rate");
    return NULL;
  }
  shipsim_session *s = calloc(1, sizeof *s);
  if (s == NULL)
    goto nomem;
  s->scenario = scenario;
  s->vessel_count = scenario->vessel_count;
  s->vessels = calloc(scenario->vessel_count, sizeof *s->vessels);
  s->steering = calloc(scenario->vessel_count, sizeof *s->steering);
  s->seakeeping = calloc(scenario->vessel_count, sizeof *s->seakeeping);
  s->motion = calloc(scenario->vessel_count, sizeof *s->motion);
  s->authority = calloc(scenario->vessel_count, sizeof *s->authority);
  if (s->vessels == NULL || s->steering == NULL || s->seakeeping == NULL || s->motion == NULL ||
      s->authority == NULL)
    goto nomem;
  s->environment = shipsim_environment_create(&scenario->environment, scenario->seed, diag);
  if (s->environment == NULL)
    goto fail;
  for (unsigned i = 0; i < scenario->vessel_count; i++) {
    s->vessels[i] = shipsim_vessel_create(scenario->vessels[i].config, NULL, diag);
    if (s->vessels[i] == NULL)
      goto fail;
    double mass[36];
    shipsim_vessel_mass_matrix(s->vessels[i], mass);
    s->seakeeping[i] = shipsim_seakeeping_create(scenario->vessels[i].config, mass, diag);
    if (s->seakeeping[i] == NULL)
      goto fail;
  }
  s->tick_ns = (int64_t)llround(1e9 / scenario->rates.tick_hz);
  s->own_vessel = 0;
  if (scenario->own_vessel != NULL) {
    s->own_vessel = shipsim_session_find_vessel(s, scenario->own_vessel);
    if (s->own_vessel < 0) {
      shipsim_diagnostic_set(diag, "own_vessel", "'%s' is not one of the scenario's vessels",
                             scenario->own_vessel);
      goto fail;
    }
  }
  for (unsigned i = 0; i < s->vessel_count; i++)
    set_initial_state(s, i);
  if (update_all_seakeeping(s) != SHIPSIM_OK || shipsim__session_sensors_create(s) != SHIPSIM_OK)
    goto nomem;
  return s;

nomem:
  shipsim_diagnostic_set(diag, "", "out of memory");
fail:
  shipsim_session_destroy(&s);
  return NULL;
}

void shipsim_session_destroy(shipsim_session **session)
{
  if (session == NULL || *session == NULL)
    return;
  shipsim_session *s = *session;
  if (s->vessels != NULL)
    for (unsigned i = 0; i < s->vessel_count; i++)
      shipsim_vessel_destroy(&s->vessels[i]);
  shipsim__session_sensors_destroy(s);
  if (s->seakeeping != NULL)
    for (unsigned i = 0; i < s->vessel_count; i++)
      shipsim_seakeeping_destroy(&s->seakeeping[i]);
  free(s->seakeeping);
  free(s->motion);
  free(s->vessels);
  free(s->steering);
  free(s->authority);
  shipsim_environment_destroy(&s->environment);
  free(s);
  *session = NULL;
}

int shipsim_session_reset(shipsim_session *s)
{
  shipsim_diagnostic diag;
  shipsim_environment *fresh =
      shipsim_environment_create(&s->scenario->environment, s->scenario->seed, &diag);
  if (fresh == NULL)
    return SHIPSIM_E_CONFIG;
  shipsim_environment_destroy(&s->environment);
  s->environment = fresh;
  shipsim__faults_clear_all(s);
  for (unsigned i = 0; i < s->vessel_count; i++)
    set_initial_state(s, i);
  s->time_ns = 0;
  s->step = 0;
  s->timeline_next = 0;
  for (unsigned i = 0; i < s->vessel_count; i++)
    shipsim_seakeeping_forget(s->seakeeping[i]);   /* a new environment object */
  update_all_seakeeping(s);
  if (shipsim__session_sensors_create(s) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_NOTICE, NULL, NULL, 0, NULL,
                         NULL, "reset", "session reset to the start of scenario '%s'",
                         s->scenario->name);
  return SHIPSIM_OK;
}

/* Apply one scenario timeline event through the normal intake. */
static void apply_timeline_event(shipsim_session *s, const shipsim_timeline_event *e)
{
  switch (e->action) {
  case SHIPSIM_TIMELINE_NOTICE:
    shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_NOTICE, NULL,
                           SESSION_TIMELINE_STATION, 0, NULL, NULL, "timeline", "%s",
                           e->text != NULL ? e->text : "");
    return;
  case SHIPSIM_TIMELINE_HELM: {
    shipsim_helm_order order;
    memset(&order, 0, sizeof order);
    order.vessel_id = e->vessel != NULL ? e->vessel : shipsim_session_own_vessel_id(s);
    order.station_id = SESSION_TIMELINE_STATION;
    order.steering_valid = e->set_rudder;
    order.steering_mode = SHIPSIM_STEERING_FOLLOW_UP;
    order.rudder_order = e->rudder_deg * SHIPSIM_DEG;
    int index = shipsim_session_find_vessel(s, order.vessel_id);
    if (e->set_telegraph && index >= 0) {
      const shipsim_vessel_config *c = shipsim_vessel_config_of(s->vessels[index]);
      for (unsigned p = 0; p < c->propulsor_count && p < SHIPSIM_MAX_PROPULSORS; p++) {
        if (c->propulsors[p].telegraph_count == 0)
          continue;
        shipsim_engine_order *eo = &order.engines[order.engine_count++];
        eo->propulsor = p;
        eo->use_telegraph = true;
        eo->telegraph_step = e->telegraph_step;
      }
    }
    shipsim_session_apply_helm(s, &order, "timeline", NULL);
    return;
  }
  case SHIPSIM_TIMELINE_ENVIRONMENT: {
    shipsim_diagnostic diag;
    shipsim_diagnostic_clear(&diag);
    if (e->environment == NULL)
      return;
    if (shipsim_session_change_environment(s, e->environment, e->ramp_time, &diag) != SHIPSIM_OK)
      shipsim__session_event(s, SHIPSIM_SEVERITY_WARNING, SHIPSIM_EVENT_REFUSED, NULL,
                             SESSION_TIMELINE_STATION, 0, "timeline", diag.field, "out_of_range",
                             "timeline environment change refused: %s", diag.message);
    return;
  }
  }
}

int shipsim_session_step(shipsim_session *s)
{
  const shipsim_scenario *sc = s->scenario;
  while (s->timeline_next < sc->timeline_count) {
    const shipsim_timeline_event *e = &sc->timeline[s->timeline_next];
    if ((int64_t)llround(e->at * 1e9) > s->time_ns)
      break;
    s->timeline_next++;
    apply_timeline_event(s, e);
  }
  const double dt = (double)s->tick_ns * 1e-9;
  shipsim_environment_settle(s->environment, (double)s->time_ns * 1e-9);
  if (s->loads_stale)
    update_all_seakeeping(s);
  for (unsigned i = 0; i < s->vessel_count; i++) {
    shipsim__steering_tick(s, i, dt);
    shipsim__faults_tick(s, i, dt);
  }
  for (unsigned i = 0; i < s->vessel_count; i++) {
    int rc = shipsim_vessel_step_sampled(s->vessels[i], dt, &s->sample);
    if (rc != SHIPSIM_OK) {
      shipsim__session_event(s, SHIPSIM_SEVERITY_ERROR, SHIPSIM_EVENT_ALARM,
                             shipsim_session_vessel_id(s, i), NULL, 0, NULL, NULL, "solver",
                             "the integrator could not advance vessel '%s'",
                             shipsim_session_vessel_id(s, i));
      return rc;
    }
  }
  s->time_ns += s->tick_ns;
  s->step++;
  if (update_all_seakeeping(s) != SHIPSIM_OK)
    shipsim__session_event(s, SHIPSIM_SEVERITY_ERROR, SHIPSIM_EVENT_ALARM, NULL, NULL, 0, NULL,
                           NULL, "seakeeping", "out of memory: wave motion and loads are off "
                           "for this tick");
  shipsim__session_sensors_step(s);
  return SHIPSIM_OK;
}

const shipsim_scenario *shipsim_session_scenario(const shipsim_session *s) { return s->scenario; }
int64_t shipsim_session_time_ns(const shipsim_session *s) { return s->time_ns; }
int64_t shipsim_session_tick_ns(const shipsim_session *s) { return s->tick_ns; }
uint64_t shipsim_session_step_count(const shipsim_session *s) { return s->step; }
unsigned shipsim_session_vessel_count(const shipsim_session *s) { return s->vessel_count; }

const char *shipsim_session_vessel_id(const shipsim_session *s, unsigned index)
{
  return index < s->vessel_count ? s->scenario->vessels[index].id : NULL;
}

const char *shipsim_session_own_vessel_id(const shipsim_session *s)
{
  return s->scenario->vessels[s->own_vessel].id;
}

int shipsim_session_find_vessel(const shipsim_session *s, const char *id)
{
  if (id == NULL)
    return -1;
  for (unsigned i = 0; i < s->vessel_count; i++)
    if (strcmp(s->scenario->vessels[i].id, id) == 0)
      return (int)i;
  return -1;
}

const shipsim_vessel *shipsim_session_vessel(const shipsim_session *s, unsigned index)
{
  return index < s->vessel_count ? s->vessels[index] : NULL;
}

const shipsim_environment *shipsim_session_environment(const shipsim_session *s)
{
  return s->environment;
}

void shipsim_session_vessel_motion(const shipsim_session *s, unsigned index,
                                   shipsim_vessel_motion *out)
{
  if (index < s->vessel_count)
    *out = s->motion[index];
  else
    memset(out, 0, sizeof *out);
}

/* ---- intake ------------------------------------------------------------------------ */

static int check_number(double value, double lo, double hi, const char *field, const char *unit,
                        double display_scale, shipsim_refusal *why)
{
  if (!isfinite(value))
    return shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, field, "%s is not a finite number",
                          field);
  if (value < lo || value > hi)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, field,
                          "%s %.4g %s is outside %.4g .. %.4g %s", field, value * display_scale,
                          unit, lo * display_scale, hi * display_scale, unit);
  return SHIPSIM_OK;
}

static int find_target(shipsim_session *s, const char *vessel_id, const char *station_id,
                       shipsim_refusal *why)
{
  if (vessel_id == NULL || station_id == NULL || station_id[0] == '\0') {
    shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, vessel_id == NULL ? "vessel_id" : "station_id",
                   "the command has no %s", vessel_id == NULL ? "vessel_id" : "station_id");
    return -1;
  }
  int index = shipsim_session_find_vessel(s, vessel_id);
  if (index < 0) {
    shipsim_refuse(why, SHIPSIM_REFUSAL_UNKNOWN_VESSEL, "vessel_id",
                   "there is no vessel '%.64s' in this session", vessel_id);
    return -1;
  }
  if (shipsim__session_check_station(s, station_id, why) != SHIPSIM_OK)
    return -1;
  return index;
}

static int validate_engines(const shipsim_vessel_config *c, const shipsim_helm_order *o,
                            double rpm[], double pitch[], shipsim_refusal *why)
{
  char field[64];
  bool seen[SHIPSIM_MAX_PROPULSORS] = {false};
  if (o->engine_count > c->propulsor_count)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, "engines",
                          "%u engine orders for a vessel with %u propulsors", o->engine_count,
                          c->propulsor_count);
  for (unsigned k = 0; k < o->engine_count; k++) {
    const shipsim_engine_order *e = &o->engines[k];
    snprintf(field, sizeof field, "engines[%u].propulsor", k);
    if (e->propulsor >= c->propulsor_count)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, field,
                            "propulsor %u does not exist (the vessel has %u)", e->propulsor,
                            c->propulsor_count);
    if (seen[e->propulsor])
      return shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, field,
                            "propulsor %u is ordered twice in one command", e->propulsor);
    seen[e->propulsor] = true;
    const shipsim_propulsor_config *p = &c->propulsors[e->propulsor];
    if (e->use_telegraph) {
      snprintf(field, sizeof field, "engines[%u].telegraph_step", k);
      if (shipsim_telegraph_lookup(c, e->propulsor, e->telegraph_step, &rpm[k], &pitch[k]) !=
          SHIPSIM_OK)
        return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, field,
                              "telegraph step %d does not exist for '%s'", e->telegraph_step,
                              p->name != NULL ? p->name : "propulsor");
      continue;
    }
    snprintf(field, sizeof field, "engines[%u].rpm", k);
    if (check_number(e->rpm, p->min_rpm, p->max_rpm, field, "rpm", 1.0, why) != SHIPSIM_OK)
      return SHIPSIM_E_REFUSED;
    snprintf(field, sizeof field, "engines[%u].pitch_ratio", k);
    if (p->controllable_pitch) {
      if (check_number(e->pitch_ratio, p->min_pitch_ratio, p->max_pitch_ratio, field, "P/D", 1.0,
                       why) != SHIPSIM_OK)
        return SHIPSIM_E_REFUSED;
    } else if (!isfinite(e->pitch_ratio)) {
      return shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, field, "%s is not a finite number",
                            field);
    }
    rpm[k] = e->rpm;
    pitch[k] = e->pitch_ratio;
  }
  return SHIPSIM_OK;
}

int shipsim_session_apply_helm(shipsim_session *s, const shipsim_helm_order *o, const char *topic,
                               shipsim_refusal *why)
{
  shipsim_refusal local;
  shipsim_refusal *r = why != NULL ? why : &local;
  memset(r, 0, sizeof *r);
  double rpm[SHIPSIM_MAX_PROPULSORS] = {0}, pitch[SHIPSIM_MAX_PROPULSORS] = {0};
  int index = find_target(s, o->vessel_id, o->station_id, r);
  if (index < 0)
    goto refused;
  shipsim_vessel *v = s->vessels[index];
  const shipsim_vessel_config *c = shipsim_vessel_config_of(v);
  if (shipsim__authority_check_helm(s, (unsigned)index, o, r) != SHIPSIM_OK ||
      shipsim__steering_check(c, o, r) != SHIPSIM_OK ||
      validate_engines(c, o, rpm, pitch, r) != SHIPSIM_OK)
    goto refused;

  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  char text[200] = "";
  if (o->steering_valid)
    shipsim__steering_apply(s, (unsigned)index, o, text, sizeof text);
  for (unsigned k = 0; k < o->engine_count; k++) {
    unsigned p = o->engines[k].propulsor;
    shipsim_vessel_set_propulsor_order(v, p, rpm[k], pitch[k], st.actuators.propulsors[p].azimuth_order);
    size_t used = strlen(text);
    snprintf(text + used, sizeof text - used, "%s%s %.0f rpm", used > 0 ? ", " : "",
             c->propulsors[p].name != NULL ? c->propulsors[p].name : "engine", rpm[k]);
  }
  s->counters.commands_accepted++;
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_ACK, o->vessel_id, o->station_id,
                         o->command_id, topic, NULL, "applied", "%s",
                         text[0] != '\0' ? text : "no change ordered");
  return SHIPSIM_OK;

refused:
  shipsim__session_refused(s, o->vessel_id, o->station_id, o->command_id, topic, r);
  return SHIPSIM_E_REFUSED;
}

static bool full_circle(const shipsim_propulsor_config *p)
{
  return p->max_azimuth_deg - p->min_azimuth_deg >= 360.0 - 1e-9;
}

int shipsim_session_apply_thrusters(shipsim_session *s, const shipsim_thruster_order *o,
                                    const char *topic, shipsim_refusal *why)
{
  shipsim_refusal local;
  shipsim_refusal *r = why != NULL ? why : &local;
  memset(r, 0, sizeof *r);
  char field[64];
  bool seen[SHIPSIM_MAX_PROPULSORS] = {false};
  int index = find_target(s, o->vessel_id, o->station_id, r);
  if (index < 0)
    goto refused;
  shipsim_vessel *v = s->vessels[index];
  const shipsim_vessel_config *c = shipsim_vessel_config_of(v);
  if (shipsim__authority_check_thrusters(s, (unsigned)index, o, r) != SHIPSIM_OK)
    goto refused;
  if (o->propulsor_count > c->propulsor_count) {
    shipsim_refuse(r, SHIPSIM_REFUSAL_MALFORMED, "propulsors",
                   "%u propulsor orders for a vessel with %u propulsors", o->propulsor_count,
                   c->propulsor_count);
    goto refused;
  }
  for (unsigned k = 0; k < o->propulsor_count; k++) {
    const shipsim_propulsor_order *po = &o->propulsors[k];
    snprintf(field, sizeof field, "propulsors[%u].propulsor", k);
    if (po->propulsor >= c->propulsor_count) {
      shipsim_refuse(r, SHIPSIM_REFUSAL_OUT_OF_RANGE, field, "propulsor %u does not exist",
                     po->propulsor);
      goto refused;
    }
    if (seen[po->propulsor]) {
      shipsim_refuse(r, SHIPSIM_REFUSAL_MALFORMED, field, "propulsor %u is ordered twice",
                     po->propulsor);
      goto refused;
    }
    seen[po->propulsor] = true;
    const shipsim_propulsor_config *p = &c->propulsors[po->propulsor];
    snprintf(field, sizeof field, "propulsors[%u].rpm", k);
    if (check_number(po->rpm, p->min_rpm, p->max_rpm, field, "rpm", 1.0, r) != SHIPSIM_OK)
      goto refused;
    snprintf(field, sizeof field, "propulsors[%u].pitch_ratio", k);
    if (p->controllable_pitch
            ? check_number(po->pitch_ratio, p->min_pitch_ratio, p->max_pitch_ratio, field, "P/D",
                           1.0, r) != SHIPSIM_OK
            : check_number(po->pitch_ratio, -1e300, 1e300, field, "", 1.0, r) != SHIPSIM_OK)
      goto refused;
    snprintf(field, sizeof field, "propulsors[%u].azimuth", k);
    bool azimuthing = p->kind == SHIPSIM_PROPULSOR_AZIMUTH || p->kind == SHIPSIM_PROPULSOR_POD;
    const bool limited = azimuthing && !full_circle(p);
    double lo = limited ? p->min_azimuth_deg * SHIPSIM_DEG : -2.0 * SHIPSIM_PI;
    double hi = limited ? p->max_azimuth_deg * SHIPSIM_DEG : 2.0 * SHIPSIM_PI;
    if (check_number(po->azimuth, lo, hi, field, "deg", 180.0 / SHIPSIM_PI, r) != SHIPSIM_OK)
      goto refused;
  }
  for (unsigned k = 0; k < o->propulsor_count; k++) {
    const shipsim_propulsor_order *po = &o->propulsors[k];
    shipsim_vessel_set_propulsor_order(v, po->propulsor, po->rpm, po->pitch_ratio, po->azimuth);
  }
  s->counters.commands_accepted++;
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_ACK, o->vessel_id, o->station_id,
                         o->command_id, topic, NULL, "applied", "%u propulsor orders applied",
                         o->propulsor_count);
  return SHIPSIM_OK;

refused:
  shipsim__session_refused(s, o->vessel_id, o->station_id, o->command_id, topic, r);
  return SHIPSIM_E_REFUSED;
}

int shipsim_session_change_environment(shipsim_session *s,
                                       const shipsim_environment_config *target,
                                       double ramp_time, shipsim_diagnostic *diag)
{
  int rc = shipsim_environment_change(s->environment, target, (double)s->time_ns * 1e-9,
                                      ramp_time, diag);
  if (rc != SHIPSIM_OK)
    return rc;
  s->loads_stale = true;
  shipsim_environment_config now;
  shipsim_environment_settings(s->environment, &now);
  char text[224];
  shipsim__describe_environment(&now, text, sizeof text);
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_NOTICE, NULL, NULL, 0, NULL,
                         NULL, "environment", "environment changing over %.0f s to %s",
                         ramp_time, text);
  return SHIPSIM_OK;
}

void shipsim_session_count_refusal(shipsim_session *s, const char *station_id,
                                   const char *vessel_id, uint64_t command_id, const char *topic,
                                   const shipsim_refusal *why)
{
  shipsim__session_refused(s, vessel_id, station_id, command_id, topic, why);
}

void shipsim_session_counters_get(const shipsim_session *s, shipsim_session_counters *out)
{
  *out = s->counters;
}
