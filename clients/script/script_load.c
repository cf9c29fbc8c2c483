/*
 * script_load.c — a script file -> struct script (script.h), through the config
 * library's YAML pipeline (shipsim/config_yaml.h): the file is read, parsed by
 * libyaml (syntax errors, duplicate keys), loaded by libcyaml against the schema below
 * (unknown keys, missing keys, wrong types: "FILE:LINE: field 'steps[3].expect.near':
 * expected a number, got 'abc'"), its numbers held to a strict reading, and then every
 * step is checked for meaning here (one action per step, the timing it needs, one
 * comparator...), with the line found from the field path.
 *
 * `where:` is a free mapping of field paths to values; libcyaml cannot describe that, so
 * the schema ignores it and it is read from the file's node tree.
 */
#include "script.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/config_yaml.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* ---- what the file holds (NULL pointer = left out) ----------------------------------- */

typedef struct raw_engine {
  uint32_t *propulsor;
  int32_t *telegraph;
  double *rpm;
  double *pitch_ratio;
} raw_engine;

typedef struct raw_helm {
  int *steering;
  double *rudder_deg;
  int32_t *nfu_tiller;
  double *heading_deg;
  double *rot_limit_deg_s;
  double *rudder_limit_deg;
  int32_t *telegraph;
  double *rpm;
  double *pitch_ratio;
  uint32_t *propulsor;
  raw_engine *engines;
  unsigned engine_count;
} raw_helm;

typedef struct raw_thruster {
  uint32_t propulsor;
  double rpm;
  double *pitch_ratio;
  double *azimuth_deg;
} raw_thruster;

typedef struct raw_control {
  int action;
  char *group;
  char *target_station;
} raw_control;

typedef struct raw_wind {
  double speed;
  double direction_deg;
} raw_wind;

typedef struct raw_fault {
  int kind;
  uint32_t target;
  double *value;
} raw_fault;

typedef struct raw_simulation {
  int action;
  uint32_t *steps;
  double *scale;
  char *scenario;
  raw_wind *wind;
  raw_wind *current;
  double *ramp_time;
  raw_fault *fault;
} raw_simulation;

typedef struct raw_expect {
  char *topic;
  char *field;
  char *equals;
  char *contains;
  char **one_of;
  unsigned one_of_count;
  double *near;
  double *tolerance;
  double *near_deg;
  double *tolerance_deg;
  double *at_least;
  double *at_least_deg;
  double *at_most;
  double *at_most_deg;
  double *between;
  double *between_deg;
} raw_expect;

typedef struct raw_answer {
  char *code;
  int *kind;
  char *field;
  double *within;
} raw_answer;

typedef struct raw_step {
  char *name;
  double *at;
  double *within;
  double *during;
  char *vessel;
  raw_helm *helm;
  raw_thruster *thrusters;
  unsigned thruster_count;
  raw_control *control;
  raw_simulation *simulation;
  raw_expect *expect;
  raw_answer *expect_event;
  raw_answer *expect_refusal;
  char *station;
  bool *impostor;
  char *silence;
  double *hold;
} raw_step;

typedef struct raw_station {
  char *id;
  char *role;
} raw_station;

typedef struct raw_script {
  char *name;
  char *description;
  char *scenario;
  char *vessel;
  double *timeout;
  bool *take_control;
  raw_station *stations;
  unsigned station_count;
  raw_step *steps;
  unsigned step_count;
} raw_script;

/* ---- schema ------------------------------------------------------------------------- */

#define REQUIRED CYAML_FLAG_DEFAULT
#define OPTIONAL CYAML_FLAG_OPTIONAL
#define TEXT(key, flags, type, member) \
  CYAML_FIELD_STRING_PTR(key, flags, type, member, 0, CYAML_UNLIMITED)

static const cyaml_schema_value_t number = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_value_t text_entry = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, CYAML_UNLIMITED)};

static const cyaml_strval_t steering_words[] = {
    {"follow-up", SCRIPT_STEERING_FOLLOW_UP},
    {"non-follow-up", SCRIPT_STEERING_NON_FOLLOW_UP},
    {"autopilot", SCRIPT_STEERING_AUTOPILOT},
};

static const cyaml_schema_field_t engine_fields[] = {
    CYAML_FIELD_UINT_PTR("propulsor", OPTIONAL, raw_engine, propulsor),
    CYAML_FIELD_INT_PTR("telegraph", OPTIONAL, raw_engine, telegraph),
    CYAML_FIELD_FLOAT_PTR("rpm", OPTIONAL, raw_engine, rpm),
    CYAML_FIELD_FLOAT_PTR("pitch_ratio", OPTIONAL, raw_engine, pitch_ratio),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t engine_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_engine, engine_fields)};

static const cyaml_schema_field_t helm_fields[] = {
    CYAML_FIELD_ENUM_PTR("steering", OPTIONAL | CYAML_FLAG_STRICT, raw_helm, steering,
                         steering_words, CYAML_ARRAY_LEN(steering_words)),
    CYAML_FIELD_FLOAT_PTR("rudder_deg", OPTIONAL, raw_helm, rudder_deg),
    CYAML_FIELD_INT_PTR("nfu_tiller", OPTIONAL, raw_helm, nfu_tiller),
    CYAML_FIELD_FLOAT_PTR("heading_deg", OPTIONAL, raw_helm, heading_deg),
    CYAML_FIELD_FLOAT_PTR("rot_limit_deg_s", OPTIONAL, raw_helm, rot_limit_deg_s),
    CYAML_FIELD_FLOAT_PTR("rudder_limit_deg", OPTIONAL, raw_helm, rudder_limit_deg),
    CYAML_FIELD_INT_PTR("telegraph", OPTIONAL, raw_helm, telegraph),
    CYAML_FIELD_FLOAT_PTR("rpm", OPTIONAL, raw_helm, rpm),
    CYAML_FIELD_FLOAT_PTR("pitch_ratio", OPTIONAL, raw_helm, pitch_ratio),
    CYAML_FIELD_UINT_PTR("propulsor", OPTIONAL, raw_helm, propulsor),
    CYAML_FIELD_SEQUENCE_COUNT("engines", CYAML_FLAG_POINTER | OPTIONAL, raw_helm, engines,
                               engine_count, &engine_schema, 1, SCRIPT_MAX_ENGINES),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t thruster_fields[] = {
    CYAML_FIELD_UINT("propulsor", REQUIRED, raw_thruster, propulsor),
    CYAML_FIELD_FLOAT("rpm", REQUIRED, raw_thruster, rpm),
    CYAML_FIELD_FLOAT_PTR("pitch_ratio", OPTIONAL, raw_thruster, pitch_ratio),
    CYAML_FIELD_FLOAT_PTR("azimuth_deg", OPTIONAL, raw_thruster, azimuth_deg),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t thruster_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_thruster, thruster_fields)};

