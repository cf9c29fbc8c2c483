/*
 * bridge_publish.c — samples out: vessel descriptions and states, events and status
 * (bridge.h; the environment is in bridge_environment.c). Sequences point at stack
 * buffers: nothing is allocated per tick.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bridge_internal.h"
#include "shipsim/authority.h"
#include "shipsim/faults.h"
#include "shipsim/geodesy.h"
#include "shipsim/scalar_math.h"
#include "shipsim/steering.h"

#define SHIPSIM_MAX_STATUS_FAULTS 32

/* FaultKind crosses the bridge by value (here and in bridge_intake.c): the core's enum
 * must number the kinds as the IDL does. */
_Static_assert((int)shipsim_FAULT_WIND_SENSOR_DROPOUT == (int)SHIPSIM_FAULT_WIND_SENSOR_DROPOUT &&
                   (int)shipsim_FAULT_GNSS_DRIFT == (int)SHIPSIM_FAULT_GNSS_DRIFT &&
                   (int)shipsim_FAULT_WIND_SENSOR_JUMP == (int)SHIPSIM_FAULT_WIND_SENSOR_JUMP &&
                   (int)shipsim_FAULT_WIND_SENSOR_JUMP + 1 == (int)SHIPSIM_FAULT_KIND_COUNT,
               "FaultKind of session_types.idl and shipsim_fault_kind differ");

static char *mutable_text(const char *s)
{
  return (char *)(s != NULL ? s : "");
}

static shipsim_PropulsorKind kind_of(shipsim_propulsor_kind k)
{
  switch (k) {
  case SHIPSIM_PROPULSOR_TUNNEL: return shipsim_PROPULSOR_TUNNEL;
  case SHIPSIM_PROPULSOR_AZIMUTH: return shipsim_PROPULSOR_AZIMUTH;
  case SHIPSIM_PROPULSOR_POD: return shipsim_PROPULSOR_POD;
  case SHIPSIM_PROPULSOR_SHAFT: break;
  }
  return shipsim_PROPULSOR_SHAFT;
}

static double bollard_thrust(const shipsim_vessel_config *c, const shipsim_propulsor_config *p)
{
  double n = p->max_rpm / 60.0;
  double d2 = p->diameter * p->diameter;
  return c->particulars.water_density * n * n * d2 * d2 * p->kt[0];
}

void shipsim_bridge_publish_descriptions(shipsim_bridge *b)
{
  for (unsigned i = 0; i < shipsim_session_vessel_count(b->session); i++) {
    const shipsim_vessel *v = shipsim_session_vessel(b->session, i);
    const shipsim_vessel_config *c = shipsim_vessel_config_of(v);
    shipsim_RudderDescription rudders[SHIPSIM_MAX_RUDDERS];
    shipsim_PropulsorDescription props[SHIPSIM_MAX_PROPULSORS];
    shipsim_TelegraphStep steps[SHIPSIM_MAX_PROPULSORS][SHIPSIM_MAX_TELEGRAPH_STEPS];
    memset(rudders, 0, sizeof rudders);
    memset(props, 0, sizeof props);
    memset(steps, 0, sizeof steps);
    for (unsigned r = 0; r < c->rudder_count; r++) {
      const shipsim_rudder_config *rc = &c->rudders[r];
      rudders[r].name = mutable_text(rc->name);
      rudders[r].position = (shipsim_Vector3){rc->position[0], rc->position[1], rc->position[2]};
      rudders[r].max_angle = rc->max_angle_deg * SHIPSIM_DEG;
      rudders[r].max_rate = rc->max_rate_deg_s * SHIPSIM_DEG;
    }
    for (unsigned p = 0; p < c->propulsor_count; p++) {
      const shipsim_propulsor_config *pc = &c->propulsors[p];
      shipsim_PropulsorDescription *d = &props[p];
      d->name = mutable_text(pc->name);
      d->kind = kind_of(pc->kind);
      d->position = (shipsim_Vector3){pc->position[0], pc->position[1], pc->position[2]};
      d->diameter = pc->diameter;
      d->min_rpm = pc->min_rpm;
      d->max_rpm = pc->max_rpm;
      d->max_rpm_rate = pc->max_rpm_rate;
      d->controllable_pitch = pc->controllable_pitch;
      d->min_pitch_ratio = pc->min_pitch_ratio;
      d->max_pitch_ratio = pc->max_pitch_ratio;
      d->max_thrust = bollard_thrust(c, pc);
      d->min_azimuth = pc->min_azimuth_deg * SHIPSIM_DEG;
      d->max_azimuth = pc->max_azimuth_deg * SHIPSIM_DEG;
      d->max_azimuth_rate = pc->max_azimuth_rate_deg_s * SHIPSIM_DEG;
      unsigned n = pc->telegraph_count < SHIPSIM_MAX_TELEGRAPH_STEPS ? pc->telegraph_count
                                                                     : SHIPSIM_MAX_TELEGRAPH_STEPS;
      for (unsigned k = 0; k < n; k++) {
        steps[p][k].name = mutable_text(pc->telegraph[k].name);
        steps[p][k].step = pc->telegraph[k].step;
        steps[p][k].rpm = pc->telegraph[k].rpm;
        steps[p][k].pitch_ratio = pc->telegraph[k].pitch_ratio;
      }
      d->telegraph._buffer = steps[p];
      d->telegraph._length = d->telegraph._maximum = n;
    }
    shipsim_VesselDescription s;
    memset(&s, 0, sizeof s);
    s.vessel_id = mutable_text(shipsim_session_vessel_id(b->session, i));
    s.schema_version = shipsim_SCHEMA_VERSION;
    s.name = mutable_text(c->description != NULL ? c->description : c->name);
    s.model = mutable_text(c->model);
    s.length = c->particulars.length;
    s.beam = c->particulars.beam;
    s.draught = c->particulars.draught;
    s.mass = c->particulars.mass;
    s.rudders._buffer = rudders;
    s.rudders._length = s.rudders._maximum = c->rudder_count;
    s.propulsors._buffer = props;
    s.propulsors._length = s.propulsors._maximum = c->propulsor_count;
    dds_write(b->description_writer, &s);
  }
}

