/*
 * session_stations.c — who has joined the session, and the queue of events the session
 * tells them (shipsim/session.h).
 *
 * Stations are known by their heartbeats. The table is bounded (SESSION_MAX_STATIONS):
 * a peer inventing station ids cannot make the server grow. A station id that is alive
 * belongs to the origin that first claimed it; another origin claiming it is refused as
 * impersonation until the first has been silent past the timeout.
 * The event queue is a ring; when the bridge falls behind, the oldest event is dropped
 * and counted.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "session_internal.h"

static void copy(char *dst, size_t size, const char *src)
{
  snprintf(dst, size, "%s", src != NULL ? src : "");
}

void shipsim__session_event(shipsim_session *s, shipsim_severity severity,
                            shipsim_event_kind kind, const char *vessel_id,
                            const char *station_id, uint64_t command_id, const char *topic,
                            const char *field, const char *code, const char *format, ...)
{
  shipsim_event e;
  memset(&e, 0, sizeof e);
  e.severity = severity;
  e.kind = kind;
  copy(e.vessel_id, sizeof e.vessel_id, vessel_id);
  copy(e.station_id, sizeof e.station_id, station_id);
  e.command_id = command_id;
  copy(e.topic, sizeof e.topic, topic);
  copy(e.field, sizeof e.field, field);
  copy(e.code, sizeof e.code, code);
  va_list ap;
  va_start(ap, format);
  vsnprintf(e.text, sizeof e.text, format, ap);
  va_end(ap);
  shipsim_session_post_event(s, &e);
}

void shipsim_session_post_event(shipsim_session *s, const shipsim_event *event)
{
  shipsim_event *slot;
  if (s->event_count == SESSION_EVENT_QUEUE) {
    s->event_head = (s->event_head + 1) % SESSION_EVENT_QUEUE;
    s->event_count--;
    s->counters.events_dropped++;
  }
  slot = &s->events[(s->event_head + s->event_count) % SESSION_EVENT_QUEUE];
  *slot = *event;
  slot->sim_time_ns = s->time_ns;
  s->event_count++;
}

bool shipsim_session_pop_event(shipsim_session *s, shipsim_event *out)
{
  if (s->event_count == 0)
    return false;
  *out = s->events[s->event_head];
  s->event_head = (s->event_head + 1) % SESSION_EVENT_QUEUE;
  s->event_count--;
  return true;
}

void shipsim__session_refused(shipsim_session *s, const char *vessel_id, const char *station_id,
                              uint64_t command_id, const char *topic, const shipsim_refusal *why)
{
  s->counters.commands_refused++;
  if (why->code > SHIPSIM_REFUSAL_NONE && why->code < SHIPSIM_REFUSAL_COUNT)
    s->counters.refused_by_code[why->code]++;
  /* A process inventing station ids (hundreds of keys) must not wash the event log that
   * every console reads: refusals of stations the session does not know are announced at
   * most SESSION_STRANGER_EVENTS per simulated second; the rest are counted in status, and
   * how many went unannounced is said once the next window opens. */
  const shipsim_station *known = shipsim_session_find_station(s, station_id);
  if (known == NULL || !known->alive) {
    if (s->time_ns - s->stranger_window_ns >= SESSION_STRANGER_WINDOW_NS ||
        s->time_ns < s->stranger_window_ns) {
      if (s->stranger_quiet > 0)
        shipsim__session_event(s, SHIPSIM_SEVERITY_WARNING, SHIPSIM_EVENT_NOTICE, "", "", 0,
                               topic, NULL, "refusals_unannounced",
                               "%llu more refusals of unknown stations were counted in "
                               "status but not announced",
                               (unsigned long long)s->stranger_quiet);
      s->stranger_window_ns = s->time_ns;
      s->stranger_events = 0;
      s->stranger_quiet = 0;
    }
    if (s->stranger_events >= SESSION_STRANGER_EVENTS) {
      s->stranger_quiet++;
      return;
    }
    s->stranger_events++;
  }
  shipsim__session_event(s, SHIPSIM_SEVERITY_WARNING, SHIPSIM_EVENT_REFUSED, vessel_id,
                         station_id, command_id, topic, why->field,
                         shipsim_refusal_code_name(why->code), "%s", why->text);
}

static shipsim_station *find(shipsim_session *s, const char *id)
{
  for (unsigned i = 0; i < s->station_count; i++)
    if (strcmp(s->stations[i].station_id, id) == 0)
      return &s->stations[i];
  return NULL;
}

int shipsim__session_check_station(const shipsim_session *s, const char *station_id,
                                   shipsim_refusal *why)
{
  if (strcmp(station_id, SESSION_TIMELINE_STATION) == 0)
    return SHIPSIM_OK;
  const shipsim_station *st = shipsim_session_find_station(s, station_id);
  if (st == NULL)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_UNKNOWN_STATION, "station_id",
                          "station '%.64s' has not announced itself with a heartbeat", station_id);
  if (!st->alive)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_UNKNOWN_STATION, "station_id",
                          "station '%.64s' has stopped sending heartbeats", station_id);
  return SHIPSIM_OK;
}

