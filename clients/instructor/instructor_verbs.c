/* instructor_verbs.c — the command line of shipsim-instructor as verbs (instructor.h). */
#include "instructor.h"

#include "client_text.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define KNOT (1852.0 / 3600.0)

const char instructor_verbs_help[] =
    "  pause | resume | reset\n"
    "  step [N]                 while paused: run N ticks (default 1), then pause again\n"
    "  time-scale K             realtime/scaled clocks: K times real time (0.01 .. 1000)\n"
    "  load SCENARIO            a new exercise: a file, or a name in config/scenarios\n"
    "  wind SPEED DIR [RAMP]    wind SPEED m/s (or 25kn) coming from DIR deg, blended in\n"
    "                           over RAMP s (default 0)\n"
    "  current SPEED DIR [RAMP] current SPEED m/s (or kn) setting towards DIR deg\n"
    "  sea HS TP DIR [RAMP]     a JONSWAP sea of significant height HS m, peak period TP s,\n"
    "                           from DIR deg (refused by a server without a wave model)\n"
    "  fault inject KIND TARGET [VALUE]   KIND: rudder_jam, steering_pump (VALUE: rate\n"
    "  fault clear KIND TARGET            factor, default 0.5), engine_trip,\n"
    "                           thruster_failure, or a sensor fault SENSOR_FAULT:\n"
    "                           SENSOR gnss, gyro, mru or wind_sensor; FAULT dropout,\n"
    "                           freeze, drift (VALUE: gnss m/s in a direction the sensor\n"
    "                           draws; gyro deg/s on heading; mru deg/s on roll and\n"
    "                           pitch; wind_sensor deg/s on direction) or jump (VALUE:\n"
    "                           gnss m, the others deg likewise); e.g. gnss_drift 0 0.5.\n"
    "                           TARGET: rudder, propulsor or sensor index\n"
    "  grant GROUP STATION      give GROUP (steering, propulsor:N, propulsors, all) of the\n"
    "                           vessel to STATION\n"
    "  revoke GROUP             take GROUP from whoever holds it (nobody holds it then)\n"
    "  override GROUP           take GROUP for this station\n"
    "  release GROUP            give back what this station holds of GROUP\n"
    "  stations                 list the stations: role, vessel, last heartbeat, control\n"
    "  watch [--once]           live status view (--once: one snapshot, then exit)\n";

const char *const instructor_fault_names[] = {
    "rudder_jam",  "steering_pump", "engine_trip", "thruster_failure",
    "gnss_dropout", "gnss_freeze",  "gnss_jump",   "gyro_drift",
    "gyro_freeze",  "mru_dropout",  "wind_sensor_dropout",
    /* appended to FaultKind later */
    "gnss_drift",   "gyro_dropout", "gyro_jump",   "mru_freeze",
    "mru_drift",    "mru_jump",     "wind_sensor_freeze", "wind_sensor_drift",
    "wind_sensor_jump", NULL};

const char *instructor_fault_name(uint32_t kind)
{
  for (uint32_t k = 0; instructor_fault_names[k] != NULL; k++)
    if (k == kind)
      return instructor_fault_names[k];
  return "?";
}

bool instructor_fault_in_degrees(uint32_t kind)
{
  /* the angular drifts and jumps: typed in deg or deg/s, radians on the wire */
  static const char *const angular[] = {"gyro_drift", "gyro_jump", "mru_drift", "mru_jump",
                                        "wind_sensor_drift", "wind_sensor_jump"};
  const char *name = instructor_fault_name(kind);
  for (size_t i = 0; i < sizeof angular / sizeof angular[0]; i++)
    if (strcmp(name, angular[i]) == 0)
      return true;
  return false;
}


/* "12.5" m/s, or "25kn" knots. */
static bool speed(const char *text, double *out)
{
  char buffer[64];
  size_t n = strlen(text);
  double scale = 1.0;
  snprintf(buffer, sizeof buffer, "%s", text);
  if (n > 2 && n < sizeof buffer && strcmp(buffer + n - 2, "kn") == 0) {
    buffer[n - 2] = '\0';
    scale = KNOT;
  }
  if (!shipsim_text_number(buffer, 0.0, 200.0, out))
    return false;
  *out *= scale;
  return true;
}

static bool count(const char *text, double lo, double hi, uint32_t *out)
{
  double v;
  if (!shipsim_text_number(text, lo, hi, &v) || v != floor(v))
    return false;
  *out = (uint32_t)v;
  return true;
}

