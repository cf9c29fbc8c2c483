/*
 * bridge_intake.c — samples in: heartbeats, helm and thruster commands, control requests,
 * simulation-control verbs and lockstep acks (bridge.h).
 *
 * Every command sample first passes the bridge's own checks (bridge_admit.c: written by
 * the participant that owns the station id, within the station's command budget), then
 * is turned into a core struct and handed to the session's validating intake; anything
 * that cannot be turned into one (too many entries, strings missing) is refused as
 * malformed right here. Samples are taken with loans in small batches so a flooding peer
 * costs at most what it has put in the reader's history (keep-last 1 per instance for
 * setpoints: a 10 kHz flood collapses to one command per tick).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bridge_internal.h"
#include "shipsim/authority.h"
#include "shipsim/scalar_math.h"

#define BATCH 16

typedef void (*sample_fn)(shipsim_bridge *b, const void *sample, const dds_sample_info_t *info,
                          void *context);

/* Take everything from reader, calling fn for each valid sample. */
static void drain(shipsim_bridge *b, dds_entity_t reader, sample_fn fn, void *context)
{
  void *samples[BATCH];
  dds_sample_info_t infos[BATCH];
  for (;;) {
    samples[0] = NULL;
    dds_return_t n = dds_take(reader, samples, infos, BATCH, BATCH);
    if (n <= 0)
      return;
    for (dds_return_t i = 0; i < n; i++)
      fn(b, samples[i], &infos[i], context);
    dds_return_loan(reader, samples, n);
    if (n < BATCH)
      return;
  }
}

static const char *text(const char *s)
{
  return s != NULL ? s : "";
}

/* ---- heartbeats and lockstep acks ------------------------------------------------- */

/* "host:pid/participant": the heartbeat's word for itself and DDS's. */
static void origin_of(const shipsim_StationHeartbeat *hb, const unsigned char guid[16],
                      char *out, size_t size)
{
  char participant[27];
  shipsim__bridge_format_participant(guid, participant);
  snprintf(out, size, "%.40s:%ld/%s", text(hb->host), (long)hb->pid, participant);
}

/* A station that exits cleanly deletes its heartbeat writer, which disposes its instance:
 * it has left (no alarm). Only the participant that owns the id can say so for it. */
static void on_heartbeat_disposed(shipsim_bridge *b, const shipsim_StationHeartbeat *key,
                                  const dds_sample_info_t *info)
{
  const shipsim_command_source *owner = shipsim_command_sources_find(&b->sources, text(key->station_id));
  unsigned char writer[16];
  if (owner == NULL || !owner->has_participant ||
      !shipsim__bridge_writer_participant(b, b->heartbeat_reader, info->publication_handle,
                                          writer) ||
      memcmp(writer, owner->participant, sizeof writer) != 0)
    return;
  shipsim_session_station_left(b->session, text(key->station_id));
}

static void on_heartbeat(shipsim_bridge *b, const void *sample, const dds_sample_info_t *info,
                         void *context)
{
  const double now = *(const double *)context;
  if (!info->valid_data) {
    if (info->instance_state == DDS_IST_NOT_ALIVE_DISPOSED)
      on_heartbeat_disposed(b, sample, info);
    return;
  }
  const shipsim_StationHeartbeat *hb = sample;
  shipsim_station st;
  memset(&st, 0, sizeof st);
  snprintf(st.station_id, sizeof st.station_id, "%s", text(hb->station_id));
  snprintf(st.role, sizeof st.role, "%s", text(hb->role));
  snprintf(st.vessel_id, sizeof st.vessel_id, "%s", text(hb->vessel_id));
  unsigned char guid[16] = {0};
  bool known = shipsim__bridge_writer_participant(b, b->heartbeat_reader, info->publication_handle,
                                                  guid);
  origin_of(hb, guid, st.origin, sizeof st.origin);
  if (known)
    shipsim__bridge_format_participant(guid, st.participant);
  st.lockstep = hb->lockstep;
  if (strlen(text(hb->station_id)) >= sizeof st.station_id) {
    shipsim_refusal why;
    shipsim_refuse(&why, SHIPSIM_REFUSAL_MALFORMED, "station_id",
                   "station ids are limited to %zu characters", sizeof st.station_id - 1);
    shipsim_session_count_refusal(b->session, st.station_id, st.vessel_id, 0, "StationHeartbeat",
                                  &why);
    return;
  }
  if (shipsim_session_heartbeat(b->session, &st, now, NULL) == SHIPSIM_OK && known)
    shipsim_command_source_set_participant(
        shipsim_command_sources_get(&b->sources, st.station_id, now), guid);
}

static void on_step_ack(shipsim_bridge *b, const void *sample, const dds_sample_info_t *info,
                        void *context)
{
  (void)context;
  if (!info->valid_data)
    return;
  const shipsim_StepAck *ack = sample;
  shipsim_lockstep_ack(&b->lockstep, text(ack->station_id), ack->step, ack->last_command_id,
                       ack->leaving, shipsim_session_step_count(b->session));
}

