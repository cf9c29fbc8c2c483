/*
 * faults.c — injected faults and what they do to the actuators (shipsim/faults.h).
 *
 * The faults live in a bounded table of the session (SESSION_MAX_FAULTS). Once per tick,
 * before the vessel steps, shipsim__faults_tick puts the vessel's actuator faults on its
 * actuator state (through shipsim_vessel_set_state, so actuators.c is left as it is):
 *   rudder jam        failed = true: shipsim_actuators_step does not move it
 *   steering pump     failed = true, and the angle is moved here towards the order at
 *                     factor x max_rate_deg_s: the rudder moves at the reduced rate
 *   engine trip       failed = true, and the rpm is run down here towards 0 at
 *                     max_rpm_rate (rev/min per s), whatever the order
 *   thruster failure  failed = true, rpm = 0: not driven (a stopped propeller in the flow
 *                     still drags; the force model gives that drag)
 * A jam wins over a pump failure on the same rudder, a thruster failure over a trip.
 * Clearing the last fault of an actuator sets failed = false at once; the actuator then
 * follows its order at the normal rate from where it is.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "session_internal.h"
#include "shipsim/scalar_math.h"

static const char *const kind_names[SHIPSIM_FAULT_KIND_COUNT] = {
    "rudder_jam",  "steering_pump", "engine_trip", "thruster_failure",
    "gnss_dropout", "gnss_freeze",  "gnss_jump",   "gyro_drift",
    "gyro_freeze",  "mru_dropout",  "wind_sensor_dropout",
    "gnss_drift",   "gyro_dropout", "gyro_jump",   "mru_freeze",
    "mru_drift",    "mru_jump",     "wind_sensor_freeze", "wind_sensor_drift",
    "wind_sensor_jump"};

const char *shipsim_fault_kind_name(shipsim_fault_kind kind)
{
  return (unsigned)kind < SHIPSIM_FAULT_KIND_COUNT ? kind_names[kind] : "unknown";
}

bool shipsim_fault_kind_is_actuator(shipsim_fault_kind kind)
{
  return kind <= SHIPSIM_FAULT_THRUSTER_FAILURE;
}

static bool on_rudder(shipsim_fault_kind kind)
{
  return kind == SHIPSIM_FAULT_RUDDER_JAM || kind == SHIPSIM_FAULT_STEERING_PUMP;
}

/* Index of the fault of kind on target of vessel_id, or -1. */
static int find(const shipsim_session *s, const char *vessel_id, shipsim_fault_kind kind,
                unsigned target)
{
  for (unsigned i = 0; i < s->fault_count; i++)
    if (s->faults[i].kind == kind && s->faults[i].target == target &&
        strcmp(s->faults[i].vessel_id, vessel_id) == 0)
      return (int)i;
  return -1;
}

/* Check an order; returns the vessel index or -1 with why filled. */
static int check(const shipsim_session *s, const shipsim_fault_order *o, bool clearing,
                 shipsim_refusal *why)
{
  const char *vessel_id = o->vessel_id != NULL && o->vessel_id[0] != '\0'
                              ? o->vessel_id
                              : shipsim_session_own_vessel_id(s);
  int vessel = shipsim_session_find_vessel(s, vessel_id);
  if (vessel < 0) {
    shipsim_refuse(why, SHIPSIM_REFUSAL_UNKNOWN_VESSEL, "fault.vessel_id",
                   "there is no vessel '%.64s' in this session", vessel_id);
    return -1;
  }
  if ((unsigned)o->kind >= SHIPSIM_FAULT_KIND_COUNT) {
    shipsim_refuse(why, SHIPSIM_REFUSAL_MALFORMED, "fault.kind", "unknown fault kind %d",
                   (int)o->kind);
    return -1;
  }
  const shipsim_vessel_config *c = shipsim_vessel_config_of(s->vessels[vessel]);
  unsigned count = on_rudder(o->kind)                       ? c->rudder_count
                   : shipsim_fault_kind_is_actuator(o->kind) ? c->propulsor_count
                   : shipsim__session_sensor_count(s, (unsigned)vessel, o->kind);
  const char *what = on_rudder(o->kind)                       ? "rudder"
                     : shipsim_fault_kind_is_actuator(o->kind) ? "propulsor"
                                                               : "sensor";
  if (o->target >= count) {
    shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "fault.target",
                   "%s %u does not exist (%.64s has %u)", what, o->target, vessel_id, count);
    return -1;
  }
  if (clearing)
    return vessel;
  if (!isfinite(o->value)) {
    shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, "fault.value", "fault.value is not finite");
    return -1;
  }
  if (o->kind == SHIPSIM_FAULT_STEERING_PUMP && !(o->value >= 0.0 && o->value < 1.0)) {
    shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "fault.value",
                   "a pump failure leaves the gear a rate factor from 0 (the default %.1f) "
                   "to below 1, got %g", SHIPSIM_STEERING_PUMP_DEFAULT_FACTOR, o->value);
    return -1;
  }
  return vessel;
}