int shipsim_session_heartbeat(shipsim_session *s, const shipsim_station *station, double now_wall,
                              shipsim_refusal *why)
{
  shipsim_refusal local;
  shipsim_refusal *r = why != NULL ? why : &local;
  if (station->station_id[0] == '\0' ||
      strcmp(station->station_id, SESSION_TIMELINE_STATION) == 0) {
    shipsim_refuse(r, SHIPSIM_REFUSAL_MALFORMED, "station_id",
                   "a station id must be non-empty and not '%s'", SESSION_TIMELINE_STATION);
    goto refused;
  }
  shipsim_station *st = find(s, station->station_id);
  if (st != NULL && st->alive && strcmp(st->origin, station->origin) != 0) {
    shipsim_refuse(r, SHIPSIM_REFUSAL_IMPERSONATION, "station_id",
                   "station id '%.64s' is already in use by %.96s; %.96s may not claim it",
                   station->station_id, st->origin, station->origin);
    goto refused;
  }
  bool joined = st == NULL || !st->alive;
  if (joined && station->participant[0] != '\0') {
    unsigned same = 0;
    for (unsigned i = 0; i < s->station_count; i++)
      same += s->stations[i].alive &&
              strcmp(s->stations[i].participant, station->participant) == 0;
    if (same >= SHIPSIM_STATIONS_PER_PARTICIPANT) {
      shipsim_refuse(r, SHIPSIM_REFUSAL_RATE_LIMITED, "station_id",
                     "participant %.31s already runs %d live stations", station->participant,
                     SHIPSIM_STATIONS_PER_PARTICIPANT);
      goto refused;
    }
  }
  if (st == NULL) {
    if (s->station_count == SESSION_MAX_STATIONS) {
      /* Reuse the slot of a station that has gone, if any. */
      for (unsigned i = 0; i < s->station_count && st == NULL; i++)
        if (!s->stations[i].alive)
          st = &s->stations[i];
      if (st == NULL) {
        shipsim_refuse(r, SHIPSIM_REFUSAL_RATE_LIMITED, "station_id",
                       "the session already has %d live stations", SESSION_MAX_STATIONS);
        goto refused;
      }
    } else {
      st = &s->stations[s->station_count++];
    }
  }
  *st = *station;
  st->alive = true;
  st->last_heard_wall = now_wall;
  st->last_heard_sim_ns = s->time_ns;
  if (joined)
    shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_NOTICE, st->vessel_id,
                           st->station_id, 0, "StationHeartbeat", NULL, "joined",
                           "station '%s' (%s) joined from %s", st->station_id, st->role,
                           st->origin);
  return SHIPSIM_OK;

refused:
  shipsim__session_refused(s, station->vessel_id, station->station_id, 0, "StationHeartbeat", r);
  return SHIPSIM_E_REFUSED;
}

void shipsim_session_expire_stations(shipsim_session *s, double now_wall, double timeout)
{
  for (unsigned i = 0; i < s->station_count; i++) {
    shipsim_station *st = &s->stations[i];
    if (st->alive && now_wall - st->last_heard_wall > timeout) {
      st->alive = false;
      shipsim__session_event(s, SHIPSIM_SEVERITY_ALARM, SHIPSIM_EVENT_ALARM, st->vessel_id,
                             st->station_id, 0, "StationHeartbeat", NULL, "station_lost",
                             "station '%s' (%s) has sent no heartbeat for %.1f s", st->station_id,
                             st->role, now_wall - st->last_heard_wall);
      shipsim__authority_station_gone(s, st->station_id, true);
    }
  }
}

unsigned shipsim_session_station_count(const shipsim_session *s)
{
  return s->station_count;
}

const shipsim_station *shipsim_session_station(const shipsim_session *s, unsigned index)
{
  return index < s->station_count ? &s->stations[index] : NULL;
}

const shipsim_station *shipsim_session_find_station(const shipsim_session *s,
                                                    const char *station_id)
{
  for (unsigned i = 0; i < s->station_count; i++)
    if (strcmp(s->stations[i].station_id, station_id) == 0)
      return &s->stations[i];
  return NULL;
}

void shipsim_session_station_left(shipsim_session *s, const char *station_id)
{
  shipsim_station *st = find(s, station_id);
  if (st == NULL || !st->alive)
    return;
  st->alive = false;
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_NOTICE, st->vessel_id,
                         st->station_id, 0, "StationHeartbeat", NULL, "left",
                         "station '%s' (%s) left", st->station_id, st->role);
  shipsim__authority_station_gone(s, st->station_id, false);
}

void shipsim_session_count_refusals(shipsim_session *s, shipsim_refusal_code code, uint64_t count)
{
  s->counters.commands_refused += count;
  if (code > SHIPSIM_REFUSAL_NONE && code < SHIPSIM_REFUSAL_COUNT)
    s->counters.refused_by_code[code] += count;
}

void shipsim_session_adopt_stations(shipsim_session *s, const shipsim_session *from)
{
  memcpy(s->stations, from->stations, sizeof s->stations);
  s->station_count = from->station_count;
  for (unsigned i = 0; i < s->station_count; i++)
    s->stations[i].last_heard_sim_ns = 0;
}
