/*
 * authority.c — control authority over the actuator groups of each vessel
 * (shipsim/authority.h; the rules are written there and in docs/authority.md).
 *
 * Per vessel, slot 0 is "steering" (present when the vessel has a rudder) and slot 1 + p
 * is "propulsor:p". A request names one group or a set ("propulsors", "all"); it is
 * checked for every group of the set before any holder changes, so it is applied whole
 * or not at all. Every change of a holder stamps the time, grows the generation number
 * and is announced with a NOTICE "control"; a change of the steering holder lets go of a
 * held non-follow-up tiller (the rudder stops where it is); a holder lost with its station raises an
 * ALARM "control_lost" that is cleared when somebody takes the group again.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "session_internal.h"

#define STEERING_SLOT 0u
#define GROUP_TOPIC "ControlRequest"

typedef struct group_set {
  bool member[SHIPSIM_MAX_GROUPS];
} group_set;

static bool is_timeline(const char *station_id)
{
  return strcmp(station_id, SESSION_TIMELINE_STATION) == 0;
}

bool shipsim_station_is_instructor(const shipsim_station *station)
{
  return station != NULL &&
         (strcmp(station->role, "instructor") == 0 || strcmp(station->role, "script") == 0);
}

static unsigned slot_count(const shipsim_vessel_config *c)
{
  return 1u + c->propulsor_count;
}

static bool slot_exists(const shipsim_vessel_config *c, unsigned slot)
{
  return slot == STEERING_SLOT ? c->rudder_count > 0 : slot < slot_count(c);
}

static void slot_name(unsigned slot, char *buffer, size_t size)
{
  if (slot == STEERING_SLOT)
    snprintf(buffer, size, "steering");
  else
    snprintf(buffer, size, "propulsor:%u", slot - 1u);
}

static const shipsim_vessel_config *config_of(const shipsim_session *s, unsigned vessel)
{
  return shipsim_vessel_config_of(s->vessels[vessel]);
}

/* Is the order's sender allowed to move `slot`? Fills why if not. */
static int check_slot(const shipsim_session *s, unsigned vessel, unsigned slot,
                      const char *station_id, shipsim_refusal *why)
{
  const char *holder = s->authority[vessel].holder[slot];
  if (is_timeline(station_id) || strcmp(holder, station_id) == 0)
    return SHIPSIM_OK;
  char group[32];
  slot_name(slot, group, sizeof group);
  const char *vessel_id = shipsim_session_vessel_id(s, vessel);
  if (holder[0] == '\0')
    return shipsim_refuse(why, SHIPSIM_REFUSAL_NO_AUTHORITY, "station_id",
                          "nobody holds %s of %.64s: ask for control (ControlRequest) first",
                          group, vessel_id);
  return shipsim_refuse(why, SHIPSIM_REFUSAL_NO_AUTHORITY, "station_id",
                        "%s of %.64s is held by station '%.64s'", group, vessel_id, holder);
}

int shipsim__authority_check_helm(const shipsim_session *s, unsigned vessel,
                                  const shipsim_helm_order *o, shipsim_refusal *why)
{
  if (o->steering_valid && check_slot(s, vessel, STEERING_SLOT, o->station_id, why) != SHIPSIM_OK)
    return SHIPSIM_E_REFUSED;
  const unsigned count = slot_count(config_of(s, vessel)) - 1u;
  for (unsigned k = 0; k < o->engine_count; k++)
    if (o->engines[k].propulsor < count &&
        check_slot(s, vessel, 1u + o->engines[k].propulsor, o->station_id, why) != SHIPSIM_OK)
      return SHIPSIM_E_REFUSED;
  return SHIPSIM_OK;
}

int shipsim__authority_check_thrusters(const shipsim_session *s, unsigned vessel,
                                       const shipsim_thruster_order *o, shipsim_refusal *why)
{
  const unsigned count = slot_count(config_of(s, vessel)) - 1u;
  for (unsigned k = 0; k < o->propulsor_count; k++)
    if (o->propulsors[k].propulsor < count &&
        check_slot(s, vessel, 1u + o->propulsors[k].propulsor, o->station_id, why) != SHIPSIM_OK)
      return SHIPSIM_E_REFUSED;
  return SHIPSIM_OK;
}

