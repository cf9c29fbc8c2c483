/*
 * scenario_check.c — is a scenario consistent? (shipsim_scenario_check)
 *
 * Pure C on the plain structs of shipsim/scenario.h: no YAML, no I/O. Run after the
 * vessels are loaded: the limits of a vessel (rudder angle, telegraph steps, draught)
 * are checked only where scenario->vessels[i].config is set. The first problem found is
 * reported; checks run in this order:
 *
 *   name          present
 *   rates         1 <= tick_hz <= 1000; 0 < status_hz <= tick_hz
 *   origin        -90 <= latitude_deg <= 90, -180 <= longitude_deg <= 180
 *   environment   shipsim_environment_config_check() (environment_check.c: wind, gusts,
 *                 current and its variation, depth, sea systems with their breaking
 *                 limits); water_depth deeper than every draught
 *   vessels       1 to SHIPSIM_SCENARIO_MAX_VESSELS (16); id present and unique; vessel
 *                 (file name) present; initial state finite, -20 <= speed <= 30 m/s,
 *                 rudder_deg within the rudder limit, telegraph_step 0 or a step of the
 *                 vessel's telegraph
 *   own_vessel    one of the ids
 *   timeline      at >= 0 s and non-decreasing; notice: text present; helm: rudder_deg
 *                 and/or telegraph_step, vessel NULL (own) or a known id, within that
 *                 vessel's limits; environment: an environment block (checked as above),
 *                 ramp_time >= 0 s. Members that belong to another action are refused.
 *
 * A telegraph step "exists" for a vessel when every propulsor that has a telegraph has
 * that step (the telegraph orders all engines at once); step 0 (stop) always exists.
 */
#include "shipsim/scenario.h"

#include "shipsim/environment.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check_common.h"

#define SHIPSIM_SCENARIO_MAX_VESSELS 16
#define MIN_TICK_HZ 1.0
#define MAX_TICK_HZ 1000.0
#define MIN_INITIAL_SPEED (-20.0)
#define MAX_INITIAL_SPEED 30.0

/* The helpers of check_common.h: a scenario's refusals are configuration errors. */
#define refuse(...) shipsim__refuse(SHIPSIM_E_CONFIG, __VA_ARGS__)
#define check_finite(...) shipsim__check_finite(SHIPSIM_E_CONFIG, __VA_ARGS__)
#define check_between(...) shipsim__check_between(SHIPSIM_E_CONFIG, __VA_ARGS__)

/* ---- vessels and their limits ------------------------------------------------------- */

static const shipsim_scenario_vessel *find_vessel(const shipsim_scenario *scenario,
                                                  const char *id)
{
  for (unsigned i = 0; id != NULL && i < scenario->vessel_count; i++)
    if (scenario->vessels[i].id != NULL && strcmp(scenario->vessels[i].id, id) == 0)
      return &scenario->vessels[i];
  return NULL;
}

static void vessel_ids(const shipsim_scenario *scenario, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  for (unsigned i = 0; i < scenario->vessel_count && used < size; i++)
    used = shipsim__append(buffer, size, used, "%s%s", i > 0 ? ", " : "",
                           scenario->vessels[i].id != NULL ? scenario->vessels[i].id : "?");
}

static int check_rudder_order(const shipsim_scenario_vessel *vessel, double rudder_deg,
                              const char *base, const char *member, shipsim_diagnostic *diag)
{
  const shipsim_vessel_config *config = vessel->config;
  if (check_finite(rudder_deg, base, member, diag) != SHIPSIM_OK)
    return SHIPSIM_E_CONFIG;
  if (config == NULL || config->rudders == NULL)
    return config == NULL || rudder_deg == 0.0
               ? SHIPSIM_OK
               : refuse(diag, base, member, "vessel '%s' has no rudder", vessel->id);
  double limit = config->rudders[0].max_angle_deg;
  for (unsigned i = 1; i < config->rudder_count; i++)
    limit = fmin(limit, config->rudders[i].max_angle_deg);
  if (fabs(rudder_deg) > limit)
    return refuse(diag, base, member, "rudder %g deg is beyond the rudder limit of vessel "
                  "'%s' (+-%g deg)", rudder_deg, vessel->id, limit);
  return SHIPSIM_OK;
}