/* A sentence naming the fault, for events and acknowledgements. */
static void describe(const shipsim_session *s, unsigned vessel, const shipsim_fault *f,
                     char *text, size_t size)
{
  const shipsim_vessel_config *c = shipsim_vessel_config_of(s->vessels[vessel]);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(s->vessels[vessel], &st);
  const char *name = "";
  if (on_rudder(f->kind) && c->rudders[f->target].name != NULL)
    name = c->rudders[f->target].name;
  else if (shipsim_fault_kind_is_actuator(f->kind) && c->propulsors[f->target].name != NULL)
    name = c->propulsors[f->target].name;
  switch (f->kind) {
  case SHIPSIM_FAULT_RUDDER_JAM:
    snprintf(text, size, "rudder %u (%s) of %s jammed at %.1f deg", f->target, name,
             f->vessel_id, st.actuators.rudders[f->target].angle / SHIPSIM_DEG);
    return;
  case SHIPSIM_FAULT_STEERING_PUMP:
    snprintf(text, size, "steering-gear pump of rudder %u (%s) of %s lost: the rudder moves "
             "at %.0f %% of its rate", f->target, name, f->vessel_id, f->value * 100.0);
    return;
  case SHIPSIM_FAULT_ENGINE_TRIP:
    snprintf(text, size, "propulsor %u (%s) of %s tripped: the shaft runs down", f->target,
             name, f->vessel_id);
    return;
  case SHIPSIM_FAULT_THRUSTER_FAILURE:
    snprintf(text, size, "propulsor %u (%s) of %s failed: no thrust", f->target, name,
             f->vessel_id);
    return;
  default:
    break;
  }
  /* sensor faults: the value in the units a person reads (it travels in SI: m, m/s, rad,
   * rad/s) */
  double shown = f->value;
  const char *unit = NULL;
  switch (f->kind) {
  case SHIPSIM_FAULT_GNSS_JUMP: unit = "m"; break;
  case SHIPSIM_FAULT_GNSS_DRIFT: unit = "m/s"; break;
  case SHIPSIM_FAULT_GYRO_JUMP:
  case SHIPSIM_FAULT_MRU_JUMP:
  case SHIPSIM_FAULT_WIND_SENSOR_JUMP: shown = f->value / SHIPSIM_DEG; unit = "deg"; break;
  case SHIPSIM_FAULT_GYRO_DRIFT:
  case SHIPSIM_FAULT_MRU_DRIFT:
  case SHIPSIM_FAULT_WIND_SENSOR_DRIFT: shown = f->value / SHIPSIM_DEG; unit = "deg/s"; break;
  default: break;
  }
  if (unit != NULL)
    snprintf(text, size, "%s on sensor %u of %s (%g %s)", shipsim_fault_kind_name(f->kind),
             f->target, f->vessel_id, shown, unit);
  else
    snprintf(text, size, "%s on sensor %u of %s", shipsim_fault_kind_name(f->kind), f->target,
             f->vessel_id);
}

int shipsim_session_inject_fault(shipsim_session *s, const shipsim_fault_order *o, char *text,
                                 size_t size, shipsim_refusal *why)
{
  int vessel = check(s, o, false, why);
  if (vessel < 0)
    return SHIPSIM_E_REFUSED;
  const char *vessel_id = shipsim_session_vessel_id(s, (unsigned)vessel);
  int index = find(s, vessel_id, o->kind, o->target);
  if (index < 0) {
    if (s->fault_count == SESSION_MAX_FAULTS)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "fault",
                            "%d faults are active already; clear one first", SESSION_MAX_FAULTS);
    index = (int)s->fault_count++;
  }
  shipsim_fault *f = &s->faults[index];
  memset(f, 0, sizeof *f);
  snprintf(f->vessel_id, sizeof f->vessel_id, "%s", vessel_id);
  f->kind = o->kind;
  f->target = o->target;
  f->value = o->kind == SHIPSIM_FAULT_STEERING_PUMP && o->value == 0.0
                 ? SHIPSIM_STEERING_PUMP_DEFAULT_FACTOR
                 : o->value;
  f->since_ns = s->time_ns;
  describe(s, (unsigned)vessel, f, text, size);
  shipsim__session_event(s, SHIPSIM_SEVERITY_ALARM, SHIPSIM_EVENT_ALARM, vessel_id, NULL, 0,
                         NULL, shipsim_fault_kind_name(f->kind), "fault", "%s", text);
  return SHIPSIM_OK;
}

/* failed = false on the actuator of a fault just removed, unless another fault holds it. */
static void release_actuator(shipsim_session *s, unsigned vessel, const shipsim_fault *gone)
{
  if (!shipsim_fault_kind_is_actuator(gone->kind))
    return;
  for (unsigned i = 0; i < s->fault_count; i++) {
    const shipsim_fault *f = &s->faults[i];
    if (strcmp(f->vessel_id, gone->vessel_id) == 0 && f->target == gone->target &&
        on_rudder(f->kind) == on_rudder(gone->kind) && shipsim_fault_kind_is_actuator(f->kind))
      return;
  }
  shipsim_vessel *v = s->vessels[vessel];
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  if (on_rudder(gone->kind))
    st.actuators.rudders[gone->target].failed = false;
  else
    st.actuators.propulsors[gone->target].failed = false;
  shipsim_vessel_set_state(v, st.time, NULL, NULL, &st.actuators);
}

