/* helm_link.c — samples in, commands out, answers by id (helm_link.h). */
#include "helm_link.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_dds.h"
#include "client_station.h"
#include "shipsim/topics.h"

#define ANSWERS 32

typedef struct stored_answer {
  uint64_t id;
  shipsim_client_answer answer;
} stored_answer;

struct helm_link {
  dds_entity_t participant;
  shipsim_station_link *station;
  char *station_id;
  char vessel_id[64];
  bool fixed_vessel;
  dds_entity_t state_reader, description_reader, environment_reader, authority_reader,
      status_reader;
  dds_entity_t helm_writer, control_writer;
  stored_answer answers[ANSWERS];
  unsigned next_answer;
  int64_t last_sim_ns;
  bool resync_wanted;      /* news came; the next VesselState counts as world->resync */
};

static void copy(char *dst, size_t size, const char *src)
{
  snprintf(dst, size, "%s", src != NULL ? src : "");
}

helm_link *helm_link_create(dds_entity_t participant, const char *station_id,
                            const char *vessel_id)
{
  helm_link *l = calloc(1, sizeof *l);
  if (l == NULL)
    return NULL;
  l->participant = participant;
  l->station_id = strdup(station_id);
  l->fixed_vessel = vessel_id != NULL;
  copy(l->vessel_id, sizeof l->vessel_id, vessel_id);
  l->station = shipsim_station_link_create(participant, station_id, "helm", vessel_id, false);
  l->state_reader = shipsim_reader_create(participant, &shipsim_topic_vessel_state, NULL);
  l->description_reader =
      shipsim_reader_create(participant, &shipsim_topic_vessel_description, NULL);
  l->environment_reader = shipsim_reader_create(participant, &shipsim_topic_environment, NULL);
  l->authority_reader = shipsim_reader_create(participant, &shipsim_topic_control_authority, NULL);
  l->status_reader = shipsim_reader_create(participant, &shipsim_topic_simulation_status, NULL);
  l->helm_writer = shipsim_writer_create(participant, &shipsim_topic_helm_command);
  l->control_writer = shipsim_writer_create(participant, &shipsim_topic_control_request);
  if (l->station_id == NULL || l->station == NULL || l->state_reader < 0 ||
      l->description_reader < 0 || l->environment_reader < 0 || l->authority_reader < 0 ||
      l->status_reader < 0 || l->helm_writer < 0 || l->control_writer < 0) {
    helm_link_destroy(&l);
    return NULL;
  }
  dds_set_status_mask(l->state_reader, DDS_REQUESTED_DEADLINE_MISSED_STATUS);
  return l;
}

void helm_link_destroy(helm_link **link)
{
  if (link == NULL || *link == NULL)
    return;
  helm_link *l = *link;
  shipsim_station_link_destroy(&l->station);
  free(l->station_id);
  free(l);
  *link = NULL;
}

const char *helm_link_station(const helm_link *l)
{
  return l->station_id;
}

/* ---- samples ------------------------------------------------------------------------ */

static void take_status(helm_link *l, helm_world *w)
{
  shipsim_SimulationStatus s;
  void *samples[1] = {&s};
  dds_sample_info_t info;
  memset(&s, 0, sizeof s);
  while (dds_take(l->status_reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data) {
      w->server_known = true;
      copy(w->own_vessel, sizeof w->own_vessel, s.own_vessel_id);
      static const char *const states[] = {"starting", "running", "PAUSED", "waiting",
                                           "stopping"};
      copy(w->run_state, sizeof w->run_state, (unsigned)s.state < 5 ? states[s.state] : "?");
      if (!l->fixed_vessel && l->vessel_id[0] == '\0')
        copy(l->vessel_id, sizeof l->vessel_id, s.own_vessel_id);
    }
    shipsim_SimulationStatus_free(&s, DDS_FREE_CONTENTS);
    memset(&s, 0, sizeof s);
  }
}