static bool has_step(const shipsim_propulsor_config *propulsor, int step)
{
  for (unsigned j = 0; j < propulsor->telegraph_count; j++)
    if (propulsor->telegraph[j].step == step)
      return true;
  return false;
}

static void list_steps(const shipsim_propulsor_config *propulsor, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  for (unsigned j = 0; j < propulsor->telegraph_count && used < size; j++)
    used = shipsim__append(buffer, size, used, "%s%d", j > 0 ? ", " : "",
                           propulsor->telegraph[j].step);
}

static int check_step_order(const shipsim_scenario_vessel *vessel, int step, const char *base,
                            const char *member, shipsim_diagnostic *diag)
{
  const shipsim_vessel_config *config = vessel->config;
  if (config == NULL || step == 0)
    return SHIPSIM_OK;
  bool any_telegraph = false;
  for (unsigned i = 0; config->propulsors != NULL && i < config->propulsor_count; i++) {
    const shipsim_propulsor_config *propulsor = &config->propulsors[i];
    if (propulsor->telegraph_count == 0 || propulsor->telegraph == NULL)
      continue;
    any_telegraph = true;
    if (!has_step(propulsor, step)) {
      char steps[128];
      list_steps(propulsor, steps, sizeof steps);
      return refuse(diag, base, member, "telegraph step %d is not in the telegraph of vessel "
                    "'%s' (propulsor '%s' has steps %s)", step, vessel->id,
                    propulsor->name != NULL ? propulsor->name : "?", steps);
    }
  }
  if (!any_telegraph)
    return refuse(diag, base, member, "telegraph step %d given, but vessel '%s' has no "
                  "engine telegraph (no propulsor lists telegraph steps)", step, vessel->id);
  return SHIPSIM_OK;
}

/* ---- environment -------------------------------------------------------------------- */

static int check_environment(const shipsim_environment_config *environment, const char *base,
                             shipsim_diagnostic *diag)
{
  shipsim_diagnostic local;
  shipsim_diagnostic_clear(&local);
  if (shipsim_environment_config_check(environment, &local) == SHIPSIM_OK)
    return SHIPSIM_OK;
  return refuse(diag, base, local.field, "%s", local.message);
}

static int check_depth_under_keels(const shipsim_scenario *scenario,
                                   const shipsim_environment_config *environment,
                                   const char *base, shipsim_diagnostic *diag)
{
  if (environment->water_depth == 0.0)
    return SHIPSIM_OK;
  for (unsigned i = 0; i < scenario->vessel_count; i++) {
    const shipsim_scenario_vessel *vessel = &scenario->vessels[i];
    if (vessel->config != NULL &&
        environment->water_depth <= vessel->config->particulars.draught)
      return refuse(diag, base, "water_depth", "water depth %g m is not more than the "
                    "draught %g m of vessel '%s': it would be aground",
                    environment->water_depth, vessel->config->particulars.draught, vessel->id);
  }
  return SHIPSIM_OK;
}

/* ---- the scenario ------------------------------------------------------------------- */

static int check_header(const shipsim_scenario *scenario, shipsim_diagnostic *diag)
{
  int result;
  if (shipsim__is_blank(scenario->name))
    return refuse(diag, "", "name", "must not be empty: the scenario's name");
  if ((result = check_between(scenario->rates.tick_hz, MIN_TICK_HZ, MAX_TICK_HZ, "Hz",
                              "rates", "tick_hz", diag)) ||
      (result = check_finite(scenario->rates.status_hz, "rates", "status_hz", diag)))
    return result;
  if (scenario->rates.status_hz <= 0.0 || scenario->rates.status_hz > scenario->rates.tick_hz)
    return refuse(diag, "rates", "status_hz", "must be > 0 Hz and at most tick_hz (%g Hz), "
                  "got %g", scenario->rates.tick_hz, scenario->rates.status_hz);
  if ((result = check_between(scenario->origin.latitude_deg, -90.0, 90.0, "deg", "origin",
                              "latitude_deg", diag)) ||
      (result = check_between(scenario->origin.longitude_deg, -180.0, 180.0, "deg", "origin",
                              "longitude_deg", diag)))
    return result;
  return check_environment(&scenario->environment, "environment", diag);
}

