/*
 * config_scenario.c — a scenario file (config/scenarios/NAME.yaml) -> shipsim_scenario,
 * with every vessel it names loaded (config_vessel.c) and the whole checked by
 * shipsim_scenario_check().
 *
 * Keys are the member names of shipsim/scenario.h. Every key not in this table is
 * required (name, vessels, vessels[i].id, vessels[i].vessel, timeline[i].at,
 * timeline[i].action, and both members of origin when origin is given).
 *
 *   key                                  default when left out
 *   -----------------------------------  ------------------------------------------------
 *   description                          none (NULL)
 *   seed                                 1
 *   own_vessel                           the id of the first vessel
 *   origin                               latitude_deg 0, longitude_deg 0
 *   rates.tick_hz                        50 Hz
 *   rates.status_hz                      1 Hz
 *   environment.*                        0 (calm, steady wind, no current, deep water)
 *   environment.gust_spectrum            none
 *   environment.gust_components          0 (= 100), gust_seed 0 (= from seed)
 *   environment.current_*_variation      0 (a steady current); current_variation_time 0
 *                                        (= 1800 s)
 *   environment.sea                      none (calm sea)
 *   environment.sea[i].tp                0 (only pm accepts it: a fully developed sea)
 *   environment.sea[i].gamma             0 (= 3.3; jonswap only)
 *   environment.sea[i].direction_deg     0 (from north)
 *   environment.sea[i].spreading_s       0 (long-crested)
 *   environment.sea[i].components        0 (= 200; 1 for regular)
 *   environment.sea[i].seed              0 (= from the scenario seed and i)
 *   vessels[i].initial.*                 0 (at the origin, heading north, stopped,
 *                                        telegraph stop, rudder amidships)
 *   timeline                             none (NULL, timeline_count 0)
 *   timeline[i].text, .vessel            none (NULL; vessel NULL = the own vessel)
 *   timeline[i].rudder_deg               not set: set_rudder = false
 *   timeline[i].telegraph_step           not set: set_telegraph = false
 *   timeline[i].set_rudder, .set_telegraph
 *                                        implied by rudder_deg / telegraph_step; may be
 *                                        written, but must then agree with them
 *   timeline[i].environment              none (NULL)
 *   timeline[i].environment.*            the value in force before the event: the
 *                                        scenario's environment as changed by the
 *                                        environment events before it in the file
 *   timeline[i].ramp_time                0 s
 *
 * timeline[i].action is one of: notice, helm, environment.
 * environment.sea[i].spectrum is one of: regular, pm, ittc, jonswap, torsethaugen;
 * environment.gust_spectrum one of: none, norsok, harris, davenport. In a timeline
 * environment, `sea:` (a list, [] for calm) replaces the whole sea of the event before.
 * vessels[i].vessel names a file: see config_file.c for where it is looked for.
 */
#include "config_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define DEFAULT_SEED 1u
#define DEFAULT_TICK_HZ 50.0
#define DEFAULT_STATUS_HZ 1.0

/* ---- what the file holds (NULL pointer = left out) ----------------------------------- */

typedef struct raw_rates {
  double *tick_hz;
  double *status_hz;
} raw_rates;

/* The scenario's environment: the scalars in place, the sea list as written. */
typedef struct raw_environment {
  shipsim_environment_config value;
  shipsim_sea_system_config *sea;
  unsigned sea_count;
} raw_environment;

typedef struct raw_environment_change {
  double *wind_speed;
  double *wind_direction_deg;
  shipsim_gust_spectrum *gust_spectrum;
  unsigned *gust_components;
  uint64_t *gust_seed;
  double *current_speed;
  double *current_direction_deg;
  double *current_speed_variation;
  double *current_direction_variation_deg;
  double *current_variation_time;
  double *water_depth;
  shipsim_sea_system_config *sea;   /* see build_event for how `sea: []` is told apart */
  unsigned sea_count;
} raw_environment_change;