static void fill_description(helm_world *w, const shipsim_VesselDescription *d)
{
  helm_vessel *v = &w->vessel;
  memset(v, 0, sizeof *v);
  v->known = true;
  copy(v->id, sizeof v->id, d->vessel_id);
  copy(v->name, sizeof v->name, d->name);
  v->rudder_count = d->rudders._length < HELM_MAX_RUDDERS ? d->rudders._length : HELM_MAX_RUDDERS;
  for (unsigned r = 0; r < v->rudder_count; r++)
    if (r == 0 || d->rudders._buffer[r].max_angle < v->max_rudder)
      v->max_rudder = d->rudders._buffer[r].max_angle;
  v->propulsor_count =
      d->propulsors._length < HELM_MAX_PROPULSORS ? d->propulsors._length : HELM_MAX_PROPULSORS;
  for (unsigned p = 0; p < v->propulsor_count; p++) {
    const shipsim_PropulsorDescription *pd = &d->propulsors._buffer[p];
    helm_propulsor *hp = &v->propulsors[p];
    copy(hp->name, sizeof hp->name, pd->name);
    hp->shaft = pd->kind == shipsim_PROPULSOR_SHAFT;
    hp->min_rpm = pd->min_rpm;
    hp->max_rpm = pd->max_rpm;
    hp->controllable_pitch = pd->controllable_pitch;
    hp->step_count = pd->telegraph._length < HELM_MAX_STEPS ? pd->telegraph._length : HELM_MAX_STEPS;
    for (unsigned k = 0; k < hp->step_count; k++) {
      hp->step[k] = (int)pd->telegraph._buffer[k].step;
      copy(hp->step_name[k], sizeof hp->step_name[k], pd->telegraph._buffer[k].name);
      hp->step_rpm[k] = pd->telegraph._buffer[k].rpm;
    }
  }
}

static void take_description(helm_link *l, helm_world *w)
{
  shipsim_VesselDescription d;
  void *samples[1] = {&d};
  dds_sample_info_t info;
  memset(&d, 0, sizeof d);
  while (dds_take(l->description_reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data && strcmp(d.vessel_id, l->vessel_id) == 0)
      fill_description(w, &d);
    shipsim_VesselDescription_free(&d, DDS_FREE_CONTENTS);
    memset(&d, 0, sizeof d);
  }
}

static void fill_state(helm_world *w, const shipsim_VesselState *st)
{
  helm_actuals *a = &w->state;
  a->known = true;
  a->sim_time_ns = st->sim_time_ns;
  a->step = st->step;
  a->heading = st->pose.yaw;
  a->rate_of_turn = st->velocity.yaw;
  a->speed_through_water = st->speed_through_water;
  a->speed_over_ground = st->speed_over_ground;
  a->course_over_ground = st->course_over_ground;
  a->rudder_count = st->rudders._length < HELM_MAX_RUDDERS ? st->rudders._length : HELM_MAX_RUDDERS;
  for (unsigned r = 0; r < a->rudder_count; r++) {
    a->rudder_order[r] = st->rudders._buffer[r].order;
    a->rudder_angle[r] = st->rudders._buffer[r].angle;
    a->rudder_failed[r] = st->rudders._buffer[r].failed;
  }
  a->propulsor_count =
      st->propulsors._length < HELM_MAX_PROPULSORS ? st->propulsors._length : HELM_MAX_PROPULSORS;
  for (unsigned p = 0; p < a->propulsor_count; p++) {
    a->rpm_order[p] = st->propulsors._buffer[p].rpm_order;
    a->rpm[p] = st->propulsors._buffer[p].rpm;
    a->pitch_order[p] = st->propulsors._buffer[p].pitch_ratio_order;
    a->propulsor_failed[p] = st->propulsors._buffer[p].failed;
  }
  a->mode = (helm_mode)st->steering.mode;
  a->tiller = (int)st->steering.nfu_tiller;
  a->heading_order = st->steering.heading_order;
  a->rot_limit = st->steering.rot_limit;
  a->rudder_limit = st->steering.rudder_limit;
}

