/* script_send.c — writing a script's commands with the generated types (script_send.h). */
#include "script_send.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_dds.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

#define RAD2DEG (180.0 / SHIPSIM_PI)

typedef enum writer_index { W_HELM, W_THRUSTERS, W_CONTROL, W_SIMULATION, W_COUNT } writer_index;

struct script_sender {
  dds_entity_t participant;
  dds_entity_t writers[W_COUNT];
  bool matched[W_COUNT];
};

static const shipsim_topic *const writer_topics[W_COUNT] = {
    &shipsim_topic_helm_command, &shipsim_topic_thruster_command,
    &shipsim_topic_control_request, &shipsim_topic_simulation_control};

script_sender *script_sender_create(dds_entity_t participant)
{
  script_sender *s = calloc(1, sizeof *s);
  if (s != NULL)
    s->participant = participant;
  return s;
}

void script_sender_destroy(script_sender **sender)
{
  if (sender == NULL || *sender == NULL)
    return;
  for (int i = 0; i < W_COUNT; i++)
    if ((*sender)->writers[i] > 0)
      dds_delete((*sender)->writers[i]);
  free(*sender);
  *sender = NULL;
}

static writer_index index_of(const script_step *step)
{
  switch (step->kind) {
  case SCRIPT_THRUSTERS: return W_THRUSTERS;
  case SCRIPT_CONTROL: return W_CONTROL;
  case SCRIPT_SIMULATION: return W_SIMULATION;
  default: return W_HELM;
  }
}

const char *script_command_topic(const script_step *step)
{
  return writer_topics[index_of(step)]->name;
}

/* ---- descriptions ---------------------------------------------------------------------- */

static size_t add(char *buffer, size_t size, size_t used, const char *format, ...)
    __attribute__((format(printf, 4, 5)));

static size_t add(char *buffer, size_t size, size_t used, const char *format, ...)
{
  if (used >= size)
    return used;
  va_list args;
  va_start(args, format);
  int n = vsnprintf(buffer + used, size - used, format, args);
  va_end(args);
  if (n < 0)
    return used;
  return used + (size_t)n < size ? used + (size_t)n : size - 1;
}

static const char *const simulation_names[] = {
    "pause", "resume", "step", "time_scale", "reset", "load_scenario",
    "set_environment", "inject_fault", "clear_fault"};
static const char *const control_names[] = {"request", "release", "grant", "revoke",
                                            "override"};

void script_command_describe(const script_step *step, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  switch (step->kind) {
  case SCRIPT_HELM: {
    const script_helm *h = &step->u.helm;
    if (h->steering_valid) {
      switch (h->steering) {
      case SCRIPT_STEERING_FOLLOW_UP:
        used = add(buffer, size, used, "rudder %g deg", h->rudder_order * RAD2DEG);
        break;
      case SCRIPT_STEERING_NON_FOLLOW_UP:
        used = add(buffer, size, used, "non-follow-up tiller %+d", (int)h->nfu_tiller);
        break;
      case SCRIPT_STEERING_AUTOPILOT:
        used = add(buffer, size, used, "autopilot heading %g deg", h->heading_order * RAD2DEG);
        break;
      }
    }
    for (unsigned k = 0; k < h->engine_count; k++) {
      const script_engine *e = &h->engines[k];
      used = add(buffer, size, used, "%s", used > 0 ? ", " : "");
      if (e->use_telegraph)
        used = add(buffer, size, used, "telegraph %d", (int)e->telegraph_step);
      else
        used = add(buffer, size, used, "%g rpm, P/D %g", e->rpm, e->pitch_ratio);
      if (e->propulsor != 0 || h->engine_count > 1)
        used = add(buffer, size, used, " on propulsor %u", (unsigned)e->propulsor);
    }
    break;
  }
  case SCRIPT_THRUSTERS:
    for (unsigned k = 0; k < step->u.thrusters.count; k++) {
      const script_thruster *t = &step->u.thrusters.entries[k];
      used = add(buffer, size, used, "%spropulsor %u %g rpm, P/D %g, azimuth %g deg",
                 k > 0 ? "; " : "", (unsigned)t->propulsor, t->rpm, t->pitch_ratio,
                 t->azimuth * RAD2DEG);
    }
    break;
  case SCRIPT_CONTROL:
    used = add(buffer, size, used, "%s %s", control_names[step->u.control.action],
               step->u.control.group);
    if (step->u.control.action == SCRIPT_CONTROL_GRANT)
      add(buffer, size, used, " to %s", step->u.control.target_station);
    break;
  case SCRIPT_SIMULATION: {
    const script_simulation *s = &step->u.simulation;
    used = add(buffer, size, used, "%s", simulation_names[s->action]);
    if (s->action == SCRIPT_SIM_STEP)
      add(buffer, size, used, " %u tick(s)", (unsigned)s->steps);
    else if (s->action == SCRIPT_SIM_TIME_SCALE)
      add(buffer, size, used, " %g", s->time_scale);
    else if (s->action == SCRIPT_SIM_LOAD_SCENARIO)
      add(buffer, size, used, " %s", s->scenario);
    else if (s->action == SCRIPT_SIM_SET_ENVIRONMENT) {
      if (s->set_wind)
        used = add(buffer, size, used, ": wind %g m/s from %g deg", s->wind_speed,
                   s->wind_direction * RAD2DEG);
      if (s->set_current)
        used = add(buffer, size, used, "%s current %g m/s towards %g deg",
                   s->set_wind ? "," : ":", s->current_speed, s->current_direction * RAD2DEG);
      add(buffer, size, used, " over %g s", s->ramp_time);
    } else if (s->action == SCRIPT_SIM_INJECT_FAULT || s->action == SCRIPT_SIM_CLEAR_FAULT)
      add(buffer, size, used, " kind %u target %u", (unsigned)s->fault_kind,
          (unsigned)s->fault_target);
    break;
  }
  case SCRIPT_EXPECT:
  case SCRIPT_EXPECT_EVENT:
  case SCRIPT_EXPECT_REFUSAL:
  case SCRIPT_SILENCE:
  case SCRIPT_HOLD:
    break;
  }
}