int shipsim_session_clear_fault(shipsim_session *s, const shipsim_fault_order *o, char *text,
                                size_t size, shipsim_refusal *why)
{
  int vessel = check(s, o, true, why);
  if (vessel < 0)
    return SHIPSIM_E_REFUSED;
  const char *vessel_id = shipsim_session_vessel_id(s, (unsigned)vessel);
  int index = find(s, vessel_id, o->kind, o->target);
  if (index < 0)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_STATE, "fault",
                          "no %s is active on %u of %.64s", shipsim_fault_kind_name(o->kind),
                          o->target, vessel_id);
  const shipsim_fault gone = s->faults[index];
  s->faults[index] = s->faults[--s->fault_count];
  release_actuator(s, (unsigned)vessel, &gone);
  snprintf(text, size, "%s on %u of %s cleared", shipsim_fault_kind_name(gone.kind), gone.target,
           gone.vessel_id);
  shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_ALARM_CLEARED, gone.vessel_id,
                         NULL, 0, NULL, shipsim_fault_kind_name(gone.kind), "fault", "%s", text);
  return SHIPSIM_OK;
}

void shipsim__faults_clear_all(shipsim_session *s)
{
  for (unsigned i = 0; i < s->fault_count; i++) {
    const shipsim_fault *f = &s->faults[i];
    shipsim__session_event(s, SHIPSIM_SEVERITY_INFO, SHIPSIM_EVENT_ALARM_CLEARED, f->vessel_id,
                           NULL, 0, NULL, shipsim_fault_kind_name(f->kind), "fault",
                           "%s on %u of %s cleared by the reset",
                           shipsim_fault_kind_name(f->kind), f->target, f->vessel_id);
  }
  s->fault_count = 0;
}

void shipsim__faults_tick(shipsim_session *s, unsigned vessel, double dt)
{
  const char *vessel_id = shipsim_session_vessel_id(s, vessel);
  double pump[SHIPSIM_MAX_RUDDERS] = {0};
  bool jammed[SHIPSIM_MAX_RUDDERS] = {false}, tripped[SHIPSIM_MAX_PROPULSORS] = {false},
       dead[SHIPSIM_MAX_PROPULSORS] = {false};
  bool any = false;
  for (unsigned i = 0; i < s->fault_count; i++) {
    const shipsim_fault *f = &s->faults[i];
    if (!shipsim_fault_kind_is_actuator(f->kind) || strcmp(f->vessel_id, vessel_id) != 0)
      continue;
    any = true;
    switch (f->kind) {
    case SHIPSIM_FAULT_RUDDER_JAM: jammed[f->target] = true; break;
    case SHIPSIM_FAULT_STEERING_PUMP: pump[f->target] = f->value; break;
    case SHIPSIM_FAULT_ENGINE_TRIP: tripped[f->target] = true; break;
    case SHIPSIM_FAULT_THRUSTER_FAILURE: dead[f->target] = true; break;
    default: break;
    }
  }
  if (!any)
    return;
  shipsim_vessel *v = s->vessels[vessel];
  const shipsim_vessel_config *c = shipsim_vessel_config_of(v);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  for (unsigned r = 0; r < st.actuators.rudder_count; r++) {
    shipsim_rudder_state *rs = &st.actuators.rudders[r];
    if (jammed[r]) {
      rs->failed = true;
    } else if (pump[r] > 0.0) {
      const double limit = c->rudders[r].max_angle_deg * SHIPSIM_DEG;
      rs->failed = true;
      rs->angle = shipsim_approach(rs->angle, shipsim_clamp(rs->order, -limit, limit),
                           pump[r] * c->rudders[r].max_rate_deg_s * SHIPSIM_DEG * dt);
    }
  }
  for (unsigned p = 0; p < st.actuators.propulsor_count; p++) {
    shipsim_propulsor_state *ps = &st.actuators.propulsors[p];
    if (dead[p]) {
      ps->failed = true;
      ps->rpm = 0.0;
    } else if (tripped[p]) {
      ps->failed = true;
      ps->rpm = shipsim_approach(ps->rpm, 0.0, c->propulsors[p].max_rpm_rate * dt);
    }
  }
  shipsim_vessel_set_state(v, st.time, NULL, NULL, &st.actuators);
}

unsigned shipsim_session_fault_count(const shipsim_session *s)
{
  return s->fault_count;
}

const shipsim_fault *shipsim_session_fault(const shipsim_session *s, unsigned index)
{
  return index < s->fault_count ? &s->faults[index] : NULL;
}

const shipsim_fault *shipsim_session_find_fault(const shipsim_session *s, const char *vessel_id,
                                                shipsim_fault_kind kind, unsigned target)
{
  int index = find(s, vessel_id, kind, target);
  return index >= 0 ? &s->faults[index] : NULL;
}