static void take_state(helm_link *l, helm_world *w)
{
  shipsim_VesselState st;
  void *samples[1] = {&st};
  dds_sample_info_t info;
  memset(&st, 0, sizeof st);
  while (dds_take(l->state_reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data && strcmp(st.vessel_id, l->vessel_id) == 0) {
      fill_state(w, &st);
      if (l->resync_wanted) { /* taken in a later poll than the news (events come last) */
        w->resync++;
        l->resync_wanted = false;
      }
      w->silent = false;
      l->last_sim_ns = st.sim_time_ns;
    }
    shipsim_VesselState_free(&st, DDS_FREE_CONTENTS);
    memset(&st, 0, sizeof st);
  }
  dds_requested_deadline_missed_status_t missed;
  if (dds_get_requested_deadline_missed_status(l->state_reader, &missed) == DDS_RETCODE_OK &&
      missed.total_count_change > 0)
    w->silent = true;
}

static void take_environment(helm_link *l, helm_world *w)
{
  shipsim_Environment e;
  void *samples[1] = {&e};
  dds_sample_info_t info;
  memset(&e, 0, sizeof e);
  while (dds_take(l->environment_reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data) {
      w->environment_known = true;
      w->wind_speed = e.wind.speed;
      w->wind_direction = e.wind.direction;
      w->current_speed = e.current.speed;
      w->current_direction = e.current.direction;
    }
    shipsim_Environment_free(&e, DDS_FREE_CONTENTS);
    memset(&e, 0, sizeof e);
  }
}

static void take_authority(helm_link *l, helm_world *w)
{
  shipsim_ControlAuthority a;
  void *samples[1] = {&a};
  dds_sample_info_t info;
  memset(&a, 0, sizeof a);
  while (dds_take(l->authority_reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data && strcmp(a.vessel_id, l->vessel_id) == 0) {
      w->group_count = a.holders._length < HELM_MAX_GROUPS ? a.holders._length : HELM_MAX_GROUPS;
      for (unsigned k = 0; k < w->group_count; k++) {
        copy(w->group[k], sizeof w->group[k], a.holders._buffer[k].group);
        copy(w->holder[k], sizeof w->holder[k], a.holders._buffer[k].station_id);
      }
    }
    shipsim_ControlAuthority_free(&a, DDS_FREE_CONTENTS);
    memset(&a, 0, sizeof a);
  }
}

/* ---- events: answers, alarms, the log ------------------------------------------------ */

typedef struct event_context {
  helm_link *link;
  helm_world *world;
} event_context;

static void alarm_key(const shipsim_Event *e, char *key, size_t size)
{
  snprintf(key, size, "%.24s|%.24s|%.20s|%.20s", e->code, e->field, e->vessel_id,
           e->code[0] == 'c' ? e->station_id : "");
}

static void on_alarm(helm_world *w, const shipsim_Event *e)
{
  char key[96];
  alarm_key(e, key, sizeof key);
  unsigned found = w->alarm_count;
  for (unsigned i = 0; i < w->alarm_count; i++)
    if (strcmp(w->alarm_key[i], key) == 0)
      found = i;
  if (found < w->alarm_count) { /* take it out; an alarm goes back in at the end */
    memmove(w->alarm_key[found], w->alarm_key[found + 1],
            sizeof w->alarm_key[0] * (w->alarm_count - found - 1));
    memmove(w->alarm[found], w->alarm[found + 1], sizeof w->alarm[0] * (w->alarm_count - found - 1));
    w->alarm_count--;
  }
  if (e->kind != shipsim_EVENT_ALARM)
    return;
  if (w->alarm_count == HELM_MAX_ALARMS) {
    memmove(w->alarm_key[0], w->alarm_key[1], sizeof w->alarm_key[0] * (HELM_MAX_ALARMS - 1));
    memmove(w->alarm[0], w->alarm[1], sizeof w->alarm[0] * (HELM_MAX_ALARMS - 1));
    w->alarm_count--;
  }
  copy(w->alarm_key[w->alarm_count], sizeof w->alarm_key[0], key);
  copy(w->alarm[w->alarm_count], sizeof w->alarm[0], e->text);
  w->alarm_count++;
}