/* ---- writing ----------------------------------------------------------------------------- */

static int writer_for(script_sender *s, writer_index w, double match_timeout_s,
                      void (*idle)(void *), void *context, char *error, size_t error_size)
{
  if (s->writers[w] <= 0) {
    dds_entity_t writer = shipsim_writer_create(s->participant, writer_topics[w]);
    if (writer < 0) {
      snprintf(error, error_size, "cannot create the %s writer: %s", writer_topics[w]->name,
               dds_strretcode(writer));
      return writer;
    }
    s->writers[w] = writer;
  }
  double end = shipsim_client_now() + match_timeout_s;
  while (!s->matched[w]) {
    dds_publication_matched_status_t status;
    if (dds_get_publication_matched_status(s->writers[w], &status) == DDS_RETCODE_OK &&
        status.current_count > 0) {
      s->matched[w] = true;
      break;
    }
    if (shipsim_client_now() >= end) {
      snprintf(error, error_size, "no reader of %s (the server's) matched within %g s",
               writer_topics[w]->name, match_timeout_s);
      return DDS_RETCODE_TIMEOUT;
    }
    if (idle != NULL)
      idle(context);
    shipsim_client_sleep(0.005);
  }
  return 0;
}

int script_sender_ready(script_sender *s, const script_step *step, double match_timeout_s,
                        void (*idle)(void *), void *context, char *error, size_t error_size)
{
  return writer_for(s, index_of(step), match_timeout_s, idle, context, error, error_size);
}