static shipsim_Dof6 dof6(const double x[6])
{
  return (shipsim_Dof6){x[0], x[1], x[2], x[3], x[4], x[5]};
}

void shipsim_bridge_publish_state(shipsim_bridge *b)
{
  const shipsim_scenario *sc = shipsim_session_scenario(b->session);
  const double lat0 = sc->origin.latitude_deg * SHIPSIM_DEG;
  const double lon0 = sc->origin.longitude_deg * SHIPSIM_DEG;
  for (unsigned i = 0; i < shipsim_session_vessel_count(b->session); i++) {
    shipsim_vessel_motion motion;
    shipsim_session_vessel_motion(b->session, i, &motion);
    const shipsim_vessel_state st = motion.low_frequency;
    shipsim_RudderActual rudders[SHIPSIM_MAX_RUDDERS];
    shipsim_PropulsorActual props[SHIPSIM_MAX_PROPULSORS];
    memset(rudders, 0, sizeof rudders);
    memset(props, 0, sizeof props);
    for (unsigned r = 0; r < st.actuators.rudder_count; r++) {
      rudders[r].order = st.actuators.rudders[r].order;
      rudders[r].angle = st.actuators.rudders[r].angle;
      rudders[r].failed = st.actuators.rudders[r].failed;
    }
    for (unsigned p = 0; p < st.actuators.propulsor_count; p++) {
      const shipsim_propulsor_state *ps = &st.actuators.propulsors[p];
      props[p].rpm_order = ps->rpm_order;
      props[p].rpm = ps->rpm;
      props[p].pitch_ratio_order = ps->pitch_ratio_order;
      props[p].pitch_ratio = ps->pitch_ratio;
      props[p].azimuth_order = ps->azimuth_order;
      props[p].azimuth = ps->azimuth;
      props[p].thrust = ps->thrust;
      props[p].power = ps->power;
      props[p].failed = ps->failed;
    }
    shipsim_VesselState s;
    memset(&s, 0, sizeof s);
    s.vessel_id = mutable_text(shipsim_session_vessel_id(b->session, i));
    s.schema_version = shipsim_SCHEMA_VERSION;
    s.sim_time_ns = shipsim_session_time_ns(b->session);
    s.step = shipsim_session_step_count(b->session);
    /* Total = low-frequency + wave-frequency motion (shipsim/seakeeping.h); wave_motion is
     * the part added, in the pose's own terms so that pose = LF pose + wave_motion. */
    const double *eta = motion.eta;
    s.pose = (shipsim_Pose){eta[0], eta[1], eta[2], eta[3], eta[4], shipsim_wrap_2pi(eta[5])};
    s.wave_motion = (shipsim_Pose){eta[0] - st.eta[0], eta[1] - st.eta[1], eta[2] - st.eta[2],
                                   motion.wave.eta[3], motion.wave.eta[4], motion.wave.eta[5]};
    shipsim_geodesy_from_ned(lat0, lon0, eta[0], eta[1], &s.latitude, &s.longitude);
    s.velocity = dof6(motion.nu);
    s.acceleration = dof6(motion.nu_dot);
    s.relative_velocity = dof6(st.nu_r);
    /* Over ground and through the water: the low-frequency motion (a log and a helm display
     * show the ship's way, not the wave-frequency sway of the hull). */
    const double c = cos(st.eta[5]), sn = sin(st.eta[5]);
    const double vn = c * st.nu[0] - sn * st.nu[1], ve = sn * st.nu[0] + c * st.nu[1];
    s.speed_over_ground = hypot(vn, ve);
    s.course_over_ground = shipsim_wrap_2pi(atan2(ve, vn));
    s.speed_through_water = hypot(st.nu_r[0], st.nu_r[1]);
    s.rudders._buffer = rudders;
    s.rudders._length = s.rudders._maximum = st.actuators.rudder_count;
    s.propulsors._buffer = props;
    s.propulsors._length = s.propulsors._maximum = st.actuators.propulsor_count;
    shipsim_steering_state steering;
    shipsim_session_steering(b->session, i, &steering);
    s.steering.mode = (shipsim_SteeringMode)steering.mode;
    s.steering.nfu_tiller = steering.nfu_tiller;
    s.steering.heading_order = steering.heading_order;
    s.steering.rot_limit = steering.rot_limit;
    s.steering.rudder_limit = steering.rudder_limit;
    dds_write(b->state_writer, &s);
  }
}