static void on_event(const shipsim_Event *e, void *context)
{
  event_context *c = context;
  helm_link *l = c->link;
  helm_world *w = c->world;
  if (e->kind == shipsim_EVENT_ALARM || e->kind == shipsim_EVENT_ALARM_CLEARED)
    on_alarm(w, e);
  const bool mine = strcmp(e->station_id, l->station_id) == 0;
  if (mine && e->command_id != 0 &&
      (e->kind == shipsim_EVENT_ACK || e->kind == shipsim_EVENT_REFUSED)) {
    stored_answer *a = &l->answers[l->next_answer];
    l->next_answer = (l->next_answer + 1) % ANSWERS;
    a->id = e->command_id;
    memset(&a->answer, 0, sizeof a->answer);
    a->answer.answered = true;
    a->answer.applied = e->kind == shipsim_EVENT_ACK;
    copy(a->answer.code, sizeof a->answer.code, e->code);
    copy(a->answer.field, sizeof a->answer.field, e->field);
    copy(a->answer.text, sizeof a->answer.text, e->text);
  }
  /* the orders in force may have changed behind this console's back */
  const bool for_vessel = e->vessel_id[0] == '\0' || strcmp(e->vessel_id, l->vessel_id) == 0;
  if ((mine && e->command_id != 0 && e->kind == shipsim_EVENT_REFUSED) ||
      (e->kind == shipsim_EVENT_NOTICE &&
       (strcmp(e->code, "reset") == 0 || strcmp(e->code, "scenario_loaded") == 0)) ||
      (for_vessel && e->kind == shipsim_EVENT_ACK && strcmp(e->station_id, "timeline") == 0))
    l->resync_wanted = true;
  /* the log: what concerns this vessel or this station */
  if (!mine && e->vessel_id[0] != '\0' && strcmp(e->vessel_id, l->vessel_id) != 0)
    return;
  static const char *const kinds[] = {"ok", "REFUSED", "ALARM", "cleared", "notice"};
  unsigned k = (unsigned)e->kind < 5 ? (unsigned)e->kind : 4;
  memmove(w->log[1], w->log[0], sizeof w->log[0] * (HELM_LOG_LINES - 1));
  snprintf(w->log[0], sizeof w->log[0], "%8.1f s %-7s %s", (double)e->sim_time_ns * 1e-9,
           kinds[k], e->text);
  if (w->log_count < HELM_LOG_LINES)
    w->log_count++;
}

void helm_link_poll(helm_link *l, helm_world *w)
{
  shipsim_station_link_heartbeat(l->station, l->last_sim_ns, false);
  take_status(l, w);
  if (l->vessel_id[0] == '\0')
    return; /* the latched samples wait in their readers until we know which is ours */
  take_description(l, w);
  take_state(l, w);
  take_environment(l, w);
  take_authority(l, w);
  event_context c = {l, w};
  shipsim_station_link_take_events(l->station, on_event, &c);
}

bool helm_link_start(helm_link *l, helm_world *w, double timeout, char *error, size_t size)
{
  const double end = shipsim_client_now() + timeout;
  while (!(w->server_known && l->vessel_id[0] != '\0')) {
    if (shipsim_client_now() >= end) {
      snprintf(error, size, "no shipsim server within %g s", timeout);
      return false;
    }
    helm_link_poll(l, w);
    shipsim_client_sleep(0.01);
  }
  double remaining = end - shipsim_client_now();
  if (!shipsim_station_link_wait_joined(l->station, remaining > 1.0 ? remaining : 1.0, NULL,
                                        NULL)) {
    snprintf(error, size, "the server did not announce station '%s'", l->station_id);
    return false;
  }
  while (!w->vessel.known) {
    if (shipsim_client_now() >= end) {
      snprintf(error, size, "the server describes no vessel '%s'", l->vessel_id);
      return false;
    }
    helm_link_poll(l, w);
    shipsim_client_sleep(0.01);
  }
  remaining = end - shipsim_client_now();
  if (!shipsim_client_wait_matched(l->helm_writer, remaining > 1.0 ? remaining : 1.0, l->station) ||
      !shipsim_client_wait_matched(l->control_writer, 1.0, l->station)) {
    snprintf(error, size, "the server does not read HelmCommand / ControlRequest");
    return false;
  }
  helm_link_poll(l, w);
  return true;
}