static const cyaml_strval_t control_words[] = {
    {"request", SCRIPT_CONTROL_REQUEST}, {"release", SCRIPT_CONTROL_RELEASE},
    {"grant", SCRIPT_CONTROL_GRANT},     {"revoke", SCRIPT_CONTROL_REVOKE},
    {"override", SCRIPT_CONTROL_OVERRIDE},
};

static const cyaml_schema_field_t control_fields[] = {
    CYAML_FIELD_ENUM("action", CYAML_FLAG_STRICT, raw_control, action, control_words,
                     CYAML_ARRAY_LEN(control_words)),
    TEXT("group", REQUIRED, raw_control, group),
    TEXT("target_station", OPTIONAL, raw_control, target_station),
    CYAML_FIELD_END,
};

static const cyaml_strval_t simulation_words[] = {
    {"pause", SCRIPT_SIM_PAUSE},
    {"resume", SCRIPT_SIM_RESUME},
    {"step", SCRIPT_SIM_STEP},
    {"time_scale", SCRIPT_SIM_TIME_SCALE},
    {"reset", SCRIPT_SIM_RESET},
    {"load_scenario", SCRIPT_SIM_LOAD_SCENARIO},
    {"set_environment", SCRIPT_SIM_SET_ENVIRONMENT},
    {"inject_fault", SCRIPT_SIM_INJECT_FAULT},
    {"clear_fault", SCRIPT_SIM_CLEAR_FAULT},
};

/* Values as in FaultKind of session_types.idl. */
static const cyaml_strval_t fault_words[] = {
    {"rudder_jam", 0},       {"steering_pump", 1}, {"engine_trip", 2},
    {"thruster_failure", 3}, {"gnss_dropout", 4},  {"gnss_freeze", 5},
    {"gnss_jump", 6},        {"gyro_drift", 7},    {"gyro_freeze", 8},
    {"mru_dropout", 9},      {"wind_sensor_dropout", 10},
    /* appended to FaultKind later */
    {"gnss_drift", 11},      {"gyro_dropout", 12}, {"gyro_jump", 13},
    {"mru_freeze", 14},      {"mru_drift", 15},    {"mru_jump", 16},
    {"wind_sensor_freeze", 17}, {"wind_sensor_drift", 18}, {"wind_sensor_jump", 19},
};