static int arguments(int argc, int least, int most, const char *verb, const char *usage,
                     char *error, size_t size)
{
  if (argc - 1 < least || argc - 1 > most)
    return shipsim_text_error(error, size, "%s: usage: %s", verb, usage);
  return 0;
}

static int environment(int argc, char **argv, instructor_verb *v, char *error, size_t size)
{
  const bool wind = strcmp(argv[0], "wind") == 0;
  const char *usage = wind ? "wind SPEED DIR [RAMP]" : "current SPEED DIR [RAMP]";
  if (arguments(argc, 2, 3, argv[0], usage, error, size) < 0)
    return -1;
  double s, d, ramp = 0.0;
  if (!speed(argv[1], &s))
    return shipsim_text_error(error, size, "%s: SPEED: expected m/s (or knots: 25kn) from 0 to 200, got '%s'",
               argv[0], argv[1]);
  if (!shipsim_text_number(argv[2], -360.0, 360.0, &d))
    return shipsim_text_error(error, size, "%s: DIR: expected degrees from -360 to 360, got '%s'", argv[0],
               argv[2]);
  if (argc > 3 && !shipsim_text_number(argv[3], 0.0, 86400.0, &ramp))
    return shipsim_text_error(error, size, "%s: RAMP: expected seconds from 0 to 86400, got '%s'", argv[0],
               argv[3]);
  v->action = INSTRUCTOR_SIM_SET_ENVIRONMENT;
  v->ramp_time = ramp;
  if (wind) {
    v->set_wind = true;
    v->wind_speed = s;
    v->wind_direction = d * SHIPSIM_DEG;
  } else {
    v->set_current = true;
    v->current_speed = s;
    v->current_direction = d * SHIPSIM_DEG;
  }
  return 0;
}

static int sea(int argc, char **argv, instructor_verb *v, char *error, size_t size)
{
  if (arguments(argc, 3, 4, "sea", "sea HS TP DIR [RAMP]", error, size) < 0)
    return -1;
  double ramp = 0.0;
  if (!shipsim_text_number(argv[1], 0.0, 30.0, &v->sea_hs))
    return shipsim_text_error(error, size, "%s: HS: expected metres from 0 to 30, got '%s'", "sea", argv[1]);
  if (!shipsim_text_number(argv[2], 0.5, 30.0, &v->sea_tp))
    return shipsim_text_error(error, size, "%s: TP: expected seconds from 0.5 to 30, got '%s'", "sea", argv[2]);
  if (!shipsim_text_number(argv[3], -360.0, 360.0, &v->sea_direction))
    return shipsim_text_error(error, size, "%s: DIR: expected degrees from -360 to 360, got '%s'", "sea",
               argv[3]);
  if (argc > 4 && !shipsim_text_number(argv[4], 0.0, 86400.0, &ramp))
    return shipsim_text_error(error, size, "%s: RAMP: expected seconds from 0 to 86400, got '%s'", "sea",
               argv[4]);
  v->sea_direction *= SHIPSIM_DEG;
  v->action = INSTRUCTOR_SIM_SET_ENVIRONMENT;
  v->set_sea = true;
  v->ramp_time = ramp;
  return 0;
}

static int fault(int argc, char **argv, instructor_verb *v, char *error, size_t size)
{
  static const char usage[] = "fault inject|clear KIND TARGET [VALUE]";
  if (argc < 4 || argc > 5 || (strcmp(argv[1], "inject") != 0 && strcmp(argv[1], "clear") != 0))
    return shipsim_text_error(error, size, "%s: usage: %s", "fault", usage);
  const bool inject = strcmp(argv[1], "inject") == 0;
  if (!inject && argc > 4)
    return shipsim_text_error(error, size, "%s: clear takes no VALUE (%s)", "fault", argv[4]);
  char kind[40];
  snprintf(kind, sizeof kind, "%s", argv[2]);
  for (char *c = kind; *c != '\0'; c++)
    if (*c == '-')
      *c = '_';
  v->fault_kind = UINT32_MAX;
  for (uint32_t k = 0; instructor_fault_names[k] != NULL; k++)
    if (strcmp(instructor_fault_names[k], kind) == 0)
      v->fault_kind = k;
  if (v->fault_kind == UINT32_MAX)
    return shipsim_text_error(error, size, "%s: unknown fault kind '%s' (see --help)", "fault", argv[2]);
  if (!count(argv[3], 0, 1000, &v->fault_target))
    return shipsim_text_error(error, size, "%s: TARGET: expected an index from 0, got '%s'", "fault", argv[3]);
  v->fault_value = 0.0;
  if (argc > 4 && !shipsim_text_number(argv[4], -1e6, 1e6, &v->fault_value))
    return shipsim_text_error(error, size, "%s: VALUE: expected a number, got '%s'", "fault", argv[4]);
  if (instructor_fault_in_degrees(v->fault_kind))
    v->fault_value *= SHIPSIM_DEG;
  v->action = inject ? INSTRUCTOR_SIM_INJECT_FAULT : INSTRUCTOR_SIM_CLEAR_FAULT;
  return 0;
}