int script_sender_send(script_sender *s, const script_step *step, const char *station_id,
                       const char *vessel_id, uint64_t command_id, int64_t sim_time_ns,
                       char *error, size_t error_size)
{
  writer_index w = index_of(step);
  if (s->writers[w] <= 0) {
    snprintf(error, error_size, "no %s writer", writer_topics[w]->name);
    return DDS_RETCODE_PRECONDITION_NOT_MET;
  }
  int rc = 0;
  char *station = (char *)station_id;
  char *vessel = (char *)vessel_id;
  switch (step->kind) {
  case SCRIPT_HELM: {
    const script_helm *h = &step->u.helm;
    shipsim_EngineOrder engines[SCRIPT_MAX_ENGINES];
    memset(engines, 0, sizeof engines);
    for (unsigned k = 0; k < h->engine_count; k++) {
      engines[k].propulsor = h->engines[k].propulsor;
      engines[k].mode = h->engines[k].use_telegraph ? shipsim_ENGINE_TELEGRAPH : shipsim_ENGINE_RPM;
      engines[k].telegraph_step = h->engines[k].telegraph_step;
      engines[k].rpm = h->engines[k].rpm;
      engines[k].pitch_ratio = h->engines[k].pitch_ratio;
    }
    shipsim_HelmCommand c;
    memset(&c, 0, sizeof c);
    c.vessel_id = vessel;
    c.station_id = station;
    c.schema_version = shipsim_SCHEMA_VERSION;
    c.command_id = command_id;
    c.sim_time_ns = sim_time_ns;
    c.steering_valid = h->steering_valid;
    c.steering_mode = h->steering == SCRIPT_STEERING_NON_FOLLOW_UP ? shipsim_STEERING_NON_FOLLOW_UP
                      : h->steering == SCRIPT_STEERING_AUTOPILOT   ? shipsim_STEERING_AUTOPILOT
                                                                   : shipsim_STEERING_FOLLOW_UP;
    c.rudder_order = h->rudder_order;
    c.nfu_tiller = h->nfu_tiller;
    c.heading_order = h->heading_order;
    c.rot_limit = h->rot_limit;
    c.rudder_limit = h->rudder_limit;
    c.engines._buffer = engines;
    c.engines._length = c.engines._maximum = h->engine_count;
    rc = dds_write(s->writers[w], &c);
    break;
  }
  case SCRIPT_THRUSTERS: {
    shipsim_PropulsorOrder orders[SCRIPT_MAX_ENGINES];
    memset(orders, 0, sizeof orders);
    for (unsigned k = 0; k < step->u.thrusters.count; k++) {
      const script_thruster *t = &step->u.thrusters.entries[k];
      orders[k].propulsor = t->propulsor;
      orders[k].rpm = t->rpm;
      orders[k].pitch_ratio = t->pitch_ratio;
      orders[k].azimuth = t->azimuth;
    }
    shipsim_ThrusterCommand c;
    memset(&c, 0, sizeof c);
    c.vessel_id = vessel;
    c.station_id = station;
    c.schema_version = shipsim_SCHEMA_VERSION;
    c.command_id = command_id;
    c.sim_time_ns = sim_time_ns;
    c.propulsors._buffer = orders;
    c.propulsors._length = c.propulsors._maximum = step->u.thrusters.count;
    rc = dds_write(s->writers[w], &c);
    break;
  }
  case SCRIPT_CONTROL: {
    shipsim_ControlRequest c;
    memset(&c, 0, sizeof c);
    c.vessel_id = vessel;
    c.station_id = station;
    c.schema_version = shipsim_SCHEMA_VERSION;
    c.command_id = command_id;
    c.action = (shipsim_ControlAction)step->u.control.action;
    c.group = step->u.control.group;
    c.target_station = step->u.control.target_station;
    rc = dds_write(s->writers[w], &c);
    break;
  }
  case SCRIPT_SIMULATION: {
    const script_simulation *m = &step->u.simulation;
    shipsim_SimulationControl c;
    memset(&c, 0, sizeof c);
    c.station_id = station;
    c.schema_version = shipsim_SCHEMA_VERSION;
    c.command_id = command_id;
    c.action = (shipsim_SimulationAction)m->action;
    c.step_count = m->steps;
    c.time_scale = m->time_scale;
    c.scenario = m->scenario;
    c.environment.set_wind = m->set_wind;
    c.environment.wind_speed = m->wind_speed;
    c.environment.wind_direction = m->wind_direction;
    c.environment.set_current = m->set_current;
    c.environment.current_speed = m->current_speed;
    c.environment.current_direction = m->current_direction;
    c.environment.ramp_time = m->ramp_time;
    c.fault.vessel_id = vessel;
    c.fault.kind = (shipsim_FaultKind)m->fault_kind;
    c.fault.target = m->fault_target;
    c.fault.value = m->fault_value;
    rc = dds_write(s->writers[w], &c);
    break;
  }
  case SCRIPT_EXPECT:
  case SCRIPT_EXPECT_EVENT:
  case SCRIPT_EXPECT_REFUSAL:
  case SCRIPT_SILENCE:
  case SCRIPT_HOLD:
    snprintf(error, error_size, "not a command step");
    return DDS_RETCODE_BAD_PARAMETER;
  }
  if (rc < 0)
    snprintf(error, error_size, "cannot write %s: %s", writer_topics[w]->name,
             dds_strretcode(rc));
  return rc < 0 ? rc : 0;
}
