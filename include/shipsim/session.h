/*
 * shipsim/session.h — one training session: the vessels of a scenario, their
 * environment, the simulation clock, the scenario timeline, the stations that have
 * joined, and the intake that validates every command before it touches a vessel.
 *
 * No I/O and no DDS: the server's bridge feeds commands in and publishes what comes out
 * (vessel states, events); tests and tools drive a session directly. Time is counted in
 * ticks of tick_ns nanoseconds; shipsim_session_step() advances exactly one tick:
 *   due timeline events -> environment -> every vessel one tick -> time += tick.
 * Each vessel has a seakeeping (shipsim/seakeeping.h): at the end of every tick one pass
 * over the waves gives its wave-frequency motion and the wind and wave loads that the
 * vessel holds over the next tick. What a vessel reports is shipsim_session_vessel_motion().
 * Commands applied between two steps take effect in the next step.
 */
#ifndef SHIPSIM_SESSION_H
#define SHIPSIM_SESSION_H

#include <stdbool.h>
#include <stdint.h>

#include "shipsim/commands.h"
#include "shipsim/environment.h"
#include "shipsim/scenario.h"
#include "shipsim/seakeeping.h"
#include "shipsim/sensors.h"
#include "shipsim/vessel.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct shipsim_session shipsim_session;

typedef enum shipsim_severity {
  SHIPSIM_SEVERITY_INFO = 0,
  SHIPSIM_SEVERITY_WARNING = 1,
  SHIPSIM_SEVERITY_ALARM = 2,
  SHIPSIM_SEVERITY_ERROR = 3
} shipsim_severity;

typedef enum shipsim_event_kind {
  SHIPSIM_EVENT_ACK = 0,
  SHIPSIM_EVENT_REFUSED = 1,
  SHIPSIM_EVENT_ALARM = 2,
  SHIPSIM_EVENT_ALARM_CLEARED = 3,
  SHIPSIM_EVENT_NOTICE = 4
} shipsim_event_kind;

/* Something the session tells the stations. Plain value; strings are copied in. */
typedef struct shipsim_event {
  int64_t sim_time_ns;
  shipsim_severity severity;
  shipsim_event_kind kind;
  char vessel_id[64];
  char station_id[64];
  uint64_t command_id;
  char topic[32];           /* topic of the command answered, "" if none */
  char field[64];
  char code[32];
  char text[256];
} shipsim_event;

/* A station the session has heard from. */
/* One process (a DDS participant) may run several stations (a script runner runs up to
 * 9), but not fill the session's table: beyond this many live ones it is refused. */
#define SHIPSIM_STATIONS_PER_PARTICIPANT 16

typedef struct shipsim_station {
  char station_id[64];
  char role[32];
  char vessel_id[64];
  char origin[96];          /* who sent it (host:pid or a transport identity) */
  char participant[32];     /* the transport's id of the sending process ("" unknown): at
                               most SHIPSIM_STATIONS_PER_PARTICIPANT live stations each */
  double last_heard_wall;   /* s, the caller's monotonic clock */
  int64_t last_heard_sim_ns;
  bool lockstep;
  bool alive;
} shipsim_station;

/* Counters for SimulationStatus. */
typedef struct shipsim_session_counters {
  uint64_t commands_accepted;
  uint64_t commands_refused;
  uint64_t refused_by_code[SHIPSIM_REFUSAL_COUNT];
  uint64_t events_dropped;  /* the event queue overflowed before the bridge drained it */
} shipsim_session_counters;

/*
 * Build a session from a checked scenario (vessels loaded). The scenario must outlive
 * the session. Returns NULL and fills diag on failure.
 */
shipsim_session *shipsim_session_create(const shipsim_scenario *scenario,
                                        shipsim_diagnostic *diag);
void shipsim_session_destroy(shipsim_session **session);

/* Back to the scenario's initial state at time 0 (orders, environment, timeline). */
int shipsim_session_reset(shipsim_session *session);

/* Advance one tick. Returns SHIPSIM_OK or SHIPSIM_E_SOLVER (session then unchanged). */
int shipsim_session_step(shipsim_session *session);

const shipsim_scenario *shipsim_session_scenario(const shipsim_session *session);
int64_t shipsim_session_time_ns(const shipsim_session *session);
int64_t shipsim_session_tick_ns(const shipsim_session *session);
uint64_t shipsim_session_step_count(const shipsim_session *session);