static int check_initial(const shipsim_scenario_vessel *vessel, const char *base,
                         shipsim_diagnostic *diag)
{
  const shipsim_initial_state *initial = &vessel->initial;
  int result;
  if ((result = check_finite(initial->north, base, "north", diag)) ||
      (result = check_finite(initial->east, base, "east", diag)) ||
      (result = check_finite(initial->heading_deg, base, "heading_deg", diag)) ||
      (result = check_between(initial->speed, MIN_INITIAL_SPEED, MAX_INITIAL_SPEED, "m/s",
                              base, "speed", diag)) ||
      (result = check_rudder_order(vessel, initial->rudder_deg, base, "rudder_deg", diag)))
    return result;
  return check_step_order(vessel, initial->telegraph_step, base, "telegraph_step", diag);
}

static int check_vessels(const shipsim_scenario *scenario, shipsim_diagnostic *diag)
{
  if (scenario->vessel_count == 0 || scenario->vessels == NULL)
    return refuse(diag, "", "vessels", "a scenario needs at least one vessel");
  if (scenario->vessel_count > SHIPSIM_SCENARIO_MAX_VESSELS)
    return refuse(diag, "", "vessels", "%u vessels, at most %d are supported",
                  scenario->vessel_count, SHIPSIM_SCENARIO_MAX_VESSELS);
  for (unsigned i = 0; i < scenario->vessel_count; i++) {
    const shipsim_scenario_vessel *vessel = &scenario->vessels[i];
    shipsim__field_path base;
    int result;
    snprintf(base, sizeof base, "vessels[%u]", i);
    if (shipsim__is_blank(vessel->id))
      return refuse(diag, base, "id", "must not be empty: the vessel_id on the wire");
    for (unsigned k = 0; k < i; k++)
      if (scenario->vessels[k].id != NULL && strcmp(scenario->vessels[k].id, vessel->id) == 0)
        return refuse(diag, base, "id", "vessel id '%s' is used twice (vessels[%u] and "
                      "vessels[%u]); ids must be unique", vessel->id, k, i);
    if (shipsim__is_blank(vessel->vessel))
      return refuse(diag, base, "vessel", "must name a vessel file (e.g. testship)");
    snprintf(base, sizeof base, "vessels[%u].initial", i);
    if ((result = check_initial(vessel, base, diag)) != SHIPSIM_OK)
      return result;
  }
  if (shipsim__is_blank(scenario->own_vessel))
    return refuse(diag, "", "own_vessel", "must name the trainee's vessel, one of the ids");
  if (find_vessel(scenario, scenario->own_vessel) == NULL) {
    char ids[256];
    vessel_ids(scenario, ids, sizeof ids);
    return refuse(diag, "", "own_vessel", "'%s' is not one of the vessels (%s)",
                  scenario->own_vessel, ids);
  }
  return check_depth_under_keels(scenario, &scenario->environment, "environment", diag);
}

static int check_helm_event(const shipsim_scenario *scenario,
                            const shipsim_timeline_event *event, const char *base,
                            shipsim_diagnostic *diag)
{
  const char *id = event->vessel != NULL ? event->vessel : scenario->own_vessel;
  const shipsim_scenario_vessel *vessel = find_vessel(scenario, id);
  int result;
  if (!event->set_rudder && !event->set_telegraph)
    return refuse(diag, base, "action", "a helm event needs rudder_deg and/or "
                  "telegraph_step");
  if (vessel == NULL) {
    char ids[256];
    vessel_ids(scenario, ids, sizeof ids);
    return refuse(diag, base, "vessel", "'%s' is not one of the vessels (%s)",
                  id != NULL ? id : "", ids);
  }
  if (event->set_rudder &&
      (result = check_rudder_order(vessel, event->rudder_deg, base, "rudder_deg", diag)))
    return result;
  if (event->set_telegraph &&
      (result = check_step_order(vessel, event->telegraph_step, base, "telegraph_step", diag)))
    return result;
  return SHIPSIM_OK;
}