static shipsim_EventSeverity severity_of(shipsim_severity s)
{
  switch (s) {
  case SHIPSIM_SEVERITY_WARNING: return shipsim_SEVERITY_WARNING;
  case SHIPSIM_SEVERITY_ALARM: return shipsim_SEVERITY_ALARM;
  case SHIPSIM_SEVERITY_ERROR: return shipsim_SEVERITY_ERROR;
  case SHIPSIM_SEVERITY_INFO: break;
  }
  return shipsim_SEVERITY_INFO;
}

static shipsim_EventKind kind_of_event(shipsim_event_kind k)
{
  switch (k) {
  case SHIPSIM_EVENT_ACK: return shipsim_EVENT_ACK;
  case SHIPSIM_EVENT_REFUSED: return shipsim_EVENT_REFUSED;
  case SHIPSIM_EVENT_ALARM: return shipsim_EVENT_ALARM;
  case SHIPSIM_EVENT_ALARM_CLEARED: return shipsim_EVENT_ALARM_CLEARED;
  case SHIPSIM_EVENT_NOTICE: break;
  }
  return shipsim_EVENT_NOTICE;
}

void shipsim_bridge_publish_events(shipsim_bridge *b)
{
  shipsim_event e;
  while (shipsim_session_pop_event(b->session, &e)) {
    shipsim_Event s;
    memset(&s, 0, sizeof s);
    s.schema_version = shipsim_SCHEMA_VERSION;
    s.event_id = ++b->event_id;
    s.sim_time_ns = e.sim_time_ns;
    s.severity = severity_of(e.severity);
    s.kind = kind_of_event(e.kind);
    s.source = "server";
    s.vessel_id = e.vessel_id;
    s.station_id = e.station_id;
    s.command_id = e.command_id;
    s.topic = e.topic;
    s.field = e.field;
    s.code = e.code;
    s.text = e.text;
    dds_write(b->event_writer, &s);
  }
}