/* "steering", "propulsor:N", "propulsors", "all" -> the set of slots of this vessel. */
static int parse_group(const shipsim_vessel_config *c, const char *group, group_set *out,
                       shipsim_refusal *why)
{
  memset(out, 0, sizeof *out);
  if (group == NULL || group[0] == '\0')
    return shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, "group", "the request names no group");
  if (strcmp(group, "steering") == 0) {
    if (c->rudder_count == 0)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "group",
                            "this vessel has no rudder, so no steering group");
    out->member[STEERING_SLOT] = true;
    return SHIPSIM_OK;
  }
  if (strcmp(group, "propulsors") == 0 || strcmp(group, "all") == 0) {
    bool all = strcmp(group, "all") == 0;
    bool any = false;
    for (unsigned slot = all ? 0u : 1u; slot < slot_count(c); slot++)
      if (slot_exists(c, slot))
        any = out->member[slot] = true;
    if (!any)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "group",
                            "this vessel has nothing for group '%s'", group);
    return SHIPSIM_OK;
  }
  if (strncmp(group, "propulsor:", 10) == 0 && group[10] >= '0' && group[10] <= '9') {
    char *end = NULL;
    unsigned long n = strtoul(group + 10, &end, 10);
    if (*end == '\0' && strlen(group + 10) <= 3) {
      if (n >= c->propulsor_count)
        return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "group",
                              "propulsor %lu does not exist (the vessel has %u)", n,
                              c->propulsor_count);
      out->member[1u + (unsigned)n] = true;
      return SHIPSIM_OK;
    }
  }
  return shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, "group",
                        "group '%.40s' is not steering, propulsor:N, propulsors or all", group);
}

/* Comma-separated names of the slots in `set`. */
static void set_names(const group_set *set, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  for (unsigned slot = 0; slot < SHIPSIM_MAX_GROUPS && used + 1 < size; slot++) {
    if (!set->member[slot])
      continue;
    char name[32];
    slot_name(slot, name, sizeof name);
    int n = snprintf(buffer + used, size - used, "%s%s", used > 0 ? ", " : "", name);
    if (n < 0)
      break;
    used += (size_t)n;
  }
}

/* Put `station` (or nobody, "") in charge of `slot`, announcing the change. */
static void set_holder(shipsim_session *s, unsigned vessel, unsigned slot, const char *station,
                       const char *why)
{
  session_authority *a = &s->authority[vessel];
  if (strcmp(a->holder[slot], station) == 0)
    return;
  char group[32], previous[64];
  slot_name(slot, group, sizeof group);
  snprintf(previous, sizeof previous, "%s", a->holder[slot]);
  snprintf(a->holder[slot], sizeof a->holder[slot], "%s", station);
  a->since_ns[slot] = s->time_ns;
  s->authority_generation++;
  if (slot == STEERING_SLOT) /* nobody is holding the old holder's tiller any more */
    shipsim__steering_let_go(s, vessel);
  const char *vessel_id = shipsim_session_vessel_id(s, vessel);
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_NOTICE, vessel_id, station,
                         0, NULL, group, "control", "%s of %s: %s -> %s (%s)", group, vessel_id,
                         previous[0] != '\0' ? previous : "nobody",
                         station[0] != '\0' ? station : "nobody", why);
  if (station[0] != '\0' && a->lost[slot]) {
    a->lost[slot] = false;
    shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_ALARM_CLEARED, vessel_id,
                           station, 0, NULL, group, "control_lost",
                           "%s of %s is held again, by station '%s'", group, vessel_id, station);
  }
}