static const cyaml_schema_field_t wind_fields[] = {
    CYAML_FIELD_FLOAT("speed", REQUIRED, raw_wind, speed),
    CYAML_FIELD_FLOAT("direction_deg", REQUIRED, raw_wind, direction_deg),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t fault_fields[] = {
    CYAML_FIELD_ENUM("kind", CYAML_FLAG_STRICT, raw_fault, kind, fault_words,
                     CYAML_ARRAY_LEN(fault_words)),
    CYAML_FIELD_UINT("target", OPTIONAL, raw_fault, target),
    CYAML_FIELD_FLOAT_PTR("value", OPTIONAL, raw_fault, value),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t simulation_fields[] = {
    CYAML_FIELD_ENUM("action", CYAML_FLAG_STRICT, raw_simulation, action, simulation_words,
                     CYAML_ARRAY_LEN(simulation_words)),
    CYAML_FIELD_UINT_PTR("steps", OPTIONAL, raw_simulation, steps),
    CYAML_FIELD_FLOAT_PTR("scale", OPTIONAL, raw_simulation, scale),
    TEXT("scenario", OPTIONAL, raw_simulation, scenario),
    CYAML_FIELD_MAPPING_PTR("wind", OPTIONAL, raw_simulation, wind, wind_fields),
    CYAML_FIELD_MAPPING_PTR("current", OPTIONAL, raw_simulation, current, wind_fields),
    CYAML_FIELD_FLOAT_PTR("ramp_time", OPTIONAL, raw_simulation, ramp_time),
    CYAML_FIELD_MAPPING_PTR("fault", OPTIONAL, raw_simulation, fault, fault_fields),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t expect_fields[] = {
    TEXT("topic", REQUIRED, raw_expect, topic),
    TEXT("field", REQUIRED, raw_expect, field),
    CYAML_FIELD_IGNORE("where", OPTIONAL),
    TEXT("equals", OPTIONAL, raw_expect, equals),
    TEXT("contains", OPTIONAL, raw_expect, contains),
    CYAML_FIELD_SEQUENCE_COUNT("one_of", CYAML_FLAG_POINTER | OPTIONAL, raw_expect, one_of,
                               one_of_count, &text_entry, 1, CYAML_UNLIMITED),
    CYAML_FIELD_FLOAT_PTR("near", OPTIONAL, raw_expect, near),
    CYAML_FIELD_FLOAT_PTR("tolerance", OPTIONAL, raw_expect, tolerance),
    CYAML_FIELD_FLOAT_PTR("near_deg", OPTIONAL, raw_expect, near_deg),
    CYAML_FIELD_FLOAT_PTR("tolerance_deg", OPTIONAL, raw_expect, tolerance_deg),
    CYAML_FIELD_FLOAT_PTR("at_least", OPTIONAL, raw_expect, at_least),
    CYAML_FIELD_FLOAT_PTR("at_least_deg", OPTIONAL, raw_expect, at_least_deg),
    CYAML_FIELD_FLOAT_PTR("at_most", OPTIONAL, raw_expect, at_most),
    CYAML_FIELD_FLOAT_PTR("at_most_deg", OPTIONAL, raw_expect, at_most_deg),
    CYAML_FIELD_SEQUENCE_FIXED("between", CYAML_FLAG_POINTER | OPTIONAL, raw_expect, between,
                               &number, 2),
    CYAML_FIELD_SEQUENCE_FIXED("between_deg", CYAML_FLAG_POINTER | OPTIONAL, raw_expect,
                               between_deg, &number, 2),
    CYAML_FIELD_END,
};

/* Values as in EventKind of session_types.idl. */
static const cyaml_strval_t event_kind_words[] = {
    {"ack", 0}, {"refused", 1}, {"alarm", 2}, {"alarm_cleared", 3}, {"notice", 4},
};

static const cyaml_schema_field_t event_fields[] = {
    TEXT("code", OPTIONAL, raw_answer, code),
    CYAML_FIELD_ENUM_PTR("kind", OPTIONAL | CYAML_FLAG_STRICT, raw_answer, kind,
                         event_kind_words, CYAML_ARRAY_LEN(event_kind_words)),
    TEXT("field", OPTIONAL, raw_answer, field),
    CYAML_FIELD_FLOAT_PTR("within", OPTIONAL, raw_answer, within),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t refusal_fields[] = {
    TEXT("code", OPTIONAL, raw_answer, code),
    TEXT("field", OPTIONAL, raw_answer, field),
    CYAML_FIELD_FLOAT_PTR("within", OPTIONAL, raw_answer, within),
    CYAML_FIELD_END,
};

static const cyaml_schema_field_t step_fields[] = {
    TEXT("name", OPTIONAL, raw_step, name),
    CYAML_FIELD_FLOAT_PTR("at", OPTIONAL, raw_step, at),
    CYAML_FIELD_SEQUENCE_FIXED("within", CYAML_FLAG_POINTER | OPTIONAL, raw_step, within,
                               &number, 2),
    CYAML_FIELD_SEQUENCE_FIXED("during", CYAML_FLAG_POINTER | OPTIONAL, raw_step, during,
                               &number, 2),
    TEXT("vessel", OPTIONAL, raw_step, vessel),
    CYAML_FIELD_MAPPING_PTR("helm", OPTIONAL, raw_step, helm, helm_fields),
    CYAML_FIELD_SEQUENCE_COUNT("thrusters", CYAML_FLAG_POINTER | OPTIONAL, raw_step, thrusters,
                               thruster_count, &thruster_schema, 1, SCRIPT_MAX_ENGINES),
    CYAML_FIELD_MAPPING_PTR("control", OPTIONAL, raw_step, control, control_fields),
    CYAML_FIELD_MAPPING_PTR("simulation", OPTIONAL, raw_step, simulation, simulation_fields),
    CYAML_FIELD_MAPPING_PTR("expect", OPTIONAL, raw_step, expect, expect_fields),
    CYAML_FIELD_MAPPING_PTR("expect_event", OPTIONAL, raw_step, expect_event, event_fields),
    CYAML_FIELD_MAPPING_PTR("expect_refusal", OPTIONAL, raw_step, expect_refusal,
                            refusal_fields),
    TEXT("station", OPTIONAL, raw_step, station),
    CYAML_FIELD_BOOL_PTR("impostor", OPTIONAL, raw_step, impostor),
    TEXT("silence", OPTIONAL, raw_step, silence),
    CYAML_FIELD_FLOAT_PTR("hold", OPTIONAL, raw_step, hold),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t step_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_step, step_fields)};

static const cyaml_schema_field_t station_fields[] = {
    TEXT("id", REQUIRED, raw_station, id),
    TEXT("role", OPTIONAL, raw_station, role),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t station_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_station, station_fields)};

static const cyaml_schema_field_t script_fields[] = {
    TEXT("name", REQUIRED, raw_script, name),
    TEXT("description", OPTIONAL, raw_script, description),
    TEXT("scenario", OPTIONAL, raw_script, scenario),
    TEXT("vessel", OPTIONAL, raw_script, vessel),
    CYAML_FIELD_FLOAT_PTR("timeout", OPTIONAL, raw_script, timeout),
    CYAML_FIELD_BOOL_PTR("take_control", OPTIONAL, raw_script, take_control),
    CYAML_FIELD_SEQUENCE_COUNT("stations", CYAML_FLAG_POINTER | OPTIONAL, raw_script, stations,
                               station_count, &station_schema, 1, SCRIPT_MAX_STATIONS),
    CYAML_FIELD_SEQUENCE_COUNT("steps", CYAML_FLAG_POINTER, raw_script, steps, step_count,
                               &step_schema, 1, CYAML_UNLIMITED),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t script_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, raw_script, script_fields)};

/* ---- helpers -------------------------------------------------------------------------- */

typedef struct loader {
  const shipsim_config_yaml *yaml;
  shipsim_diagnostic *diag;
  char field[128];              /* scratch for field paths */
} loader;

/* Refuse with the field path "steps[i].rest" (rest may be ""), placed on its line. */
static int refuse_step(loader *l, unsigned i, const char *rest, const char *format, ...)
    __attribute__((format(printf, 4, 5)));

static int refuse_step(loader *l, unsigned i, const char *rest, const char *format, ...)
{
  char message[sizeof l->diag->message];
  va_list args;
  va_start(args, format);
  vsnprintf(message, sizeof message, format, args);
  va_end(args);
  snprintf(l->field, sizeof l->field, "steps[%u]%s%s", i, rest[0] != '\0' ? "." : "", rest);
  shipsim_diagnostic_set(l->diag, l->field, "%s", message);
  l->diag->line = 0;
  shipsim_config_yaml_place(l->yaml, l->diag);
  return SHIPSIM_E_CONFIG;
}

/* Copy text (which may be NULL) into *out; false when out of memory. */
static bool copy_into(const char *text, char **out)
{
  return shipsim_config_copy_text(text, out) == SHIPSIM_OK;
}

static int64_t seconds_ns(double s)
{
  return (int64_t)llround(s * 1e9);
}

static bool is_time(double s)
{
  return isfinite(s) && s >= 0.0 && s <= 1e9;
}

/* A NUL-terminated copy of a scalar's text, or NULL when out of memory. */
static char *scalar_text(const shipsim_config_yaml_node *node)
{
  char *text = malloc(node->length + 1);
  if (text != NULL) {
    memcpy(text, node->text, node->length);
    text[node->length] = '\0';
  }
  return text;
}

/* ---- steps ---------------------------------------------------------------------------- */

static int load_where(loader *l, unsigned i, script_expect *e)
{
  char path[64];
  snprintf(path, sizeof path, "steps[%u].expect.where", i);
  shipsim_config_yaml_node where = shipsim_config_yaml_find(l->yaml, path);
  if (where.kind == SHIPSIM_CONFIG_YAML_ABSENT)
    return SHIPSIM_OK;
  if (where.kind != SHIPSIM_CONFIG_YAML_MAPPING || where.entries == 0)
    return refuse_step(l, i, "expect.where",
                       "expected a mapping of field paths to values, e.g. "
                       "{vessel_id: tug}");
  e->where = calloc(where.entries, sizeof *e->where);
  if (e->where == NULL)
    return SHIPSIM_E_NOMEM;
  for (size_t k = 0; k < where.entries; k++) {
    shipsim_config_yaml_node key, value;
    shipsim_config_yaml_entry(l->yaml, path, k, &key, &value);
    if (key.kind != SHIPSIM_CONFIG_YAML_SCALAR || value.kind != SHIPSIM_CONFIG_YAML_SCALAR) {
      int result = refuse_step(l, i, "expect.where",
                               "each condition is 'field: value' with a single value");
      if (value.kind != SHIPSIM_CONFIG_YAML_ABSENT)
        l->diag->line = value.line;
      return result;
    }
    script_condition *c = &e->where[e->where_count++];
    c->field = scalar_text(&key);
    c->value = scalar_text(&value);
    c->line = key.line;
    if (c->field == NULL || c->value == NULL)
      return SHIPSIM_E_NOMEM;
  }
  return SHIPSIM_OK;
}

static int load_expect(loader *l, unsigned i, const raw_expect *r, script_expect *e)
{
  if (!copy_into(r->topic, &e->topic) || !copy_into(r->field, &e->field))
    return SHIPSIM_E_NOMEM;
  if (r->topic[0] == '\0')
    return refuse_step(l, i, "expect.topic", "expected a topic name, e.g. VesselState");
  if (r->field[0] == '\0')
    return refuse_step(l, i, "expect.field", "expected a field path, e.g. rudders[0].angle");
  snprintf(l->field, sizeof l->field, "steps[%u].expect.field", i);
  e->field_line = shipsim_config_yaml_line(l->yaml, l->field, SHIPSIM_CONFIG_YAML_VALUE);

  const char *given[12];
  unsigned n = 0;
  if (r->equals != NULL) given[n++] = "equals";
  if (r->contains != NULL) given[n++] = "contains";
  if (r->one_of != NULL) given[n++] = "one_of";
  if (r->near != NULL) given[n++] = "near";
  if (r->near_deg != NULL) given[n++] = "near_deg";
  if (r->at_least != NULL) given[n++] = "at_least";
  if (r->at_least_deg != NULL) given[n++] = "at_least_deg";
  if (r->at_most != NULL) given[n++] = "at_most";
  if (r->at_most_deg != NULL) given[n++] = "at_most_deg";
  if (r->between != NULL) given[n++] = "between";
  if (r->between_deg != NULL) given[n++] = "between_deg";
  static const char comparators[] =
      "equals, one_of, contains, near (+ tolerance), at_least, at_most, between, or their "
      "_deg forms";
  if (n == 0)
    return refuse_step(l, i, "expect", "no comparator; give one of %s", comparators);
  if (n > 1)
    return refuse_step(l, i, "expect", "'%s' and '%s' both given; one comparator per "
                       "expectation (write two steps)", given[0], given[1]);
  if (r->tolerance != NULL && r->near == NULL)
    return refuse_step(l, i, "expect.tolerance", "tolerance goes with near%s",
                       r->near_deg != NULL ? " (with near_deg, write tolerance_deg)" : "");
  if (r->tolerance_deg != NULL && r->near_deg == NULL)
    return refuse_step(l, i, "expect.tolerance_deg", "tolerance_deg goes with near_deg%s",
                       r->near != NULL ? " (with near, write tolerance)" : "");

  const double scale = strstr(given[0], "_deg") != NULL ? DEG : 1.0;
  e->degrees = scale != 1.0;
  double values[2] = {0.0, 0.0};
  const char *key = given[0];
  if (r->equals != NULL || r->one_of != NULL || r->contains != NULL) {
    const char *single = r->equals != NULL ? r->equals : r->contains;
    e->comparator = r->equals != NULL     ? SCRIPT_EQUALS
                    : r->contains != NULL ? SCRIPT_CONTAINS
                                          : SCRIPT_ONE_OF;
    e->text_count = single != NULL ? 1 : r->one_of_count;
    e->texts = calloc(e->text_count, sizeof *e->texts);
    if (e->texts == NULL)
      return SHIPSIM_E_NOMEM;
    for (unsigned k = 0; k < e->text_count; k++)
      if (!copy_into(single != NULL ? single : r->one_of[k], &e->texts[k]))
        return SHIPSIM_E_NOMEM;
  } else if (r->near != NULL || r->near_deg != NULL) {
    e->comparator = SCRIPT_NEAR;
    const double *tolerance = r->near != NULL ? r->tolerance : r->tolerance_deg;
    if (tolerance == NULL)
      return refuse_step(l, i, "expect", "%s needs %s: how far from %g is still near",
                         key, r->near != NULL ? "tolerance" : "tolerance_deg",
                         r->near != NULL ? *r->near : *r->near_deg);
    values[0] = r->near != NULL ? *r->near : *r->near_deg;
    values[1] = *tolerance;
    if (!(isfinite(values[1]) && values[1] >= 0.0))
      return refuse_step(l, i, r->near != NULL ? "expect.tolerance" : "expect.tolerance_deg",
                         "expected a finite number >= 0, got %g", values[1]);
  } else if (r->at_least != NULL || r->at_least_deg != NULL) {
    e->comparator = SCRIPT_AT_LEAST;
    values[0] = r->at_least != NULL ? *r->at_least : *r->at_least_deg;
  } else if (r->at_most != NULL || r->at_most_deg != NULL) {
    e->comparator = SCRIPT_AT_MOST;
    values[0] = r->at_most != NULL ? *r->at_most : *r->at_most_deg;
  } else {
    e->comparator = SCRIPT_BETWEEN;
    const double *pair = r->between != NULL ? r->between : r->between_deg;
    values[0] = pair[0];
    values[1] = pair[1];
    if (!(values[0] <= values[1]))
      return refuse_step(l, i, r->between != NULL ? "expect.between" : "expect.between_deg",
                         "expected [low, high] with low <= high, got [%g, %g]", values[0],
                         values[1]);
  }
  if (e->comparator != SCRIPT_EQUALS && e->comparator != SCRIPT_ONE_OF &&
      e->comparator != SCRIPT_CONTAINS) {
    char where[48];
    snprintf(where, sizeof where, "expect.%s", key);
    if (!isfinite(values[0]) || !isfinite(values[1]))
      return refuse_step(l, i, where, "expected a finite number");
  }
  e->a = values[0] * scale;
  e->b = values[1] * scale;
  return load_where(l, i, e);
}

static int load_engine(loader *l, unsigned i, const char *where, const uint32_t *propulsor,
                       const int32_t *telegraph, const double *rpm, const double *pitch_ratio,
                       script_engine *out)
{
  if (telegraph != NULL && rpm != NULL)
    return refuse_step(l, i, where, "telegraph and rpm both given; order one or the other");
  if (pitch_ratio != NULL && rpm == NULL)
    return refuse_step(l, i, where, "pitch_ratio goes with rpm");
  if (telegraph == NULL && rpm == NULL)
    return refuse_step(l, i, where, "an engine order needs telegraph or rpm");
  out->propulsor = propulsor != NULL ? *propulsor : 0;
  out->use_telegraph = telegraph != NULL;
  out->telegraph_step = telegraph != NULL ? *telegraph : 0;
  out->rpm = rpm != NULL ? *rpm : 0.0;
  out->pitch_ratio = pitch_ratio != NULL ? *pitch_ratio : 0.0;
  return SHIPSIM_OK;
}

static int load_helm(loader *l, unsigned i, const raw_helm *r, script_helm *h)
{
  bool engine_keys = r->telegraph != NULL || r->rpm != NULL || r->pitch_ratio != NULL ||
                     r->propulsor != NULL;
  if (engine_keys && r->engines != NULL)
    return refuse_step(l, i, "helm.engines", "give either engines: [...] or telegraph/rpm "
                       "(+ propulsor) for one engine, not both");
  if (engine_keys) {
    int result = load_engine(l, i, "helm", r->propulsor, r->telegraph, r->rpm, r->pitch_ratio,
                             &h->engines[0]);
    if (result != SHIPSIM_OK)
      return result;
    h->engine_count = 1;
  }
  for (unsigned k = 0; k < r->engine_count; k++) {
    char where[32];
    snprintf(where, sizeof where, "helm.engines[%u]", k);
    const raw_engine *e = &r->engines[k];
    int result = load_engine(l, i, where, e->propulsor, e->telegraph, e->rpm, e->pitch_ratio,
                             &h->engines[k]);
    if (result != SHIPSIM_OK)
      return result;
    h->engine_count = k + 1;
  }

  /* The steering mode follows from the orders given, or is said outright. */
  int implied = -1;
  const char *implied_by = NULL;
  if (r->rudder_deg != NULL) {
    implied = SCRIPT_STEERING_FOLLOW_UP;
    implied_by = "rudder_deg";
  }
  if (r->nfu_tiller != NULL) {
    if (implied >= 0)
      return refuse_step(l, i, "helm.nfu_tiller", "%s and nfu_tiller are orders for different "
                         "steering modes", implied_by);
    implied = SCRIPT_STEERING_NON_FOLLOW_UP;
    implied_by = "nfu_tiller";
  }
  if (r->heading_deg != NULL) {
    if (implied >= 0)
      return refuse_step(l, i, "helm.heading_deg", "%s and heading_deg are orders for "
                         "different steering modes", implied_by);
    implied = SCRIPT_STEERING_AUTOPILOT;
    implied_by = "heading_deg";
  }
  if ((r->rot_limit_deg_s != NULL || r->rudder_limit_deg != NULL) &&
      implied != SCRIPT_STEERING_AUTOPILOT &&
      !(r->steering != NULL && *r->steering == SCRIPT_STEERING_AUTOPILOT))
    return refuse_step(l, i, r->rot_limit_deg_s != NULL ? "helm.rot_limit_deg_s"
                                                       : "helm.rudder_limit_deg",
                       "goes with the autopilot (heading_deg)");
  if (r->steering != NULL) {
    static const char *const words[] = {"follow-up", "non-follow-up", "autopilot"};
    if (implied >= 0 && implied != *r->steering)
      return refuse_step(l, i, "helm.steering", "steering %s contradicts %s (an order for %s)",
                         words[*r->steering], implied_by, words[implied]);
    if (implied < 0) {
      static const char *const needs[] = {"rudder_deg", "nfu_tiller", "heading_deg"};
      return refuse_step(l, i, "helm.steering", "steering %s needs its order: %s",
                         words[*r->steering], needs[*r->steering]);
    }
  }
  if (implied >= 0) {
    h->steering_valid = true;
    h->steering = (script_steering)implied;
    h->rudder_order = r->rudder_deg != NULL ? *r->rudder_deg * DEG : 0.0;
    h->nfu_tiller = r->nfu_tiller != NULL ? *r->nfu_tiller : 0;
    h->heading_order = r->heading_deg != NULL ? *r->heading_deg * DEG : 0.0;
    h->rot_limit = r->rot_limit_deg_s != NULL ? *r->rot_limit_deg_s * DEG : 0.0;
    h->rudder_limit = r->rudder_limit_deg != NULL ? *r->rudder_limit_deg * DEG : 0.0;
  }
  if (!h->steering_valid && h->engine_count == 0)
    return refuse_step(l, i, "helm", "no order; give rudder_deg, nfu_tiller, heading_deg "
                       "(steering) and/or telegraph, rpm or engines");
  /* NaN and out-of-range values are allowed on purpose: a script may test refusals. */
  return SHIPSIM_OK;
}

static int load_thrusters(const raw_step *r, script_thrusters *t)
{
  t->count = r->thruster_count;
  for (unsigned k = 0; k < r->thruster_count; k++) {
    const raw_thruster *e = &r->thrusters[k];
    t->entries[k].propulsor = e->propulsor;
    t->entries[k].rpm = e->rpm;
    t->entries[k].pitch_ratio = e->pitch_ratio != NULL ? *e->pitch_ratio : 0.0;
    t->entries[k].azimuth = e->azimuth_deg != NULL ? *e->azimuth_deg * DEG : 0.0;
  }
  return SHIPSIM_OK;
}

static int load_control(loader *l, unsigned i, const raw_control *r, script_control *c)
{
  c->action = (script_control_action)r->action;
  if (!copy_into(r->group, &c->group) ||
      !copy_into(r->target_station != NULL ? r->target_station : "", &c->target_station))
    return SHIPSIM_E_NOMEM;
  if (c->action == SCRIPT_CONTROL_GRANT && c->target_station[0] == '\0')
    return refuse_step(l, i, "control", "grant needs target_station: the station to give "
                       "the group to");
  if (c->action != SCRIPT_CONTROL_GRANT && r->target_station != NULL)
    return refuse_step(l, i, "control.target_station", "target_station goes with grant");
  return SHIPSIM_OK;
}

static int load_simulation(loader *l, unsigned i, const raw_simulation *r,
                           script_simulation *s)
{
  static const char *const uses[] = {
      [SCRIPT_SIM_STEP] = "steps", [SCRIPT_SIM_TIME_SCALE] = "scale",
      [SCRIPT_SIM_LOAD_SCENARIO] = "scenario", [SCRIPT_SIM_SET_ENVIRONMENT] = "wind/current",
      [SCRIPT_SIM_INJECT_FAULT] = "fault", [SCRIPT_SIM_CLEAR_FAULT] = "fault"};
  s->action = (script_simulation_action)r->action;
  const char *action = simulation_words[r->action].str;
  struct {
    const char *key;
    bool given;
    bool allowed;
  } keys[] = {
      {"steps", r->steps != NULL, s->action == SCRIPT_SIM_STEP},
      {"scale", r->scale != NULL, s->action == SCRIPT_SIM_TIME_SCALE},
      {"scenario", r->scenario != NULL, s->action == SCRIPT_SIM_LOAD_SCENARIO},
      {"wind", r->wind != NULL, s->action == SCRIPT_SIM_SET_ENVIRONMENT},
      {"current", r->current != NULL, s->action == SCRIPT_SIM_SET_ENVIRONMENT},
      {"ramp_time", r->ramp_time != NULL, s->action == SCRIPT_SIM_SET_ENVIRONMENT},
      {"fault", r->fault != NULL,
       s->action == SCRIPT_SIM_INJECT_FAULT || s->action == SCRIPT_SIM_CLEAR_FAULT},
  };
  for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
    if (keys[k].given && !keys[k].allowed) {
      char where[40];
      snprintf(where, sizeof where, "simulation.%s", keys[k].key);
      return refuse_step(l, i, where, "does not go with action %s", action);
    }
  }
  const char *needed = (size_t)s->action < sizeof uses / sizeof uses[0] ? uses[s->action] : NULL;
  bool missing = (s->action == SCRIPT_SIM_STEP && r->steps == NULL) ||
                 (s->action == SCRIPT_SIM_TIME_SCALE && r->scale == NULL) ||
                 (s->action == SCRIPT_SIM_LOAD_SCENARIO && r->scenario == NULL) ||
                 (s->action == SCRIPT_SIM_SET_ENVIRONMENT && r->wind == NULL &&
                  r->current == NULL) ||
                 ((s->action == SCRIPT_SIM_INJECT_FAULT || s->action == SCRIPT_SIM_CLEAR_FAULT) &&
                  r->fault == NULL);
  if (missing)
    return refuse_step(l, i, "simulation", "action %s needs %s", action,
                       needed != NULL ? needed : "more");
  s->steps = r->steps != NULL ? *r->steps : 0;
  s->time_scale = r->scale != NULL ? *r->scale : 0.0;
  if (!copy_into(r->scenario != NULL ? r->scenario : "", &s->scenario))
    return SHIPSIM_E_NOMEM;
  if (r->wind != NULL) {
    s->set_wind = true;
    s->wind_speed = r->wind->speed;
    s->wind_direction = r->wind->direction_deg * DEG;
  }
  if (r->current != NULL) {
    s->set_current = true;
    s->current_speed = r->current->speed;
    s->current_direction = r->current->direction_deg * DEG;
  }
  s->ramp_time = r->ramp_time != NULL ? *r->ramp_time : 0.0;
  if (r->fault != NULL) {
    s->fault_kind = (uint32_t)r->fault->kind;
    s->fault_target = r->fault->target;
    s->fault_value = r->fault->value != NULL ? *r->fault->value : 0.0;
  }
  return SHIPSIM_OK;
}

