/*
 * environment_check.c — an environment the models can serve
 * (shipsim_environment_config_check). One check for the scenario loader, the timeline and
 * the instructor's changes, so a value is refused with the same words wherever it comes
 * from. Ranges (the first problem found is reported; field names relative to the
 * environment):
 *
 *   wind_speed                      0..70 m/s; wind_direction_deg finite
 *   gust_spectrum                   none, norsok, harris, davenport; gust_components 0 (= 100)
 *                                   or 10..1000
 *   current_speed                   0..5 m/s; current_direction_deg finite
 *   current_speed_variation         0..2 m/s (the varying speed is kept >= 0)
 *   current_direction_variation_deg 0..90 deg
 *   current_variation_time          0 (= 1800 s) or 60..86400 s
 *   water_depth                     0 (deep water) or 0 < h <= 11000 m (deeper than any
 *                                   ocean is a typing error)
 *   sea                             at most SHIPSIM_MAX_SEA_SYSTEMS systems, each checked by
 *                                   shipsim_sea_system_check() in this depth ("sea[i].hs")
 */
#include <math.h>
#include <stdio.h>

#include "check_common.h"
#include "shipsim/environment.h"
#include "shipsim/waves.h"

#define MAX_WIND_SPEED 70.0
#define MAX_CURRENT_SPEED 5.0
#define MAX_CURRENT_VARIATION 2.0
#define MAX_DIRECTION_VARIATION_DEG 90.0
#define MAX_DEPTH 11000.0

/* The helpers of check_common.h: an environment's refusals are range errors, and its
 * field names stand alone (no base). */
#define refuse(diag, ...) shipsim__refuse(SHIPSIM_E_RANGE, diag, "", __VA_ARGS__)
#define check_finite(value, field, diag) \
  shipsim__check_finite(SHIPSIM_E_RANGE, value, "", field, diag)
#define check_between(value, low, high, unit, field, diag) \
  shipsim__check_between(SHIPSIM_E_RANGE, value, low, high, unit, "", field, diag)

static int check_air_and_current(const shipsim_environment_config *c, shipsim_diagnostic *diag)
{
  int rc;
  if ((rc = check_between(c->wind_speed, 0.0, MAX_WIND_SPEED, "m/s", "wind_speed", diag)) ||
      (rc = check_finite(c->wind_direction_deg, "wind_direction_deg", diag)))
    return rc;
  if ((int)c->gust_spectrum < SHIPSIM_GUST_NONE || c->gust_spectrum > SHIPSIM_GUST_DAVENPORT)
    return refuse(diag, "gust_spectrum", "unknown gust spectrum %d", (int)c->gust_spectrum);
  if (c->gust_components != 0 &&
      (c->gust_components < 10 || c->gust_components > SHIPSIM_MAX_WAVE_COMPONENTS))
    return refuse(diag, "gust_components", "must be from 10 to %d (leave it out for %d), got %u",
                  SHIPSIM_MAX_WAVE_COMPONENTS, SHIPSIM_DEFAULT_GUST_COMPONENTS,
                  c->gust_components);
  if ((rc = check_between(c->current_speed, 0.0, MAX_CURRENT_SPEED, "m/s", "current_speed",
                          diag)) ||
      (rc = check_finite(c->current_direction_deg, "current_direction_deg", diag)) ||
      (rc = check_between(c->current_speed_variation, 0.0, MAX_CURRENT_VARIATION, "m/s",
                          "current_speed_variation", diag)) ||
      (rc = check_between(c->current_direction_variation_deg, 0.0,
                          MAX_DIRECTION_VARIATION_DEG, "deg",
                          "current_direction_variation_deg", diag)))
    return rc;
  if (!isfinite(c->current_variation_time) ||
      (c->current_variation_time != 0.0 &&
       (c->current_variation_time < 60.0 || c->current_variation_time > 86400.0)))
    return refuse(diag, "current_variation_time", "must be from 60 to 86400 s (leave it out "
                  "for 1800 s), got %g", c->current_variation_time);
  return SHIPSIM_OK;
}

int shipsim_environment_config_check(const shipsim_environment_config *c,
                                     shipsim_diagnostic *diag)
{
  int rc = check_air_and_current(c, diag);
  if (rc != SHIPSIM_OK)
    return rc;
  if (!isfinite(c->water_depth) || c->water_depth < 0.0 || c->water_depth > MAX_DEPTH)
    return refuse(diag, "water_depth", "must be 0 (deep water) or a depth > 0 m and at most "
                  "%g m, got %g", MAX_DEPTH, c->water_depth);
  if (c->sea_count > SHIPSIM_MAX_SEA_SYSTEMS)
    return refuse(diag, "sea", "%u sea systems, at most %d are supported (a wind sea and "
                  "swells)", c->sea_count, SHIPSIM_MAX_SEA_SYSTEMS);
  for (unsigned i = 0; i < c->sea_count; i++) {
    shipsim_diagnostic local;
    shipsim_diagnostic_clear(&local);
    if (shipsim_sea_system_check(&c->sea[i], c->water_depth, &local) != SHIPSIM_OK) {
      char field[sizeof local.field + 16];
      snprintf(field, sizeof field, "sea[%u].%.100s", i, local.field);
      return refuse(diag, field, "%s", local.message);
    }
  }
  return SHIPSIM_OK;
}