unsigned shipsim_session_vessel_count(const shipsim_session *session);
const char *shipsim_session_vessel_id(const shipsim_session *session, unsigned index);
const char *shipsim_session_own_vessel_id(const shipsim_session *session);
/* Index of vessel `id`, or -1. */
int shipsim_session_find_vessel(const shipsim_session *session, const char *id);
const shipsim_vessel *shipsim_session_vessel(const shipsim_session *session, unsigned index);
const shipsim_environment *shipsim_session_environment(const shipsim_session *session);

/* The motion of vessel `index` now: low frequency (as integrated), wave frequency, total,
 * and the environment loads in force for the next tick. */
void shipsim_session_vessel_motion(const shipsim_session *session, unsigned index,
                                   shipsim_vessel_motion *out);

/*
 * Validate and apply an order. Every field is checked (finite, within the vessel's
 * limits, known vessel, known station). On refusal nothing changes, a REFUSED event is
 * queued, the counters grow, and SHIPSIM_E_REFUSED is returned with `why` filled
 * (why may be NULL). `topic` names the transport topic for the event ("HelmCommand").
 */
int shipsim_session_apply_helm(shipsim_session *session, const shipsim_helm_order *order,
                               const char *topic, shipsim_refusal *why);
int shipsim_session_apply_thrusters(shipsim_session *session, const shipsim_thruster_order *order,
                                    const char *topic, shipsim_refusal *why);

/*
 * Blend the environment towards `target` (the whole environment after the change; see
 * shipsim_environment_settings for the one in force) over ramp_time seconds from now, and
 * announce it with a NOTICE event (code "environment") that says what is coming. Returns
 * SHIPSIM_E_RANGE with diag set (and nothing changed, nothing announced) if the target is
 * not acceptable.
 */
int shipsim_session_change_environment(shipsim_session *session,
                                       const shipsim_environment_config *target,
                                       double ramp_time, shipsim_diagnostic *diag);

/* Record a refusal made before the session saw a valid order (e.g. a malformed sample). */
void shipsim_session_count_refusal(shipsim_session *session, const char *station_id,
                                   const char *vessel_id, uint64_t command_id,
                                   const char *topic, const shipsim_refusal *why);

/* Count `count` refusals with `code` without an event each: the bridge answers a flood
 * with one event a second (see docs/authority.md) but counts every refused command. */
void shipsim_session_count_refusals(shipsim_session *session, shipsim_refusal_code code,
                                    uint64_t count);

/*
 * A heartbeat from a station. `now_wall` is the caller's monotonic clock in seconds.
 * A new station is announced with a NOTICE event "joined". A heartbeat for a live
 * station id from a different origin is refused as impersonation (event + counter).
 */
int shipsim_session_heartbeat(shipsim_session *session, const shipsim_station *station,
                              double now_wall, shipsim_refusal *why);
/* Mark stations silent for more than timeout seconds as not alive (ALARM event); they
 * lose every actuator group they hold (shipsim/authority.h). */
void shipsim_session_expire_stations(shipsim_session *session, double now_wall, double timeout);
/* The station said goodbye (a clean exit): it is no longer alive and gives back every
 * actuator group it holds, with a NOTICE "left" and no alarm. */
void shipsim_session_station_left(shipsim_session *session, const char *station_id);
/* Take over the station table of `from` (a scenario load: the people in the room stay,
 * without a new "joined" notice). Control authority does not carry over. */
void shipsim_session_adopt_stations(shipsim_session *session, const shipsim_session *from);
unsigned shipsim_session_station_count(const shipsim_session *session);
const shipsim_station *shipsim_session_station(const shipsim_session *session, unsigned index);
const shipsim_station *shipsim_session_find_station(const shipsim_session *session,
                                                    const char *station_id);

/* Queue an event (time is stamped by the session). */
void shipsim_session_post_event(shipsim_session *session, const shipsim_event *event);
/* Take the oldest queued event. Returns false if none. */
bool shipsim_session_pop_event(shipsim_session *session, shipsim_event *out);

/*
 * The sensor suite of vessel `index` (NULL if none), owned by the session. Its readings
 * are queued after every step (and at time 0 after create/reset) for the caller to take
 * (shipsim_sensor_suite_take); the bridge publishes them. The instructor's sensor faults
 * (shipsim_session_inject_fault, shipsim/faults.h) reach the suites at the next step.
 */
shipsim_sensor_suite *shipsim_session_sensors(shipsim_session *session, unsigned index);

void shipsim_session_counters_get(const shipsim_session *session, shipsim_session_counters *out);

#ifdef __cplusplus
}
#endif

#endif