static int load_answer(loader *l, unsigned i, const raw_answer *r, bool refusal,
                       int command_step, script_answer *a)
{
  const char *key = refusal ? "expect_refusal" : "expect_event";
  if (command_step < 0)
    return refuse_step(l, i, key, "there is no command step (helm, thrusters, control, "
                       "simulation) above this one for it to answer");
  a->command_step = command_step;
  a->has_kind = refusal || r->kind != NULL;
  a->kind = refusal ? 1u : r->kind != NULL ? (uint32_t)*r->kind : 0u;
  if (!copy_into(r->code, &a->code) || !copy_into(r->field, &a->field))
    return SHIPSIM_E_NOMEM;
  double within = r->within != NULL ? *r->within : SCRIPT_DEFAULT_ANSWER_WITHIN_S;
  if (!is_time(within)) {
    char where[40];
    snprintf(where, sizeof where, "%s.within", key);
    return refuse_step(l, i, where, "expected seconds >= 0, got %g", within);
  }
  a->within_ns = seconds_ns(within);
  return SHIPSIM_OK;
}

static int load_step(loader *l, unsigned i, const raw_step *r, int last_command,
                     const script *s, script_step *step)
{
  struct {
    const char *key;
    bool given;
    script_step_kind kind;
  } actions[] = {
      {"helm", r->helm != NULL, SCRIPT_HELM},
      {"thrusters", r->thrusters != NULL, SCRIPT_THRUSTERS},
      {"control", r->control != NULL, SCRIPT_CONTROL},
      {"simulation", r->simulation != NULL, SCRIPT_SIMULATION},
      {"expect", r->expect != NULL, SCRIPT_EXPECT},
      {"expect_event", r->expect_event != NULL, SCRIPT_EXPECT_EVENT},
      {"expect_refusal", r->expect_refusal != NULL, SCRIPT_EXPECT_REFUSAL},
      {"silence", r->silence != NULL, SCRIPT_SILENCE},
      {"hold", r->hold != NULL, SCRIPT_HOLD},
  };
  const char *first = NULL;
  for (size_t k = 0; k < sizeof actions / sizeof actions[0]; k++) {
    if (!actions[k].given)
      continue;
    if (first != NULL)
      return refuse_step(l, i, actions[k].key, "a step does one thing: '%s' and '%s' both "
                         "given (write two steps)", first, actions[k].key);
    first = actions[k].key;
    step->kind = actions[k].kind;
  }
  if (first == NULL)
    return refuse_step(l, i, "", "a step needs one of helm, thrusters, control, simulation, "
                       "expect, expect_event, expect_refusal, silence, hold");
  snprintf(l->field, sizeof l->field, "steps[%u]", i);
  step->line = shipsim_config_yaml_line(l->yaml, l->field, SHIPSIM_CONFIG_YAML_KEY);
  if (!copy_into(r->name, &step->name) || !copy_into(r->vessel, &step->vessel) ||
      !copy_into(r->station, &step->station))
    return SHIPSIM_E_NOMEM;
  if ((r->station != NULL || r->impostor != NULL) && !SCRIPT_IS_COMMAND(step->kind))
    return refuse_step(l, i, r->station != NULL ? "station" : "impostor",
                       "goes with a command step (helm, thrusters, control, simulation)");
  if (r->station != NULL && r->station[0] == '\0')
    return refuse_step(l, i, "station", "expected a station id");
  step->impostor = r->impostor != NULL && *r->impostor;

  /* Timing: commands happen at an instant; expectations at one or over a window. */
  unsigned timings = (r->at != NULL ? 1u : 0u) + (r->within != NULL ? 1u : 0u) +
                     (r->during != NULL ? 1u : 0u);
  bool is_command = SCRIPT_IS_ACTION(step->kind);
  bool is_answer = step->kind == SCRIPT_EXPECT_EVENT || step->kind == SCRIPT_EXPECT_REFUSAL;
  if (timings > 1)
    return refuse_step(l, i, r->at != NULL ? "at" : "within",
                       "give one of at, within, during");
  if ((is_command || is_answer) && (r->within != NULL || r->during != NULL))
    return refuse_step(l, i, r->within != NULL ? "within" : "during",
                       "%s happens at an instant: give at: SECONDS%s", first,
                       is_answer ? " (or nothing: the time of the command it answers), and "
                                   "the answer's deadline as within: inside it"
                                 : "");
  if (timings == 0 && !is_answer)
    return refuse_step(l, i, "", "when? give at: SECONDS%s", is_command ? ""
                       : ", within: [FROM, TO] (holds at least once) or during: [FROM, TO] "
                         "(holds throughout)");
  if (r->at != NULL) {
    if (!is_time(*r->at))
      return refuse_step(l, i, "at", "expected seconds of simulation time >= 0, got %g", *r->at);
    step->timing = SCRIPT_AT;
    step->has_at = true;
    step->start_ns = step->end_ns = seconds_ns(*r->at);
  } else if (r->within != NULL || r->during != NULL) {
    const double *window = r->within != NULL ? r->within : r->during;
    const char *key = r->within != NULL ? "within" : "during";
    if (!is_time(window[0]) || !is_time(window[1]) || window[0] > window[1])
      return refuse_step(l, i, key, "expected [FROM, TO] in seconds with 0 <= FROM <= TO, "
                         "got [%g, %g]", window[0], window[1]);
    step->timing = r->within != NULL ? SCRIPT_WITHIN : SCRIPT_DURING;
    step->start_ns = seconds_ns(window[0]);
    step->end_ns = seconds_ns(window[1]);
  }

  switch (step->kind) {
  case SCRIPT_HELM:
    return load_helm(l, i, r->helm, &step->u.helm);
  case SCRIPT_THRUSTERS:
    return load_thrusters(r, &step->u.thrusters);
  case SCRIPT_CONTROL:
    return load_control(l, i, r->control, &step->u.control);
  case SCRIPT_SIMULATION:
    return load_simulation(l, i, r->simulation, &step->u.simulation);
  case SCRIPT_EXPECT:
    return load_expect(l, i, r->expect, &step->u.expect);
  case SCRIPT_SILENCE:
    for (unsigned k = 0; k < s->station_count; k++)
      if (strcmp(s->stations[k].id, r->silence) == 0)
        return copy_into(r->silence, &step->u.silence) ? SHIPSIM_OK : SHIPSIM_E_NOMEM;
    return refuse_step(l, i, "silence", "'%s' is not one of the script's stations (stations:)",
                       r->silence);
  case SCRIPT_HOLD:
    if (!(isfinite(*r->hold) && *r->hold > 0.0 && *r->hold <= SCRIPT_MAX_HOLD_S))
      return refuse_step(l, i, "hold", "expected wall-clock seconds in (0, %g], got %g",
                         SCRIPT_MAX_HOLD_S, *r->hold);
    step->u.hold_s = *r->hold;
    return SHIPSIM_OK;
  case SCRIPT_EXPECT_EVENT:
  case SCRIPT_EXPECT_REFUSAL: {
    bool refusal = step->kind == SCRIPT_EXPECT_REFUSAL;
    int result = load_answer(l, i, refusal ? r->expect_refusal : r->expect_event, refusal,
                             last_command, &step->u.answer);
    if (result != SHIPSIM_OK)
      return result;
    const script_step *command = &s->steps[last_command];
    if (!step->has_at) {
      step->start_ns = step->end_ns = command->start_ns;
    } else if (step->start_ns < command->start_ns) {
      return refuse_step(l, i, "at", "at %g s is before the command it answers (step %d, at "
                         "%g s)", (double)step->start_ns * 1e-9, last_command + 1,
                         (double)command->start_ns * 1e-9);
    }
    step->end_ns = command->start_ns + step->u.answer.within_ns;
    if (step->end_ns < step->start_ns)
      step->end_ns = step->start_ns;
    return SHIPSIM_OK;
  }
  }
  return SHIPSIM_OK;
}