/* A participant whose ack writer has gone (crashed or deleted) stops holding the clock. */
static void on_step_ack_instance(shipsim_bridge *b, const void *sample,
                                 const dds_sample_info_t *info, void *context)
{
  (void)context;
  if (info->valid_data || info->instance_state == DDS_IST_ALIVE)
    return;
  const shipsim_StepAck *key = sample;
  shipsim_lockstep_remove(&b->lockstep, text(key->station_id));
}

static void on_step_ack_any(shipsim_bridge *b, const void *sample, const dds_sample_info_t *info,
                            void *context)
{
  if (info->valid_data)
    on_step_ack(b, sample, info, context);
  else
    on_step_ack_instance(b, sample, info, context);
}

/* ---- commands ---------------------------------------------------------------------- */

static void refuse_malformed(shipsim_bridge *b, const char *station, const char *vessel,
                             uint64_t command_id, const char *topic, const char *field,
                             const char *what)
{
  shipsim_refusal why;
  shipsim_refuse(&why, SHIPSIM_REFUSAL_MALFORMED, field, "%s", what);
  shipsim_session_count_refusal(b->session, station, vessel, command_id, topic, &why);
}

static void on_helm(shipsim_bridge *b, const void *sample, const dds_sample_info_t *info,
                    void *context)
{
  (void)context;
  if (!info->valid_data)
    return;
  const shipsim_HelmCommand *c = sample;
  if (!shipsim__bridge_admit(b, b->helm_reader, info, text(c->station_id), text(c->vessel_id),
                             c->command_id, "HelmCommand"))
    return;
  if (c->engines._length > SHIPSIM_MAX_PROPULSORS) {
    refuse_malformed(b, text(c->station_id), text(c->vessel_id), c->command_id, "HelmCommand",
                     "engines", "more engine orders than any vessel has propulsors");
    return;
  }
  shipsim_helm_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = text(c->vessel_id);
  o.station_id = text(c->station_id);
  o.command_id = c->command_id;
  o.steering_valid = c->steering_valid;
  o.steering_mode = (shipsim_steering_mode)c->steering_mode;
  o.rudder_order = c->rudder_order;
  o.nfu_tiller = (int)c->nfu_tiller;
  o.heading_order = c->heading_order;
  o.rot_limit = c->rot_limit;
  o.rudder_limit = c->rudder_limit;
  o.engine_count = c->engines._length;
  for (uint32_t i = 0; i < c->engines._length; i++) {
    const shipsim_EngineOrder *e = &c->engines._buffer[i];
    o.engines[i].propulsor = e->propulsor;
    o.engines[i].use_telegraph = e->mode == shipsim_ENGINE_TELEGRAPH;
    o.engines[i].telegraph_step = (int)e->telegraph_step;
    o.engines[i].rpm = e->rpm;
    o.engines[i].pitch_ratio = e->pitch_ratio;
  }
  shipsim_session_apply_helm(b->session, &o, "HelmCommand", NULL);
}

static void on_thrusters(shipsim_bridge *b, const void *sample, const dds_sample_info_t *info,
                         void *context)
{
  (void)context;
  if (!info->valid_data)
    return;
  const shipsim_ThrusterCommand *c = sample;
  if (!shipsim__bridge_admit(b, b->thruster_reader, info, text(c->station_id), text(c->vessel_id),
                             c->command_id, "ThrusterCommand"))
    return;
  if (c->propulsors._length > SHIPSIM_MAX_PROPULSORS) {
    refuse_malformed(b, text(c->station_id), text(c->vessel_id), c->command_id, "ThrusterCommand",
                     "propulsors", "more propulsor orders than any vessel has propulsors");
    return;
  }
  shipsim_thruster_order o;
  memset(&o, 0, sizeof o);
  o.vessel_id = text(c->vessel_id);
  o.station_id = text(c->station_id);
  o.command_id = c->command_id;
  o.propulsor_count = c->propulsors._length;
  for (uint32_t i = 0; i < c->propulsors._length; i++) {
    const shipsim_PropulsorOrder *p = &c->propulsors._buffer[i];
    o.propulsors[i].propulsor = p->propulsor;
    o.propulsors[i].rpm = p->rpm;
    o.propulsors[i].pitch_ratio = p->pitch_ratio;
    o.propulsors[i].azimuth = p->azimuth;
  }
  shipsim_session_apply_thrusters(b->session, &o, "ThrusterCommand", NULL);
}

/* Control requests go to the session's authority rules (shipsim/authority.h). */
static void on_control_request(shipsim_bridge *b, const void *sample,
                               const dds_sample_info_t *info, void *context)
{
  (void)context;
  if (!info->valid_data)
    return;
  const shipsim_ControlRequest *c = sample;
  if (!shipsim__bridge_admit(b, b->control_request_reader, info, text(c->station_id),
                             text(c->vessel_id), c->command_id, "ControlRequest"))
    return;
  shipsim_control_request r = {
      .vessel_id = text(c->vessel_id),
      .station_id = text(c->station_id),
      .command_id = c->command_id,
      .action = (shipsim_control_action)c->action,
      .group = text(c->group),
      .target_station = text(c->target_station)};
  shipsim_session_control(b->session, &r, "ControlRequest", NULL);
}

