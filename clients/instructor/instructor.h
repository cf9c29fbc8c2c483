/*
 * instructor.h — shipsim-instructor's verbs as parsed from the command line (pure, no
 * DDS: instructor_verbs.c) and the program's parts that talk to the server
 * (instructor_main.c: one verb, its answer; instructor_watch.c: the live status view).
 *
 * Units as a person gives them: speeds in m/s (or knots with a "kn" suffix: 25kn),
 * directions and angles in degrees, times in seconds; the verb is turned into SI and
 * radians for the wire.
 */
#ifndef SHIPSIM_INSTRUCTOR_H
#define SHIPSIM_INSTRUCTOR_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef enum instructor_kind {
  INSTRUCTOR_SIMULATION,   /* a SimulationControl verb */
  INSTRUCTOR_CONTROL,      /* a ControlRequest */
  INSTRUCTOR_STATIONS,     /* list the stations (a query, nothing is sent) */
  INSTRUCTOR_WATCH         /* the live status view */
} instructor_kind;

/* Values as in SimulationAction / ControlAction / FaultKind of the IDL. */
enum {
  INSTRUCTOR_SIM_PAUSE, INSTRUCTOR_SIM_RESUME, INSTRUCTOR_SIM_STEP,
  INSTRUCTOR_SIM_TIME_SCALE, INSTRUCTOR_SIM_RESET, INSTRUCTOR_SIM_LOAD_SCENARIO,
  INSTRUCTOR_SIM_SET_ENVIRONMENT, INSTRUCTOR_SIM_INJECT_FAULT, INSTRUCTOR_SIM_CLEAR_FAULT
};
enum {
  INSTRUCTOR_CONTROL_REQUEST, INSTRUCTOR_CONTROL_RELEASE, INSTRUCTOR_CONTROL_GRANT,
  INSTRUCTOR_CONTROL_REVOKE, INSTRUCTOR_CONTROL_OVERRIDE
};

typedef struct instructor_verb {
  instructor_kind kind;
  const char *word;          /* the verb as typed ("pause", "wind", ...) */
  /* SimulationControl */
  uint32_t action;
  uint32_t step_count;
  double time_scale;
  const char *scenario;
  bool set_wind, set_current, set_sea;
  double wind_speed, wind_direction;        /* m/s, rad coming from */
  double current_speed, current_direction;  /* m/s, rad setting towards */
  double sea_hs, sea_tp, sea_direction;     /* m, s, rad coming from */
  double ramp_time;                         /* s */
  uint32_t fault_kind, fault_target;
  double fault_value;
  /* ControlRequest */
  uint32_t control_action;
  const char *group;
  const char *target_station;
  /* watch */
  bool once;
} instructor_verb;

/*
 * Parse the verb and its arguments (argv[0] is the verb). Returns 0, or -1 with a
 * sentence for the person in `error` (bad usage: exit status 2). Strings point into argv.
 */
int instructor_parse(int argc, char **argv, instructor_verb *out, char *error, size_t size);

/* The verbs, one per line, for --help. */
extern const char instructor_verbs_help[];

/* The fault kinds by name ("rudder_jam", ...), NULL-terminated, in FaultKind order. */
extern const char *const instructor_fault_names[];
/* Its name ("?" for a kind this build does not know), and whether its VALUE is typed in
 * degrees (or deg/s) and sent in radians: the gyro's, MRU's and wind sensor's drift and
 * jump. */
const char *instructor_fault_name(uint32_t kind);
bool instructor_fault_in_degrees(uint32_t kind);

#endif