static int control(int argc, char **argv, instructor_verb *v, char *error, size_t size)
{
  const bool grant = strcmp(argv[0], "grant") == 0;
  if (grant ? argc != 3 : argc != 2)
    return shipsim_text_error(error, size, "%s: usage: %s", argv[0],
               grant ? "grant GROUP STATION" : "revoke|override|release GROUP");
  v->kind = INSTRUCTOR_CONTROL;
  v->group = argv[1];
  v->target_station = grant ? argv[2] : "";
  v->control_action = grant                               ? INSTRUCTOR_CONTROL_GRANT
                      : strcmp(argv[0], "revoke") == 0    ? INSTRUCTOR_CONTROL_REVOKE
                      : strcmp(argv[0], "override") == 0  ? INSTRUCTOR_CONTROL_OVERRIDE
                                                          : INSTRUCTOR_CONTROL_RELEASE;
  return 0;
}

int instructor_parse(int argc, char **argv, instructor_verb *v, char *error, size_t size)
{
  memset(v, 0, sizeof *v);
  if (argc < 1)
    return shipsim_text_error(error, size, "no verb given (see --help)");
  const char *w = argv[0];
  v->word = w;
  v->kind = INSTRUCTOR_SIMULATION;
  v->scenario = "";
  v->group = "";
  v->target_station = "";
  if (strcmp(w, "pause") == 0 || strcmp(w, "resume") == 0 || strcmp(w, "reset") == 0) {
    if (arguments(argc, 0, 0, w, w, error, size) < 0)
      return -1;
    v->action = strcmp(w, "pause") == 0    ? INSTRUCTOR_SIM_PAUSE
                : strcmp(w, "resume") == 0 ? INSTRUCTOR_SIM_RESUME
                                           : INSTRUCTOR_SIM_RESET;
    return 0;
  }
  if (strcmp(w, "step") == 0) {
    if (arguments(argc, 0, 1, w, "step [N]", error, size) < 0)
      return -1;
    v->action = INSTRUCTOR_SIM_STEP;
    v->step_count = 1;
    if (argc > 1 && !count(argv[1], 1, 100000, &v->step_count))
      return shipsim_text_error(error, size, "%s: N: expected ticks from 1 to 100000, got '%s'", w, argv[1]);
    return 0;
  }
  if (strcmp(w, "time-scale") == 0) {
    if (arguments(argc, 1, 1, w, "time-scale K", error, size) < 0)
      return -1;
    v->action = INSTRUCTOR_SIM_TIME_SCALE;
    if (!shipsim_text_number(argv[1], 0.01, 1000.0, &v->time_scale))
      return shipsim_text_error(error, size, "%s: K: expected a factor from 0.01 to 1000, got '%s'", w,
                 argv[1]);
    return 0;
  }
  if (strcmp(w, "load") == 0) {
    if (arguments(argc, 1, 1, w, "load SCENARIO", error, size) < 0)
      return -1;
    v->action = INSTRUCTOR_SIM_LOAD_SCENARIO;
    v->scenario = argv[1];
    return 0;
  }
  if (strcmp(w, "wind") == 0 || strcmp(w, "current") == 0)
    return environment(argc, argv, v, error, size);
  if (strcmp(w, "sea") == 0)
    return sea(argc, argv, v, error, size);
  if (strcmp(w, "fault") == 0)
    return fault(argc, argv, v, error, size);
  if (strcmp(w, "grant") == 0 || strcmp(w, "revoke") == 0 || strcmp(w, "override") == 0 ||
      strcmp(w, "release") == 0)
    return control(argc, argv, v, error, size);
  if (strcmp(w, "stations") == 0) {
    v->kind = INSTRUCTOR_STATIONS;
    return arguments(argc, 0, 0, w, "stations", error, size);
  }
  if (strcmp(w, "watch") == 0) {
    v->kind = INSTRUCTOR_WATCH;
    if (argc == 2 && strcmp(argv[1], "--once") == 0) {
      v->once = true;
      return 0;
    }
    return arguments(argc, 0, 0, w, "watch [--once]", error, size);
  }
  return shipsim_text_error(error, size, "unknown verb '%s' (see --help)", w);
}