typedef struct raw_event {
  shipsim_timeline_event value;   /* at, action, text, vessel, ramp_time */
  double *rudder_deg;
  int *telegraph_step;
  bool *set_rudder;
  bool *set_telegraph;
  raw_environment_change *environment;
} raw_event;

typedef struct raw_scenario {
  shipsim_scenario value;   /* name, description, own_vessel, origin, vessels */
  uint64_t *seed;
  raw_rates rates;
  raw_environment environment;
  raw_event *timeline;
  unsigned timeline_count;
} raw_scenario;

/* ---- schema ------------------------------------------------------------------------- */

#define REQUIRED CYAML_FLAG_DEFAULT
#define OPTIONAL CYAML_FLAG_OPTIONAL

static const cyaml_strval_t spectra[] = {
  { "regular", SHIPSIM_SPECTRUM_REGULAR },
  { "pm", SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ },
  { "ittc", SHIPSIM_SPECTRUM_ITTC },
  { "jonswap", SHIPSIM_SPECTRUM_JONSWAP },
  { "torsethaugen", SHIPSIM_SPECTRUM_TORSETHAUGEN },
};

static const cyaml_strval_t gust_spectra[] = {
  { "none", SHIPSIM_GUST_NONE },
  { "norsok", SHIPSIM_GUST_NORSOK },
  { "harris", SHIPSIM_GUST_HARRIS },
  { "davenport", SHIPSIM_GUST_DAVENPORT },
};

static const cyaml_schema_field_t sea_fields[] = {
  CYAML_FIELD_ENUM("spectrum", CYAML_FLAG_STRICT, shipsim_sea_system_config, spectrum, spectra,
                   CYAML_ARRAY_LEN(spectra)),
  CYAML_FIELD_FLOAT("hs", REQUIRED, shipsim_sea_system_config, hs),
  CYAML_FIELD_FLOAT("tp", OPTIONAL, shipsim_sea_system_config, tp),
  CYAML_FIELD_FLOAT("gamma", OPTIONAL, shipsim_sea_system_config, gamma),
  CYAML_FIELD_FLOAT("direction_deg", OPTIONAL, shipsim_sea_system_config, direction_deg),
  CYAML_FIELD_FLOAT("spreading_s", OPTIONAL, shipsim_sea_system_config, spreading_s),
  CYAML_FIELD_UINT("components", OPTIONAL, shipsim_sea_system_config, components),
  CYAML_FIELD_UINT("seed", OPTIONAL, shipsim_sea_system_config, seed),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t sea_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, shipsim_sea_system_config, sea_fields),
};