static void ack(shipsim_session *s, const shipsim_control_request *r, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

static void ack(shipsim_session *s, const shipsim_control_request *r, const char *format, ...)
{
  shipsim_event e;
  memset(&e, 0, sizeof e);
  e.severity = SHIPSIM_SEVERITY_INFO;
  e.kind = SHIPSIM_EVENT_ACK;
  snprintf(e.vessel_id, sizeof e.vessel_id, "%s", r->vessel_id);
  snprintf(e.station_id, sizeof e.station_id, "%s", r->station_id);
  e.command_id = r->command_id;
  snprintf(e.topic, sizeof e.topic, "%s", GROUP_TOPIC);
  snprintf(e.code, sizeof e.code, "applied");
  va_list ap;
  va_start(ap, format);
  vsnprintf(e.text, sizeof e.text, format, ap);
  va_end(ap);
  shipsim_session_post_event(s, &e);
}

/* The checks of one action on a set, before anything changes. */
static int check_action(const shipsim_session *s, unsigned vessel,
                        const shipsim_control_request *r, const shipsim_station *sender,
                        const group_set *set, shipsim_refusal *why)
{
  const session_authority *a = &s->authority[vessel];
  switch (r->action) {
  case SHIPSIM_CONTROL_REQUEST:
    for (unsigned slot = 0; slot < SHIPSIM_MAX_GROUPS; slot++) {
      const char *holder = a->holder[slot];
      if (set->member[slot] && holder[0] != '\0' && strcmp(holder, r->station_id) != 0) {
        char group[32];
        slot_name(slot, group, sizeof group);
        return shipsim_refuse(why, SHIPSIM_REFUSAL_NO_AUTHORITY, "group",
                              "%s of %.64s is held by station '%.64s'; it must release it, or "
                              "the instructor grant it",
                              group, r->vessel_id, holder);
      }
    }
    return SHIPSIM_OK;
  case SHIPSIM_CONTROL_RELEASE:
    for (unsigned slot = 0; slot < SHIPSIM_MAX_GROUPS; slot++)
      if (set->member[slot] && strcmp(a->holder[slot], r->station_id) == 0)
        return SHIPSIM_OK;
    return shipsim_refuse(why, SHIPSIM_REFUSAL_STATE, "group",
                          "station '%.64s' holds none of '%.40s' of %.64s", r->station_id,
                          r->group, r->vessel_id);
  case SHIPSIM_CONTROL_GRANT: {
    if (!shipsim_station_is_instructor(sender))
      break;
    if (r->target_station == NULL || r->target_station[0] == '\0')
      return shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, "target_station",
                            "a grant names the station to give control to");
    const shipsim_station *target = shipsim_session_find_station(s, r->target_station);
    if (target == NULL || !target->alive)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_UNKNOWN_STATION, "target_station",
                            "station '%.64s' is not a live station of this session",
                            r->target_station);
    return SHIPSIM_OK;
  }
  case SHIPSIM_CONTROL_REVOKE:
  case SHIPSIM_CONTROL_OVERRIDE:
    if (!shipsim_station_is_instructor(sender))
      break;
    return SHIPSIM_OK;
  default:
    return shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, "action", "unknown control action %d",
                          (int)r->action);
  }
  return shipsim_refuse(why, SHIPSIM_REFUSAL_NO_AUTHORITY, "action",
                        "only an instructor may grant, revoke or override control; station "
                        "'%.64s' has role '%.32s'",
                        r->station_id, sender != NULL ? sender->role : "");
}