/* A SeaSystem sample as the core's config (unknown spectrum: -1, refused downstream). */
static shipsim_sea_system_config sea_system_of(const shipsim_SeaSystem *w)
{
  shipsim_sea_system_config c;
  memset(&c, 0, sizeof c);
  switch (w->spectrum) {
  case shipsim_SPECTRUM_NONE: c.spectrum = SHIPSIM_SPECTRUM_NONE; break;
  case shipsim_SPECTRUM_REGULAR: c.spectrum = SHIPSIM_SPECTRUM_REGULAR; break;
  case shipsim_SPECTRUM_PIERSON_MOSKOWITZ: c.spectrum = SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ; break;
  case shipsim_SPECTRUM_ITTC: c.spectrum = SHIPSIM_SPECTRUM_ITTC; break;
  case shipsim_SPECTRUM_JONSWAP: c.spectrum = SHIPSIM_SPECTRUM_JONSWAP; break;
  case shipsim_SPECTRUM_TORSETHAUGEN: c.spectrum = SHIPSIM_SPECTRUM_TORSETHAUGEN; break;
  default: c.spectrum = (shipsim_wave_spectrum)-1; break;
  }
  c.hs = w->hs;
  c.tp = w->tp;
  c.gamma = w->gamma;
  c.direction_deg = w->direction * 180.0 / SHIPSIM_PI;
  c.spreading_s = w->spreading_s;
  c.components = w->components;
  c.seed = w->seed;
  return c;
}

typedef struct sim_context {
  shipsim_sim_command_fn fn;
  void *context;
} sim_context;

static void on_simulation_control(shipsim_bridge *b, const void *sample,
                                  const dds_sample_info_t *info, void *context)
{
  (void)b;
  const sim_context *ctx = context;
  if (!info->valid_data)
    return;
  const shipsim_SimulationControl *c = sample;
  if (!shipsim__bridge_admit(b, b->simulation_control_reader, info, text(c->station_id), "",
                             c->command_id, "SimulationControl"))
    return;
  shipsim_sim_command cmd;
  memset(&cmd, 0, sizeof cmd);
  cmd.station_id = text(c->station_id);
  cmd.command_id = c->command_id;
  cmd.action = c->action <= shipsim_SIM_CLEAR_FAULT ? (shipsim_sim_action)c->action
                                                    : SHIPSIM_SIM_UNKNOWN;
  cmd.step_count = c->step_count;
  cmd.time_scale = c->time_scale;
  cmd.scenario = text(c->scenario);
  cmd.set_wind = c->environment.set_wind;
  cmd.wind_speed = c->environment.wind_speed;
  cmd.wind_direction = c->environment.wind_direction;
  cmd.set_current = c->environment.set_current;
  cmd.current_speed = c->environment.current_speed;
  cmd.current_direction = c->environment.current_direction;
  cmd.set_sea = c->environment.set_sea;
  cmd.sea_count = c->environment.sea._length;
  for (unsigned i = 0; i < cmd.sea_count && i < SHIPSIM_MAX_SEA_SYSTEMS; i++)
    cmd.sea[i] = sea_system_of(&c->environment.sea._buffer[i]);
  cmd.ramp_time = c->environment.ramp_time;
  cmd.fault_vessel_id = text(c->fault.vessel_id);
  cmd.fault_kind = (uint32_t)c->fault.kind;
  cmd.fault_target = c->fault.target;
  cmd.fault_value = c->fault.value;
  ctx->fn(&cmd, ctx->context);
}

/* Lockstep participants whose station has gone silent stop holding the clock. */
static void forget_silent_participants(shipsim_bridge *b)
{
  for (unsigned i = 0; i < b->lockstep.count; i++) {
    shipsim_lockstep_participant *p = &b->lockstep.participants[i];
    const shipsim_station *st = shipsim_session_find_station(b->session, p->station_id);
    if (p->active && st != NULL && !st->alive)
      p->active = false;
  }
}

void shipsim_bridge_intake(shipsim_bridge *b, double now_wall, double station_timeout,
                           shipsim_sim_command_fn fn, void *context)
{
  b->now_wall = now_wall;
  drain(b, b->heartbeat_reader, on_heartbeat, &now_wall);
  shipsim_session_expire_stations(b->session, now_wall, station_timeout);
  forget_silent_participants(b);
  drain(b, b->helm_reader, on_helm, NULL);
  drain(b, b->thruster_reader, on_thrusters, NULL);
  drain(b, b->control_request_reader, on_control_request, NULL);
  sim_context ctx = {fn, context};
  drain(b, b->simulation_control_reader, on_simulation_control, &ctx);
  drain(b, b->step_ack_reader, on_step_ack_any, NULL);
}
