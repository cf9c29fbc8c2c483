/* session_internal.h — the session's private state, shared by session*.c (internal). */
#ifndef SHIPSIM_CORE_SESSION_INTERNAL_H
#define SHIPSIM_CORE_SESSION_INTERNAL_H

#include "shipsim/authority.h"
#include "shipsim/autopilot.h"
#include "shipsim/faults.h"
#include "shipsim/session.h"
#include "shipsim/sensors.h"

#define SESSION_MAX_STATIONS 64
#define SESSION_STRANGER_EVENTS 16           /* per window, see shipsim__session_refused */
#define SESSION_STRANGER_WINDOW_NS 1000000000LL
#define SESSION_MAX_FAULTS 32
#define SESSION_EVENT_QUEUE 256
#define SESSION_TIMELINE_STATION "timeline"

/* Steering state the session keeps per vessel between commands. */
typedef struct session_steering {
  shipsim_steering_mode mode;
  int nfu_tiller;
  shipsim_autopilot autopilot;   /* engaged while mode is AUTOPILOT (session_steering.c) */
} session_steering;

/* Holders of one vessel's actuator groups (authority.c): [0] steering, [1 + p] propulsor p. */
typedef struct session_authority {
  char holder[SHIPSIM_MAX_GROUPS][64];      /* "" = free */
  int64_t since_ns[SHIPSIM_MAX_GROUPS];
  bool lost[SHIPSIM_MAX_GROUPS];            /* a control_lost alarm is standing */
} session_authority;

struct shipsim_session {
  const shipsim_scenario *scenario;
  unsigned vessel_count;
  shipsim_vessel **vessels;
  session_steering *steering;
  session_authority *authority;   /* per vessel */
  uint64_t authority_generation;
  shipsim_environment *environment;
  shipsim_seakeeping **seakeeping;     /* one per vessel */
  shipsim_vessel_motion *motion;       /* per vessel: after the last tick */
  bool loads_stale;                    /* the environment changed since the last pass */
  shipsim_environment_sample sample;   /* the environment at time_ns, once per tick */
  shipsim_sensor_suite **sensors;   /* one per vessel (session_sensors.c) */
  int own_vessel;

  int64_t time_ns;
  int64_t tick_ns;
  uint64_t step;
  unsigned timeline_next;

  shipsim_station stations[SESSION_MAX_STATIONS];
  unsigned station_count;

  shipsim_event events[SESSION_EVENT_QUEUE];
  unsigned event_head;
  unsigned event_count;

  shipsim_session_counters counters;
  /* refusal events for stations the session does not know (session_stations.c) */
  int64_t stranger_window_ns;
  unsigned stranger_events;
  uint64_t stranger_quiet;

  shipsim_fault faults[SESSION_MAX_FAULTS];   /* active faults (faults.c) */
  unsigned fault_count;
};

/* Describe an environment for a person ("wind 12.0 m/s from 270 deg, ..."). */
void shipsim__describe_environment(const shipsim_environment_config *c, char *buffer,
                                   size_t size);

/* Queue an event built from the arguments (strings may be NULL). */
void shipsim__session_event(shipsim_session *s, shipsim_severity severity,
                            shipsim_event_kind kind, const char *vessel_id,
                            const char *station_id, uint64_t command_id, const char *topic,
                            const char *field, const char *code, const char *format, ...)
    __attribute__((format(printf, 10, 11)));

/* Refusal bookkeeping shared by every intake path: counters and the REFUSED event. */
void shipsim__session_refused(shipsim_session *s, const char *vessel_id, const char *station_id,
                              uint64_t command_id, const char *topic, const shipsim_refusal *why);

/* Is station_id a live station (or the session's own timeline)? Fills why if not. */
int shipsim__session_check_station(const shipsim_session *s, const char *station_id,
                                   shipsim_refusal *why);

/* Does the station hold every group the order touches? (authority.c; the timeline does) */
int shipsim__authority_check_helm(const shipsim_session *s, unsigned vessel,
                                  const shipsim_helm_order *o, shipsim_refusal *why);
int shipsim__authority_check_thrusters(const shipsim_session *s, unsigned vessel,
                                       const shipsim_thruster_order *o, shipsim_refusal *why);
/* A station has gone: it loses every group it holds; with an alarm if it was lost (no
 * heartbeat), without one if it left. */
void shipsim__authority_station_gone(shipsim_session *s, const char *station_id, bool lost);

/* Steering (session_steering.c): follow-up, non-follow-up and autopilot.
 *   check  validate the steering part of an order (o->steering_valid)
 *   apply  put a checked order in force; writes what was ordered into text
 *   tick   once per tick before the vessel steps: move the rudder order in NFU and
 *          AUTOPILOT modes
 *   reset  back to follow-up, autopilot off */
int shipsim__steering_check(const shipsim_vessel_config *c, const shipsim_helm_order *o,
                            shipsim_refusal *why);
void shipsim__steering_apply(shipsim_session *s, unsigned vessel, const shipsim_helm_order *o,
                             char *text, size_t size);
void shipsim__steering_tick(shipsim_session *s, unsigned vessel, double dt);
void shipsim__steering_reset(shipsim_session *s, unsigned vessel);
/* A held non-follow-up tiller is let go (0): the rudder stops where it is. */
void shipsim__steering_let_go(shipsim_session *s, unsigned vessel);

/* Faults (faults.c): act on the actuators once per tick before the vessel steps; a reset
 * clears them all. */
void shipsim__faults_tick(shipsim_session *s, unsigned vessel, double dt);
void shipsim__faults_clear_all(shipsim_session *s);
/* Sensor suites (session_sensors.c): create (and take the t = 0 readings), step after a
 * tick, destroy. */
int shipsim__session_sensors_create(shipsim_session *s);
void shipsim__session_sensors_step(shipsim_session *s);
void shipsim__session_sensors_destroy(shipsim_session *s);
/* How many sensors of the kind a sensor FaultKind names vessel `vessel` has (0 for an
 * actuator fault): faults.c checks a sensor fault's target with it. */
unsigned shipsim__session_sensor_count(const shipsim_session *s, unsigned vessel,
                                       shipsim_fault_kind fault);

#endif