static const cyaml_schema_field_t environment_fields[] = {
  CYAML_FIELD_FLOAT("wind_speed", OPTIONAL, raw_environment, value.wind_speed),
  CYAML_FIELD_FLOAT("wind_direction_deg", OPTIONAL, raw_environment, value.wind_direction_deg),
  CYAML_FIELD_ENUM("gust_spectrum", CYAML_FLAG_STRICT | OPTIONAL, raw_environment,
                   value.gust_spectrum, gust_spectra, CYAML_ARRAY_LEN(gust_spectra)),
  CYAML_FIELD_UINT("gust_components", OPTIONAL, raw_environment, value.gust_components),
  CYAML_FIELD_UINT("gust_seed", OPTIONAL, raw_environment, value.gust_seed),
  CYAML_FIELD_FLOAT("current_speed", OPTIONAL, raw_environment, value.current_speed),
  CYAML_FIELD_FLOAT("current_direction_deg", OPTIONAL, raw_environment,
                    value.current_direction_deg),
  CYAML_FIELD_FLOAT("current_speed_variation", OPTIONAL, raw_environment,
                    value.current_speed_variation),
  CYAML_FIELD_FLOAT("current_direction_variation_deg", OPTIONAL, raw_environment,
                    value.current_direction_variation_deg),
  CYAML_FIELD_FLOAT("current_variation_time", OPTIONAL, raw_environment,
                    value.current_variation_time),
  CYAML_FIELD_FLOAT("water_depth", OPTIONAL, raw_environment, value.water_depth),
  /* No schema limit on the count: shipsim_environment_config_check says it better. */
  CYAML_FIELD_SEQUENCE_COUNT("sea", CYAML_FLAG_POINTER | OPTIONAL, raw_environment, sea,
                             sea_count, &sea_schema, 0, CYAML_UNLIMITED),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t environment_change_fields[] = {
  CYAML_FIELD_FLOAT_PTR("wind_speed", OPTIONAL, raw_environment_change, wind_speed),
  CYAML_FIELD_FLOAT_PTR("wind_direction_deg", OPTIONAL, raw_environment_change,
                        wind_direction_deg),
  CYAML_FIELD_ENUM_PTR("gust_spectrum", CYAML_FLAG_STRICT | OPTIONAL, raw_environment_change,
                       gust_spectrum, gust_spectra, CYAML_ARRAY_LEN(gust_spectra)),
  CYAML_FIELD_UINT_PTR("gust_components", OPTIONAL, raw_environment_change, gust_components),
  CYAML_FIELD_UINT_PTR("gust_seed", OPTIONAL, raw_environment_change, gust_seed),
  CYAML_FIELD_FLOAT_PTR("current_speed", OPTIONAL, raw_environment_change, current_speed),
  CYAML_FIELD_FLOAT_PTR("current_direction_deg", OPTIONAL, raw_environment_change,
                        current_direction_deg),
  CYAML_FIELD_FLOAT_PTR("current_speed_variation", OPTIONAL, raw_environment_change,
                        current_speed_variation),
  CYAML_FIELD_FLOAT_PTR("current_direction_variation_deg", OPTIONAL, raw_environment_change,
                        current_direction_variation_deg),
  CYAML_FIELD_FLOAT_PTR("current_variation_time", OPTIONAL, raw_environment_change,
                        current_variation_time),
  CYAML_FIELD_FLOAT_PTR("water_depth", OPTIONAL, raw_environment_change, water_depth),
  CYAML_FIELD_SEQUENCE_COUNT("sea", CYAML_FLAG_POINTER | OPTIONAL, raw_environment_change, sea,
                             sea_count, &sea_schema, 0, CYAML_UNLIMITED),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t origin_fields[] = {
  CYAML_FIELD_FLOAT("latitude_deg", REQUIRED, shipsim_origin, latitude_deg),
  CYAML_FIELD_FLOAT("longitude_deg", REQUIRED, shipsim_origin, longitude_deg),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t rates_fields[] = {
  CYAML_FIELD_FLOAT_PTR("tick_hz", OPTIONAL, raw_rates, tick_hz),
  CYAML_FIELD_FLOAT_PTR("status_hz", OPTIONAL, raw_rates, status_hz),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t initial_fields[] = {
  CYAML_FIELD_FLOAT("north", OPTIONAL, shipsim_initial_state, north),
  CYAML_FIELD_FLOAT("east", OPTIONAL, shipsim_initial_state, east),
  CYAML_FIELD_FLOAT("heading_deg", OPTIONAL, shipsim_initial_state, heading_deg),
  CYAML_FIELD_FLOAT("speed", OPTIONAL, shipsim_initial_state, speed),
  CYAML_FIELD_INT("telegraph_step", OPTIONAL, shipsim_initial_state, telegraph_step),
  CYAML_FIELD_FLOAT("rudder_deg", OPTIONAL, shipsim_initial_state, rudder_deg),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t vessel_fields[] = {
  CYAML_FIELD_STRING_PTR("id", REQUIRED, shipsim_scenario_vessel, id, 0, CYAML_UNLIMITED),
  CYAML_FIELD_STRING_PTR("vessel", REQUIRED, shipsim_scenario_vessel, vessel, 0,
                         CYAML_UNLIMITED),
  CYAML_FIELD_MAPPING("initial", OPTIONAL, shipsim_scenario_vessel, initial, initial_fields),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t vessel_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, shipsim_scenario_vessel, vessel_fields),
};

static const cyaml_strval_t timeline_actions[] = {
  { "notice", SHIPSIM_TIMELINE_NOTICE },
  { "helm", SHIPSIM_TIMELINE_HELM },
  { "environment", SHIPSIM_TIMELINE_ENVIRONMENT },
};

static const cyaml_schema_field_t event_fields[] = {
  CYAML_FIELD_FLOAT("at", REQUIRED, raw_event, value.at),
  CYAML_FIELD_ENUM("action", CYAML_FLAG_STRICT, raw_event, value.action, timeline_actions,
                   CYAML_ARRAY_LEN(timeline_actions)),
  CYAML_FIELD_STRING_PTR("text", OPTIONAL, raw_event, value.text, 0, CYAML_UNLIMITED),
  CYAML_FIELD_STRING_PTR("vessel", OPTIONAL, raw_event, value.vessel, 0, CYAML_UNLIMITED),
  CYAML_FIELD_FLOAT_PTR("rudder_deg", OPTIONAL, raw_event, rudder_deg),
  CYAML_FIELD_INT_PTR("telegraph_step", OPTIONAL, raw_event, telegraph_step),
  CYAML_FIELD_BOOL_PTR("set_rudder", OPTIONAL, raw_event, set_rudder),
  CYAML_FIELD_BOOL_PTR("set_telegraph", OPTIONAL, raw_event, set_telegraph),
  CYAML_FIELD_MAPPING_PTR("environment", OPTIONAL, raw_event, environment,
                          environment_change_fields),
  CYAML_FIELD_FLOAT("ramp_time", OPTIONAL, raw_event, value.ramp_time),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t event_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_event, event_fields),
};

static const cyaml_schema_field_t scenario_fields[] = {
  CYAML_FIELD_STRING_PTR("name", REQUIRED, raw_scenario, value.name, 0, CYAML_UNLIMITED),
  CYAML_FIELD_STRING_PTR("description", OPTIONAL, raw_scenario, value.description, 0,
                         CYAML_UNLIMITED),
  CYAML_FIELD_UINT_PTR("seed", OPTIONAL, raw_scenario, seed),
  CYAML_FIELD_STRING_PTR("own_vessel", OPTIONAL, raw_scenario, value.own_vessel, 0,
                         CYAML_UNLIMITED),
  CYAML_FIELD_MAPPING("origin", OPTIONAL, raw_scenario, value.origin, origin_fields),
  CYAML_FIELD_MAPPING("rates", OPTIONAL, raw_scenario, rates, rates_fields),
  CYAML_FIELD_MAPPING("environment", OPTIONAL, raw_scenario, environment, environment_fields),
  /* No schema limits on the counts: shipsim_scenario_check says it better. */
  CYAML_FIELD_SEQUENCE_COUNT("vessels", CYAML_FLAG_POINTER, raw_scenario, value.vessels,
                             value.vessel_count, &vessel_schema, 0, CYAML_UNLIMITED),
  CYAML_FIELD_SEQUENCE_COUNT("timeline", CYAML_FLAG_POINTER | OPTIONAL, raw_scenario,
                             timeline, timeline_count, &event_schema, 0, CYAML_UNLIMITED),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t scenario_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, raw_scenario, scenario_fields),
};

/* ---- raw -> public, with the defaults ------------------------------------------------ */

static double or_default(const double *given, double fallback)
{
  return given != NULL ? *given : fallback;
}

/* A flag that the file may write, but that must agree with the value it stands for. */
static int check_implied_flag(const bool *flag, bool present, unsigned index,
                              const char *flag_name, const char *value_name,
                              shipsim_diagnostic *diag)
{
  char field[sizeof diag->field];
  if (flag == NULL || *flag == present)
    return SHIPSIM_OK;
  snprintf(field, sizeof field, "timeline[%u].%s", index, flag_name);
  if (*flag)
    return shipsim_config_refuse(diag, field, "%s: true but %s is not given; write %s "
                                 "(%s can be left out)", flag_name, value_name, value_name,
                                 flag_name);
  return shipsim_config_refuse(diag, field, "%s: false contradicts the %s given; leave out "
                               "one of them", flag_name, value_name);
}

/* Copy a written sea list into the environment (at most SHIPSIM_MAX_SEA_SYSTEMS entries;
 * sea_count keeps the number written, so that the check can refuse a longer list). */
static void copy_sea(const shipsim_sea_system_config *sea, unsigned count,
                     shipsim_environment_config *environment)
{
  environment->sea_count = count;
  for (unsigned i = 0; i < count && i < SHIPSIM_MAX_SEA_SYSTEMS; i++)
    environment->sea[i] = sea[i];
}

static int build_event(const shipsim_config_yaml *yaml, const raw_event *raw, unsigned index,
                       shipsim_environment_config *in_force, shipsim_timeline_event *event,
                       shipsim_diagnostic *diag)
{
  *event = raw->value;
  event->text = NULL;
  event->vessel = NULL;
  event->environment = NULL;
  event->set_rudder = raw->rudder_deg != NULL;
  event->rudder_deg = or_default(raw->rudder_deg, 0.0);
  event->set_telegraph = raw->telegraph_step != NULL;
  event->telegraph_step = raw->telegraph_step != NULL ? *raw->telegraph_step : 0;
  if (shipsim_config_copy_text(raw->value.text, &event->text) != SHIPSIM_OK ||
      shipsim_config_copy_text(raw->value.vessel, &event->vessel) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;

  int result = check_implied_flag(raw->set_rudder, event->set_rudder, index, "set_rudder",
                                  "rudder_deg", diag);
  if (result == SHIPSIM_OK)
    result = check_implied_flag(raw->set_telegraph, event->set_telegraph, index,
                                "set_telegraph", "telegraph_step", diag);
  if (result != SHIPSIM_OK || raw->environment == NULL)
    return result;

  const raw_environment_change *change = raw->environment;
  event->environment = malloc(sizeof *event->environment);
  if (event->environment == NULL)
    return SHIPSIM_E_NOMEM;
  in_force->wind_speed = or_default(change->wind_speed, in_force->wind_speed);
  in_force->wind_direction_deg =
      or_default(change->wind_direction_deg, in_force->wind_direction_deg);
  if (change->gust_spectrum != NULL)
    in_force->gust_spectrum = *change->gust_spectrum;
  if (change->gust_components != NULL)
    in_force->gust_components = *change->gust_components;
  if (change->gust_seed != NULL)
    in_force->gust_seed = *change->gust_seed;
  in_force->current_speed = or_default(change->current_speed, in_force->current_speed);
  in_force->current_direction_deg =
      or_default(change->current_direction_deg, in_force->current_direction_deg);
  in_force->current_speed_variation =
      or_default(change->current_speed_variation, in_force->current_speed_variation);
  in_force->current_direction_variation_deg = or_default(
      change->current_direction_variation_deg, in_force->current_direction_variation_deg);
  in_force->current_variation_time =
      or_default(change->current_variation_time, in_force->current_variation_time);
  in_force->water_depth = or_default(change->water_depth, in_force->water_depth);
  /* `sea:` written (even as an empty list: a calm sea) replaces the whole list. libcyaml
   * gives no entries for both `sea: []` and a missing key, so the node tree decides. */
  char path[64];
  snprintf(path, sizeof path, "timeline[%u].environment.sea", index);
  if (shipsim_config_yaml_find(yaml, path).kind == SHIPSIM_CONFIG_YAML_LIST)
    copy_sea(change->sea, change->sea_count, in_force);
  *event->environment = *in_force;
  return SHIPSIM_OK;
}

/* Fill *scenario (zeroed) from raw. On error *scenario may hold part of it: free it. */
static int build_scenario(const shipsim_config_yaml *yaml, const raw_scenario *raw,
                          const char *path, shipsim_scenario *scenario,
                          shipsim_diagnostic *diag)
{
  const shipsim_scenario *given = &raw->value;
  if (shipsim_config_copy_text(given->name, &scenario->name) != SHIPSIM_OK ||
      shipsim_config_copy_text(given->description, &scenario->description) != SHIPSIM_OK ||
      shipsim_config_copy_text(path, &scenario->path) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;
  scenario->seed = raw->seed != NULL ? *raw->seed : DEFAULT_SEED;
  scenario->origin = given->origin;
  scenario->rates.tick_hz = or_default(raw->rates.tick_hz, DEFAULT_TICK_HZ);
  scenario->rates.status_hz = or_default(raw->rates.status_hz, DEFAULT_STATUS_HZ);
  scenario->environment = raw->environment.value;
  copy_sea(raw->environment.sea, raw->environment.sea_count, &scenario->environment);

  if (given->vessel_count > 0) {
    scenario->vessels = calloc(given->vessel_count, sizeof *scenario->vessels);
    if (scenario->vessels == NULL)
      return SHIPSIM_E_NOMEM;
    for (unsigned i = 0; i < given->vessel_count; i++) {
      shipsim_scenario_vessel *vessel = &scenario->vessels[i];
      scenario->vessel_count = i + 1;
      vessel->initial = given->vessels[i].initial;
      if (shipsim_config_copy_text(given->vessels[i].id, &vessel->id) != SHIPSIM_OK ||
          shipsim_config_copy_text(given->vessels[i].vessel, &vessel->vessel) != SHIPSIM_OK)
        return SHIPSIM_E_NOMEM;
    }
  }
  const char *own = given->own_vessel != NULL ? given->own_vessel
                    : scenario->vessel_count > 0 ? scenario->vessels[0].id
                                                 : NULL;
  if (shipsim_config_copy_text(own, &scenario->own_vessel) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;

  if (raw->timeline_count > 0) {
    shipsim_environment_config in_force = scenario->environment;
    scenario->timeline = calloc(raw->timeline_count, sizeof *scenario->timeline);
    if (scenario->timeline == NULL)
      return SHIPSIM_E_NOMEM;
    for (unsigned i = 0; i < raw->timeline_count; i++) {
      scenario->timeline_count = i + 1;
      int result = build_event(yaml, &raw->timeline[i], i, &in_force, &scenario->timeline[i],
                               diag);
      if (result != SHIPSIM_OK)
        return result;
    }
  }
  return SHIPSIM_OK;
}

/* ---- the vessels it names ------------------------------------------------------------ */

static int load_vessels(const shipsim_config_yaml *yaml, const char *path,
                        shipsim_scenario *scenario, shipsim_diagnostic *diag)
{
  for (unsigned i = 0; i < scenario->vessel_count; i++) {
    shipsim_scenario_vessel *vessel = &scenario->vessels[i];
    char field[sizeof diag->field];
    char vessel_path[4096];
    struct stat info;
    snprintf(field, sizeof field, "vessels[%u].vessel", i);
    unsigned line = shipsim_config_yaml_line(yaml, field, SHIPSIM_CONFIG_YAML_VALUE);

    if (vessel->vessel == NULL || vessel->vessel[0] == '\0')
      continue; /* shipsim_scenario_check refuses it */
    if (shipsim__config_vessel_path(path, vessel->vessel, vessel_path, sizeof vessel_path) !=
        SHIPSIM_OK) {
      shipsim_diagnostic_clear(diag);
      diag->line = line;
      shipsim_config_yaml_place(yaml, diag);
      return shipsim_config_refuse(diag, field, "the path of vessel '%s' is too long",
                                   vessel->vessel);
    }
    if (stat(vessel_path, &info) != 0) {
      shipsim_diagnostic_clear(diag);
      diag->line = line;
      shipsim_config_yaml_place(yaml, diag);
      const char *vessel_dir = getenv("SHIPSIM_VESSEL_DIR");
      bool from_env = vessel_dir != NULL && vessel_dir[0] != '\0' &&
                      strchr(vessel->vessel, '/') == NULL &&
                      strstr(vessel->vessel, ".yaml") == NULL;
      return shipsim_config_refuse(diag, field, "vessel file '%s' does not exist (vessel "
                                   "'%s' of vessel id '%s'%s)", vessel_path, vessel->vessel,
                                   vessel->id != NULL ? vessel->id : "",
                                   from_env ? "; SHIPSIM_VESSEL_DIR is set" : "");
    }
    int result = shipsim_config_load_vessel(vessel_path, &vessel->config, diag);
    if (result != SHIPSIM_OK) {
      /* The vessel's own file, line and field stay; say which scenario line named it. */
      char reference[sizeof diag->message];
      snprintf(reference, sizeof reference, " (vessel '%s' named by %s:%u, field '%s')",
               vessel->vessel, path, line, field);
      size_t used = strlen(diag->message);
      size_t room = sizeof diag->message - used;
      if (strlen(reference) < room)
        memcpy(diag->message + used, reference, strlen(reference) + 1);
      return result;
    }
  }
  return SHIPSIM_OK;
}

void shipsim_config_free_scenario(shipsim_scenario **scenario)
{
  if (scenario == NULL || *scenario == NULL)
    return;
  shipsim_scenario *s = *scenario;
  for (unsigned i = 0; s->vessels != NULL && i < s->vessel_count; i++) {
    free(s->vessels[i].id);
    free(s->vessels[i].vessel);
    shipsim_config_free_vessel(&s->vessels[i].config);
  }
  free(s->vessels);
  for (unsigned i = 0; s->timeline != NULL && i < s->timeline_count; i++) {
    free(s->timeline[i].text);
    free(s->timeline[i].vessel);
    free(s->timeline[i].environment);
  }
  free(s->timeline);
  free(s->own_vessel);
  free(s->path);
  free(s->description);
  free(s->name);
  free(s);
  *scenario = NULL;
}

int shipsim_config_load_scenario(const char *path, shipsim_scenario **out,
                                 shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  shipsim_config_yaml *yaml = NULL;
  shipsim_scenario *scenario = NULL;
  int result;

  if (diag == NULL)
    diag = &scratch;
  shipsim_diagnostic_clear(diag);
  if (path == NULL || out == NULL) {
    shipsim_diagnostic_set(diag, NULL, "no scenario file given");
    return SHIPSIM_E_INVALID;
  }
  result = shipsim_config_yaml_load(path, &scenario_schema, NULL, &yaml, diag);
  if (result != SHIPSIM_OK)
    return result;

  scenario = calloc(1, sizeof *scenario);
  result = scenario != NULL
               ? build_scenario(yaml, shipsim_config_yaml_data(yaml), path, scenario, diag)
               : SHIPSIM_E_NOMEM;
  if (result == SHIPSIM_E_CONFIG) {
    shipsim_config_yaml_place(yaml, diag);
    goto free_scenario;
  }
  if (result == SHIPSIM_OK) {
    /* Vessel diagnostics are placed in the vessel's file by the vessel loader. */
    result = load_vessels(yaml, path, scenario, diag);
    if (result == SHIPSIM_OK) {
      shipsim_diagnostic_clear(diag);
      result = shipsim_scenario_check(scenario, diag);
      if (result == SHIPSIM_E_CONFIG)
        shipsim_config_yaml_place(yaml, diag);
    }
  }
  if (result == SHIPSIM_E_NOMEM) {
    snprintf(diag->file, sizeof diag->file, "%s", path);
    shipsim_diagnostic_set(diag, NULL, "out of memory loading the scenario");
  }
  if (result != SHIPSIM_OK)
    goto free_scenario;
  shipsim_diagnostic_clear(diag);
  *out = scenario;
  scenario = NULL;

free_scenario:
  shipsim_config_free_scenario(&scenario);
  shipsim_config_yaml_free(&yaml);
  return result;
}
