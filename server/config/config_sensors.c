/*
 * config_sensors.c — a vessel file's optional `sensors:` block -> shipsim_sensors_config
 * (shipsim/sensors.h; field by field in docs/configuration.md and docs/sensors.md).
 *
 *   sensors:
 *     seed_offset: 0              added to the scenario seed for this vessel's sensors
 *     gnss: [ {id: gnss1, position: [x, y, z], rate_hz: 2, latency_s: 0.1, noise: 0.15,
 *              rate_noise: 0.05, bias: 0.35, bias_time_s: 300, quality: differential} ]
 *     gyro: [ ... ]   mru: [ ... ]   wind: [ ... ]
 *
 * Every member but `id` may be left out: it then takes the value of the default sensor of
 * that kind (shipsim_sensors_config_defaults for this vessel). A kind left out (or given
 * as an empty list) keeps its one default sensor. `quality` (the healthy GNSS's fix
 * quality) is normal, differential or rtk; the other kinds report normal.
 */
#include <stdlib.h>
#include <string.h>

#include "config_internal.h"
#include "config_sensors.h"

#define OPTIONAL CYAML_FLAG_OPTIONAL

static const cyaml_schema_value_t number = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};

static const cyaml_strval_t qualities[] = {
    {"normal", SHIPSIM_QUALITY_NORMAL},
    {"differential", SHIPSIM_QUALITY_DIFFERENTIAL},
    {"rtk", SHIPSIM_QUALITY_RTK},
};

static const cyaml_schema_field_t sensor_fields[] = {
    CYAML_FIELD_STRING_PTR("id", CYAML_FLAG_DEFAULT, shipsim__raw_sensor, id, 1, 31),
    CYAML_FIELD_SEQUENCE_FIXED("position", CYAML_FLAG_POINTER | OPTIONAL, shipsim__raw_sensor,
                               position, &number, 3),
    CYAML_FIELD_FLOAT_PTR("rate_hz", OPTIONAL, shipsim__raw_sensor, rate_hz),
    CYAML_FIELD_FLOAT_PTR("latency_s", OPTIONAL, shipsim__raw_sensor, latency_s),
    CYAML_FIELD_FLOAT_PTR("noise", OPTIONAL, shipsim__raw_sensor, noise),
    CYAML_FIELD_FLOAT_PTR("rate_noise", OPTIONAL, shipsim__raw_sensor, rate_noise),
    CYAML_FIELD_FLOAT_PTR("bias", OPTIONAL, shipsim__raw_sensor, bias),
    CYAML_FIELD_FLOAT_PTR("bias_time_s", OPTIONAL, shipsim__raw_sensor, bias_time_s),
    CYAML_FIELD_ENUM_PTR("quality", CYAML_FLAG_STRICT | OPTIONAL, shipsim__raw_sensor, quality,
                         qualities, CYAML_ARRAY_LEN(qualities)),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t sensor_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, shipsim__raw_sensor, sensor_fields),
};

#define KIND_FIELD(key, index)                                                                \
  CYAML_FIELD_SEQUENCE_COUNT(key, CYAML_FLAG_POINTER | OPTIONAL, shipsim__raw_sensors,       \
                             sensors[index], count[index], &sensor_schema, 0, CYAML_UNLIMITED)

const cyaml_schema_field_t shipsim__config_sensors_fields[] = {
    CYAML_FIELD_UINT("seed_offset", OPTIONAL, shipsim__raw_sensors, seed_offset),
    KIND_FIELD("gnss", SHIPSIM_SENSOR_GNSS),
    KIND_FIELD("gyro", SHIPSIM_SENSOR_GYRO),
    KIND_FIELD("mru", SHIPSIM_SENSOR_MRU),
    KIND_FIELD("wind", SHIPSIM_SENSOR_WIND),
    CYAML_FIELD_END,
};

static void take(double *member, const double *given)
{
  if (given != NULL)
    *member = *given;
}

int shipsim__config_build_sensors(const shipsim__raw_sensors *raw,
                                  const shipsim_vessel_config *vessel,
                                  shipsim_sensors_config **out, shipsim_diagnostic *diag)
{
  shipsim_sensors_config defaults;
  shipsim_sensors_config_defaults(&defaults, vessel);
  shipsim_sensors_config *c = malloc(sizeof *c);
  if (c == NULL)
    return SHIPSIM_E_NOMEM;
  *c = defaults;
  c->seed_offset = raw->seed_offset;
  static const char *const kinds[] = {"gnss", "gyro", "mru", "wind"};
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++) {
    if (raw->count[k] == 0)
      continue;
    if (raw->count[k] > SHIPSIM_MAX_SENSORS_PER_KIND) {
      char field[64];
      snprintf(field, sizeof field, "sensors.%s", kinds[k]);
      free(c);
      return shipsim_config_refuse(diag, field, "at most %d sensors of a kind, got %u",
                                   SHIPSIM_MAX_SENSORS_PER_KIND, raw->count[k]);
    }
    c->count[k] = raw->count[k];
    for (unsigned i = 0; i < raw->count[k]; i++) {
      const shipsim__raw_sensor *r = &raw->sensors[k][i];
      shipsim_sensor_config *s = &c->sensors[k][i];
      *s = defaults.sensors[k][0];
      snprintf(s->id, sizeof s->id, "%s", r->id);
      if (r->position != NULL)
        memcpy(s->position, r->position, sizeof s->position);
      take(&s->rate_hz, r->rate_hz);
      take(&s->latency_s, r->latency_s);
      take(&s->noise, r->noise);
      take(&s->rate_noise, r->rate_noise);
      take(&s->bias, r->bias);
      take(&s->bias_time_s, r->bias_time_s);
      if (r->quality != NULL) {
        if (k != SHIPSIM_SENSOR_GNSS && *r->quality != SHIPSIM_QUALITY_NORMAL) {
          char field[64];
          snprintf(field, sizeof field, "sensors.%s[%u].quality", kinds[k], i);
          free(c);
          return shipsim_config_refuse(diag, field, "only a GNSS reports differential or rtk");
        }
        s->nominal_quality = (shipsim_sensor_quality)*r->quality;
      }
    }
  }
  int rc = shipsim_sensors_config_check(c, diag);
  if (rc != SHIPSIM_OK) {
    free(c);
    return rc;
  }
  *out = c;
  return SHIPSIM_OK;
}