static int check_event(const shipsim_scenario *scenario, unsigned index,
                       shipsim_diagnostic *diag)
{
  const shipsim_timeline_event *event = &scenario->timeline[index];
  shipsim__field_path base;
  int result;
  snprintf(base, sizeof base, "timeline[%u]", index);

  if ((result = check_finite(event->at, base, "at", diag)) != SHIPSIM_OK)
    return result;
  if (event->at < 0.0)
    return refuse(diag, base, "at", "must be >= 0 s (simulation time), got %g", event->at);
  if (index > 0 && event->at < scenario->timeline[index - 1].at)
    return refuse(diag, base, "at", "events must be in time order: at %g s comes after an "
                  "event at %g s (timeline[%u])", event->at, scenario->timeline[index - 1].at,
                  index - 1);

  bool helm = event->action == SHIPSIM_TIMELINE_HELM;
  bool environment = event->action == SHIPSIM_TIMELINE_ENVIRONMENT;
  if (!helm && (event->set_rudder || event->set_telegraph || event->vessel != NULL))
    return refuse(diag, base, event->set_rudder ? "rudder_deg"
                              : event->set_telegraph ? "telegraph_step" : "vessel",
                  "applies to helm events only");
  if (!environment && event->environment != NULL)
    return refuse(diag, base, "environment", "applies to environment events only");
  if (!environment && event->ramp_time != 0.0)
    return refuse(diag, base, "ramp_time", "applies to environment events only");

  switch (event->action) {
  case SHIPSIM_TIMELINE_NOTICE:
    if (shipsim__is_blank(event->text))
      return refuse(diag, base, "text", "a notice event needs the text to announce");
    return SHIPSIM_OK;
  case SHIPSIM_TIMELINE_HELM:
    return check_helm_event(scenario, event, base, diag);
  case SHIPSIM_TIMELINE_ENVIRONMENT: {
    shipsim__field_path inner;
    if (event->environment == NULL)
      return refuse(diag, base, "environment", "an environment event needs an "
                    "'environment:' block");
    if ((result = check_finite(event->ramp_time, base, "ramp_time", diag)) != SHIPSIM_OK)
      return result;
    if (event->ramp_time < 0.0)
      return refuse(diag, base, "ramp_time", "must be >= 0 s, got %g", event->ramp_time);
    snprintf(inner, sizeof inner, "timeline[%u].environment", index);
    if ((result = check_environment(event->environment, inner, diag)) != SHIPSIM_OK)
      return result;
    return check_depth_under_keels(scenario, event->environment, inner, diag);
  }
  }
  return refuse(diag, base, "action", "unknown action %d; expected notice, helm or "
                "environment", (int)event->action);
}

int shipsim_scenario_check(const shipsim_scenario *scenario, shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  int result;
  if (diag == NULL)
    diag = &scratch;
  shipsim_diagnostic_clear(diag); /* file and line are the caller's to fill */
  if (scenario == NULL) {
    shipsim_diagnostic_set(diag, NULL, "no scenario");
    return SHIPSIM_E_INVALID;
  }
  if ((result = check_header(scenario, diag)) != SHIPSIM_OK ||
      (result = check_vessels(scenario, diag)) != SHIPSIM_OK)
    return result;
  if (scenario->timeline_count > 0 && scenario->timeline == NULL)
    return refuse(diag, "", "timeline", "timeline_count is %u but there are no events",
                  scenario->timeline_count);
  for (unsigned i = 0; i < scenario->timeline_count; i++)
    if ((result = check_event(scenario, i, diag)) != SHIPSIM_OK)
      return result;
  return SHIPSIM_OK;
}