/* A reset, or a scenario load: the session starts again at time 0. */
static bool is_reset(const script_step *step)
{
  return step->kind == SCRIPT_SIMULATION && (step->u.simulation.action == SCRIPT_SIM_RESET ||
                                             step->u.simulation.action == SCRIPT_SIM_LOAD_SCENARIO);
}

static int load_stations(loader *l, const raw_script *raw, script *s)
{
  s->take_control = raw->take_control == NULL || *raw->take_control;
  if (raw->station_count == 0)
    return SHIPSIM_OK;
  s->stations = calloc(raw->station_count, sizeof *s->stations);
  if (s->stations == NULL)
    return SHIPSIM_E_NOMEM;
  for (unsigned k = 0; k < raw->station_count; k++) {
    s->station_count = k + 1;
    const raw_station *r = &raw->stations[k];
    if (!copy_into(r->id, &s->stations[k].id) ||
        !copy_into(r->role != NULL ? r->role : "helm", &s->stations[k].role))
      return SHIPSIM_E_NOMEM;
    bool twice = false;
    for (unsigned j = 0; j < k; j++)
      twice = twice || strcmp(s->stations[j].id, r->id) == 0;
    if (r->id[0] == '\0' || twice) {
      snprintf(l->field, sizeof l->field, "stations[%u].id", k);
      shipsim_diagnostic_set(l->diag, l->field, "%s", twice ? "this station id is given twice"
                                                             : "expected a station id");
      shipsim_config_yaml_place(l->yaml, l->diag);
      return SHIPSIM_E_CONFIG;
    }
  }
  return SHIPSIM_OK;
}