void shipsim_bridge_publish_status(shipsim_bridge *b, const shipsim_server_status *status)
{
  const shipsim_session *ss = b->session;
  const shipsim_scenario *sc = shipsim_session_scenario(ss);
  shipsim_session_counters counters;
  shipsim_session_counters_get(ss, &counters);
  char *vessels[16];
  unsigned vessel_count = shipsim_session_vessel_count(ss);
  if (vessel_count > 16)
    vessel_count = 16;
  for (unsigned i = 0; i < vessel_count; i++)
    vessels[i] = mutable_text(shipsim_session_vessel_id(ss, i));
  shipsim_StationInfo stations[64];
  unsigned station_count = shipsim_session_station_count(ss);
  if (station_count > 64)
    station_count = 64;
  for (unsigned i = 0; i < station_count; i++) {
    const shipsim_station *st = shipsim_session_station(ss, i);
    stations[i].station_id = mutable_text(st->station_id);
    stations[i].role = mutable_text(st->role);
    stations[i].vessel_id = mutable_text(st->vessel_id);
    stations[i].last_heartbeat_ns = st->last_heard_sim_ns;
    stations[i].lockstep = st->lockstep;
    stations[i].alive = st->alive;
  }

  shipsim_FaultSetting faults[SHIPSIM_MAX_STATUS_FAULTS];
  unsigned fault_count = shipsim_session_fault_count(ss);
  if (fault_count > SHIPSIM_MAX_STATUS_FAULTS)
    fault_count = SHIPSIM_MAX_STATUS_FAULTS;
  for (unsigned i = 0; i < fault_count; i++) {
    const shipsim_fault *f = shipsim_session_fault(ss, i);
    faults[i].vessel_id = mutable_text(f->vessel_id);
    faults[i].kind = (shipsim_FaultKind)f->kind;
    faults[i].target = f->target;
    faults[i].value = f->value;
  }

  shipsim_SimulationStatus s;
  memset(&s, 0, sizeof s);
  s.schema_version = shipsim_SCHEMA_VERSION;
  s.server_id = b->server_id;
  s.sim_time_ns = shipsim_session_time_ns(ss);
  s.step = shipsim_session_step_count(ss);
  s.tick_period = (double)shipsim_session_tick_ns(ss) * 1e-9;
  s.state = (shipsim_RunState)status->state;
  s.clock = (shipsim_ClockMode)status->clock;
  s.time_scale = status->time_scale;
  s.scenario = mutable_text(sc->name);
  s.own_vessel_id = mutable_text(shipsim_session_own_vessel_id(ss));
  s.vessels._buffer = vessels;
  s.vessels._length = s.vessels._maximum = vessel_count;
  s.commands_accepted = counters.commands_accepted;
  s.commands_refused = counters.commands_refused;
  s.refused.not_finite = counters.refused_by_code[SHIPSIM_REFUSAL_NOT_FINITE];
  s.refused.out_of_range = counters.refused_by_code[SHIPSIM_REFUSAL_OUT_OF_RANGE];
  s.refused.unknown_vessel = counters.refused_by_code[SHIPSIM_REFUSAL_UNKNOWN_VESSEL];
  s.refused.unknown_station = counters.refused_by_code[SHIPSIM_REFUSAL_UNKNOWN_STATION];
  s.refused.no_authority = counters.refused_by_code[SHIPSIM_REFUSAL_NO_AUTHORITY];
  s.refused.malformed = counters.refused_by_code[SHIPSIM_REFUSAL_MALFORMED];
  s.refused.rate_limited = counters.refused_by_code[SHIPSIM_REFUSAL_RATE_LIMITED];
  s.refused.impersonation = counters.refused_by_code[SHIPSIM_REFUSAL_IMPERSONATION];
  s.refused.unsupported = counters.refused_by_code[SHIPSIM_REFUSAL_UNSUPPORTED];
  s.refused.wrong_state = counters.refused_by_code[SHIPSIM_REFUSAL_STATE];
  s.overruns = status->overruns;
  s.worst_lateness = status->worst_lateness;
  s.wall_time = status->wall_time;
  s.stations._buffer = stations;
  s.stations._length = s.stations._maximum = station_count;
  s.faults._buffer = faults;
  s.faults._length = s.faults._maximum = fault_count;
  dds_write(b->status_writer, &s);
}

void shipsim_bridge_publish_authority(shipsim_bridge *b, double now_wall, double period)
{
  const uint64_t generation = shipsim_session_authority_generation(b->session);
  if (generation == b->authority_generation && now_wall - b->authority_last_wall < period)
    return;
  b->authority_generation = generation;
  b->authority_last_wall = now_wall;
  for (unsigned i = 0; i < shipsim_session_vessel_count(b->session); i++) {
    shipsim_authority_holder holders[SHIPSIM_MAX_GROUPS];
    shipsim_AuthorityHolder out[SHIPSIM_MAX_GROUPS];
    unsigned n = shipsim_session_authority(b->session, i, holders);
    for (unsigned k = 0; k < n; k++) {
      out[k].group = holders[k].group;
      out[k].station_id = holders[k].station_id;
      out[k].since_ns = holders[k].since_ns;
    }
    shipsim_ControlAuthority s;
    memset(&s, 0, sizeof s);
    s.vessel_id = mutable_text(shipsim_session_vessel_id(b->session, i));
    s.schema_version = shipsim_SCHEMA_VERSION;
    s.sim_time_ns = shipsim_session_time_ns(b->session);
    s.holders._buffer = out;
    s.holders._length = s.holders._maximum = n;
    dds_write(b->authority_writer, &s);
  }
}