int shipsim_session_control(shipsim_session *s, const shipsim_control_request *r,
                            const char *topic, shipsim_refusal *why)
{
  shipsim_refusal local;
  shipsim_refusal *w = why != NULL ? why : &local;
  memset(w, 0, sizeof *w);
  group_set set;
  int vessel = -1;
  const shipsim_station *sender = NULL;
  if (r->vessel_id == NULL || r->station_id == NULL || r->station_id[0] == '\0') {
    shipsim_refuse(w, SHIPSIM_REFUSAL_MALFORMED, r->vessel_id == NULL ? "vessel_id" : "station_id",
                   "the request has no %s", r->vessel_id == NULL ? "vessel_id" : "station_id");
    goto refused;
  }
  vessel = shipsim_session_find_vessel(s, r->vessel_id);
  if (vessel < 0) {
    shipsim_refuse(w, SHIPSIM_REFUSAL_UNKNOWN_VESSEL, "vessel_id",
                   "there is no vessel '%.64s' in this session", r->vessel_id);
    goto refused;
  }
  if (is_timeline(r->station_id)) {
    shipsim_refuse(w, SHIPSIM_REFUSAL_MALFORMED, "station_id",
                   "the timeline needs no control; it is not a station");
    goto refused;
  }
  if (shipsim__session_check_station(s, r->station_id, w) != SHIPSIM_OK)
    goto refused;
  sender = shipsim_session_find_station(s, r->station_id);
  if (parse_group(config_of(s, (unsigned)vessel), r->group, &set, w) != SHIPSIM_OK ||
      check_action(s, (unsigned)vessel, r, sender, &set, w) != SHIPSIM_OK)
    goto refused;

  char names[200];
  set_names(&set, names, sizeof names);
  const unsigned v = (unsigned)vessel;
  for (unsigned slot = 0; slot < SHIPSIM_MAX_GROUPS; slot++) {
    if (!set.member[slot])
      continue;
    switch (r->action) {
    case SHIPSIM_CONTROL_REQUEST:
      set_holder(s, v, slot, r->station_id, "requested");
      break;
    case SHIPSIM_CONTROL_RELEASE:
      if (strcmp(s->authority[v].holder[slot], r->station_id) == 0)
        set_holder(s, v, slot, "", "released");
      break;
    case SHIPSIM_CONTROL_GRANT:
      set_holder(s, v, slot, r->target_station, "granted by the instructor");
      break;
    case SHIPSIM_CONTROL_REVOKE:
      set_holder(s, v, slot, "", "revoked by the instructor");
      break;
    case SHIPSIM_CONTROL_OVERRIDE:
      set_holder(s, v, slot, r->station_id, "taken over by the instructor");
      break;
    }
  }
  switch (r->action) {
  case SHIPSIM_CONTROL_REQUEST:
    ack(s, r, "%s of %s: control granted to %s", names, r->vessel_id, r->station_id);
    break;
  case SHIPSIM_CONTROL_RELEASE:
    ack(s, r, "%s of %s: released by %s; the orders in force stay", names, r->vessel_id,
        r->station_id);
    break;
  case SHIPSIM_CONTROL_GRANT:
    ack(s, r, "%s of %s: control granted to %s", names, r->vessel_id, r->target_station);
    break;
  case SHIPSIM_CONTROL_REVOKE:
    ack(s, r, "%s of %s: control revoked; nobody holds it", names, r->vessel_id);
    break;
  case SHIPSIM_CONTROL_OVERRIDE:
    ack(s, r, "%s of %s: taken over by %s", names, r->vessel_id, r->station_id);
    break;
  }
  return SHIPSIM_OK;

refused:
  shipsim__session_refused(s, r->vessel_id != NULL ? r->vessel_id : "", r->station_id, r->command_id,
                           topic, w);
  return SHIPSIM_E_REFUSED;
}

void shipsim__authority_station_gone(shipsim_session *s, const char *station_id, bool lost)
{
  for (unsigned v = 0; v < s->vessel_count; v++) {
    session_authority *a = &s->authority[v];
    for (unsigned slot = 0; slot < SHIPSIM_MAX_GROUPS; slot++) {
      if (strcmp(a->holder[slot], station_id) != 0)
        continue;
      set_holder(s, v, slot, "", lost ? "station lost" : "station left");
      if (!lost)
        continue;
      a->lost[slot] = true;
      char group[32];
      slot_name(slot, group, sizeof group);
      const char *vessel_id = shipsim_session_vessel_id(s, v);
      shipsim__session_event(s, SHIPSIM_SEVERITY_ALARM, SHIPSIM_EVENT_ALARM, vessel_id, station_id,
                             0, NULL, group, "control_lost",
                             "station '%s' lost control of %s of %s: no heartbeat; nobody "
                             "holds it now, the orders in force are kept",
                             station_id, group, vessel_id);
    }
  }
}

unsigned shipsim_session_authority(const shipsim_session *s, unsigned vessel,
                                   shipsim_authority_holder out[SHIPSIM_MAX_GROUPS])
{
  if (vessel >= s->vessel_count)
    return 0;
  const shipsim_vessel_config *c = config_of(s, vessel);
  const session_authority *a = &s->authority[vessel];
  unsigned n = 0;
  for (unsigned slot = 0; slot < slot_count(c) && slot < SHIPSIM_MAX_GROUPS; slot++) {
    if (!slot_exists(c, slot))
      continue;
    slot_name(slot, out[n].group, sizeof out[n].group);
    snprintf(out[n].station_id, sizeof out[n].station_id, "%s", a->holder[slot]);
    out[n].since_ns = a->since_ns[slot];
    n++;
  }
  return n;
}

uint64_t shipsim_session_authority_generation(const shipsim_session *s)
{
  return s->authority_generation;
}