/* ---- commands ----------------------------------------------------------------------- */

uint64_t helm_link_send(helm_link *l, const helm_command *c)
{
  shipsim_EngineOrder engines[HELM_MAX_PROPULSORS];
  memset(engines, 0, sizeof engines);
  for (unsigned k = 0; k < c->engine_count; k++) {
    engines[k].propulsor = c->engines[k].propulsor;
    engines[k].mode = c->engines[k].telegraph ? shipsim_ENGINE_TELEGRAPH : shipsim_ENGINE_RPM;
    engines[k].telegraph_step = c->engines[k].step;
    engines[k].rpm = c->engines[k].rpm;
    engines[k].pitch_ratio = c->engines[k].pitch_ratio;
  }
  const uint64_t id = shipsim_station_link_next_command_id(l->station);
  shipsim_HelmCommand h;
  memset(&h, 0, sizeof h);
  h.vessel_id = l->vessel_id;
  h.station_id = l->station_id;
  h.schema_version = shipsim_SCHEMA_VERSION;
  h.command_id = id;
  h.sim_time_ns = l->last_sim_ns;
  h.steering_valid = c->steering;
  h.steering_mode = (shipsim_SteeringMode)c->mode;
  h.rudder_order = c->rudder;
  h.nfu_tiller = c->tiller;
  h.heading_order = c->heading;
  h.rot_limit = c->rot_limit;
  h.rudder_limit = c->rudder_limit;
  h.engines._buffer = engines;
  h.engines._length = h.engines._maximum = c->engine_count;
  return dds_write(l->helm_writer, &h) < 0 ? 0 : id;
}

uint64_t helm_link_control(helm_link *l, int action, const char *group)
{
  const uint64_t id = shipsim_station_link_next_command_id(l->station);
  shipsim_ControlRequest r = {.vessel_id = l->vessel_id,
                              .station_id = l->station_id,
                              .schema_version = shipsim_SCHEMA_VERSION,
                              .command_id = id,
                              .action = (shipsim_ControlAction)action,
                              .group = (char *)group,
                              .target_station = ""};
  return dds_write(l->control_writer, &r) < 0 ? 0 : id;
}

bool helm_link_answer(helm_link *l, uint64_t id, shipsim_client_answer *out)
{
  for (unsigned i = 0; i < ANSWERS; i++) {
    if (l->answers[i].id == id && id != 0) {
      *out = l->answers[i].answer;
      return true;
    }
  }
  return false;
}

bool helm_link_wait_answer(helm_link *l, helm_world *w, uint64_t id, double timeout,
                           shipsim_client_answer *out)
{
  const double end = shipsim_client_now() + timeout;
  memset(out, 0, sizeof *out);
  do {
    helm_link_poll(l, w);
    if (helm_link_answer(l, id, out))
      return true;
    shipsim_client_sleep(0.002);
  } while (shipsim_client_now() < end);
  snprintf(out->text, sizeof out->text, "no answer from the server within %g s", timeout);
  return false;
}

bool helm_holds(const helm_world *w, const char *station, const char *group)
{
  for (unsigned k = 0; k < w->group_count; k++)
    if (strcmp(w->group[k], group) == 0)
      return strcmp(w->holder[k], station) == 0;
  return false;
}