static int build(loader *l, const raw_script *raw, script *s)
{
  if (!copy_into(raw->name, &s->name) || !copy_into(raw->scenario, &s->scenario) ||
      !copy_into(raw->vessel, &s->vessel))
    return SHIPSIM_E_NOMEM;
  s->timeout_s = raw->timeout != NULL ? *raw->timeout : SCRIPT_DEFAULT_TIMEOUT_S;
  if (!(isfinite(s->timeout_s) && s->timeout_s > 0.0)) {
    shipsim_diagnostic_set(l->diag, "timeout", "expected wall-clock seconds > 0, got %g",
                           s->timeout_s);
    shipsim_config_yaml_place(l->yaml, l->diag);
    return SHIPSIM_E_CONFIG;
  }
  int stations = load_stations(l, raw, s);
  if (stations != SHIPSIM_OK)
    return stations;
  s->steps = calloc(raw->step_count, sizeof *s->steps);
  if (s->steps == NULL)
    return SHIPSIM_E_NOMEM;
  int last_command = -1;
  unsigned segment = 0;
  for (unsigned i = 0; i < raw->step_count; i++) {
    s->step_count = i + 1;
    script_step *step = &s->steps[i];
    int result = load_step(l, i, &raw->steps[i], last_command, s, step);
    if (result != SHIPSIM_OK)
      return result;
    bool answer = step->kind == SCRIPT_EXPECT_EVENT || step->kind == SCRIPT_EXPECT_REFUSAL;
    step->segment = answer ? s->steps[step->u.answer.command_step].segment : segment;
    if (SCRIPT_IS_COMMAND(step->kind))
      last_command = (int)i;
    /* A load that the script expects to be refused (expect_refusal right below it)
     * starts nothing. */
    step->restarts = is_reset(step) &&
                     !(step->u.simulation.action == SCRIPT_SIM_LOAD_SCENARIO &&
                       i + 1 < raw->step_count && raw->steps[i + 1].expect_refusal != NULL);
    if (step->restarts)
      segment++;
  }
  /* A reset starts simulation time again: the steps of its segment must be over by then. */
  for (unsigned r = 0; r < s->step_count; r++) {
    const script_step *reset = &s->steps[r];
    if (!reset->restarts)
      continue;
    for (unsigned i = 0; i < s->step_count; i++) {
      const script_step *step = &s->steps[i];
      bool answers_it = (step->kind == SCRIPT_EXPECT_EVENT ||
                         step->kind == SCRIPT_EXPECT_REFUSAL) &&
                        step->u.answer.command_step == (int)r;
      if (i == r || answers_it || step->segment != reset->segment ||
          step->end_ns <= reset->start_ns)
        continue;
      return refuse_step(l, i, step->timing == SCRIPT_AT ? "at"
                               : step->timing == SCRIPT_WITHIN ? "within" : "during",
                         "runs until %g s, after the reset at line %u (%g s) that restarts "
                         "the clock; the steps above a reset must be over by then, those "
                         "below it are timed from the restart",
                         (double)step->end_ns * 1e-9, reset->line,
                         (double)reset->start_ns * 1e-9);
    }
  }
  return SHIPSIM_OK;
}

/*
 * The pitfall of YAML flow style: in `expect: {field: rudders[0].angle}` the '[' opens a
 * list. When a syntax error is on a line with '{' and an unquoted path with '[', say so.
 */
static void add_flow_hint(const char *line, size_t length, shipsim_diagnostic *diag)
{
  const char *brace = memchr(line, '{', length);
  bool path_with_index = false;
  for (size_t k = 1; k < length && brace != NULL; k++)
    if (line[k] == '[' && (isalnum((unsigned char)line[k - 1]) || line[k - 1] == '_'))
      path_with_index = true;
  if (!path_with_index)
    return;
  size_t used = strlen(diag->message);
  snprintf(diag->message + used, sizeof diag->message - used,
           "; inside {...} a field path with [ ] must be quoted: field: \"rudders[0].angle\"");
}

int script_load(const char *path, script **out, shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  shipsim_config_yaml *yaml = NULL;
  script *s = NULL;
  int result;

  if (diag == NULL)
    diag = &scratch;
  shipsim_diagnostic_clear(diag);
  result = shipsim_config_yaml_load(path, &script_schema, add_flow_hint, &yaml, diag);
  if (result != SHIPSIM_OK)
    return result;

  s = calloc(1, sizeof *s);
  if (s == NULL || !copy_into(path, &s->path)) {
    result = SHIPSIM_E_NOMEM;
  } else {
    loader l = {.yaml = yaml, .diag = diag};
    result = build(&l, shipsim_config_yaml_data(yaml), s);
  }
  if (result == SHIPSIM_E_NOMEM) {
    shipsim_diagnostic_clear(diag);
    snprintf(diag->file, sizeof diag->file, "%s", path);
    shipsim_diagnostic_set(diag, NULL, "out of memory loading the script");
  }
  if (result == SHIPSIM_OK) {
    *out = s;
    s = NULL;
  }
  script_free(&s);
  shipsim_config_yaml_free(&yaml);
  return result;
}

static void free_step(script_step *step)
{
  free(step->name);
  free(step->vessel);
  free(step->station);
  switch (step->kind) {
  case SCRIPT_SILENCE:
    free(step->u.silence);
    break;
  case SCRIPT_HOLD:
    break;
  case SCRIPT_CONTROL:
    free(step->u.control.group);
    free(step->u.control.target_station);
    break;
  case SCRIPT_SIMULATION:
    free(step->u.simulation.scenario);
    break;
  case SCRIPT_EXPECT: {
    script_expect *e = &step->u.expect;
    free(e->topic);
    free(e->field);
    for (unsigned k = 0; k < e->text_count && e->texts != NULL; k++)
      free(e->texts[k]);
    free(e->texts);
    for (unsigned k = 0; k < e->where_count; k++) {
      free(e->where[k].field);
      free(e->where[k].value);
    }
    free(e->where);
    break;
  }
  case SCRIPT_EXPECT_EVENT:
  case SCRIPT_EXPECT_REFUSAL:
    free(step->u.answer.code);
    free(step->u.answer.field);
    break;
  case SCRIPT_HELM:
  case SCRIPT_THRUSTERS:
    break;
  }
}

void script_free(script **s)
{
  if (s == NULL || *s == NULL)
    return;
  script *p = *s;
  for (unsigned i = 0; i < p->step_count && p->steps != NULL; i++)
    free_step(&p->steps[i]);
  free(p->steps);
  for (unsigned k = 0; k < p->station_count; k++) {
    free(p->stations[k].id);
    free(p->stations[k].role);
  }
  free(p->stations);
  free(p->path);
  free(p->name);
  free(p->scenario);
  free(p->vessel);
  free(p);
  *s = NULL;
}

int64_t script_end_ns(const script *s)
{
  int64_t end = 0;
  for (unsigned i = 0; i < s->step_count; i++)
    if (s->steps[i].end_ns > end)
      end = s->steps[i].end_ns;
  return end;
}

const char *script_step_kind_name(script_step_kind kind)
{
  switch (kind) {
  case SCRIPT_HELM: return "helm";
  case SCRIPT_THRUSTERS: return "thrusters";
  case SCRIPT_CONTROL: return "control";
  case SCRIPT_SIMULATION: return "simulation";
  case SCRIPT_EXPECT: return "expect";
  case SCRIPT_EXPECT_EVENT: return "expect_event";
  case SCRIPT_EXPECT_REFUSAL: return "expect_refusal";
  case SCRIPT_SILENCE: return "silence";
  case SCRIPT_HOLD: return "hold";
  }
  return "?";
}
