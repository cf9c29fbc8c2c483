/*
 * session_sensors.c — the sensor suites of a session's vessels (shipsim/session.h):
 * created with the session (from each vessel's `sensors:` block or the defaults),
 * recreated on reset so a rerun repeats its noise, stepped after every tick with the
 * vessels' new total motion (after the seakeeping pass), taking up the instructor's
 * sensor faults from the session's fault table (faults.c).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "session_internal.h"
#include "shipsim/scalar_math.h"

void shipsim__session_sensors_destroy(shipsim_session *s)
{
  if (s->sensors == NULL)
    return;
  for (unsigned i = 0; i < s->vessel_count; i++)
    shipsim_sensor_suite_destroy(&s->sensors[i]);
  free(s->sensors);
  s->sensors = NULL;
}

int shipsim__session_sensors_create(shipsim_session *s)
{
  shipsim__session_sensors_destroy(s);
  s->sensors = calloc(s->vessel_count, sizeof *s->sensors);
  if (s->sensors == NULL)
    return SHIPSIM_E_NOMEM;
  for (unsigned i = 0; i < s->vessel_count; i++) {
    const shipsim_vessel_config *c = s->scenario->vessels[i].config;
    s->sensors[i] = shipsim_sensor_suite_create(c->sensors, c, s->scenario->seed, i);
    if (s->sensors[i] == NULL)
      return SHIPSIM_E_NOMEM;
  }
  shipsim__session_sensors_step(s);
  return SHIPSIM_OK;
}

shipsim_sensor_suite *shipsim_session_sensors(shipsim_session *s, unsigned index)
{
  return s->sensors != NULL && index < s->vessel_count ? s->sensors[index] : NULL;
}

/* The sensor (kind) and its fault for a FaultKind; false for an actuator fault. */
static bool sensor_fault_of(shipsim_fault_kind f, shipsim_sensor_kind *kind,
                            shipsim_sensor_fault *fault)
{
  switch (f) {
  case SHIPSIM_FAULT_GNSS_DROPOUT: *kind = SHIPSIM_SENSOR_GNSS; *fault = SHIPSIM_SENSOR_FAULT_DROPOUT; return true;
  case SHIPSIM_FAULT_GNSS_FREEZE: *kind = SHIPSIM_SENSOR_GNSS; *fault = SHIPSIM_SENSOR_FAULT_FREEZE; return true;
  case SHIPSIM_FAULT_GNSS_JUMP: *kind = SHIPSIM_SENSOR_GNSS; *fault = SHIPSIM_SENSOR_FAULT_JUMP; return true;
  case SHIPSIM_FAULT_GYRO_DRIFT: *kind = SHIPSIM_SENSOR_GYRO; *fault = SHIPSIM_SENSOR_FAULT_DRIFT; return true;
  case SHIPSIM_FAULT_GYRO_FREEZE: *kind = SHIPSIM_SENSOR_GYRO; *fault = SHIPSIM_SENSOR_FAULT_FREEZE; return true;
  case SHIPSIM_FAULT_MRU_DROPOUT: *kind = SHIPSIM_SENSOR_MRU; *fault = SHIPSIM_SENSOR_FAULT_DROPOUT; return true;
  case SHIPSIM_FAULT_WIND_SENSOR_DROPOUT: *kind = SHIPSIM_SENSOR_WIND; *fault = SHIPSIM_SENSOR_FAULT_DROPOUT; return true;
  case SHIPSIM_FAULT_GNSS_DRIFT: *kind = SHIPSIM_SENSOR_GNSS; *fault = SHIPSIM_SENSOR_FAULT_DRIFT; return true;
  case SHIPSIM_FAULT_GYRO_DROPOUT: *kind = SHIPSIM_SENSOR_GYRO; *fault = SHIPSIM_SENSOR_FAULT_DROPOUT; return true;
  case SHIPSIM_FAULT_GYRO_JUMP: *kind = SHIPSIM_SENSOR_GYRO; *fault = SHIPSIM_SENSOR_FAULT_JUMP; return true;
  case SHIPSIM_FAULT_MRU_FREEZE: *kind = SHIPSIM_SENSOR_MRU; *fault = SHIPSIM_SENSOR_FAULT_FREEZE; return true;
  case SHIPSIM_FAULT_MRU_DRIFT: *kind = SHIPSIM_SENSOR_MRU; *fault = SHIPSIM_SENSOR_FAULT_DRIFT; return true;
  case SHIPSIM_FAULT_MRU_JUMP: *kind = SHIPSIM_SENSOR_MRU; *fault = SHIPSIM_SENSOR_FAULT_JUMP; return true;
  case SHIPSIM_FAULT_WIND_SENSOR_FREEZE: *kind = SHIPSIM_SENSOR_WIND; *fault = SHIPSIM_SENSOR_FAULT_FREEZE; return true;
  case SHIPSIM_FAULT_WIND_SENSOR_DRIFT: *kind = SHIPSIM_SENSOR_WIND; *fault = SHIPSIM_SENSOR_FAULT_DRIFT; return true;
  case SHIPSIM_FAULT_WIND_SENSOR_JUMP: *kind = SHIPSIM_SENSOR_WIND; *fault = SHIPSIM_SENSOR_FAULT_JUMP; return true;
  default: return false;
  }
}

unsigned shipsim__session_sensor_count(const shipsim_session *s, unsigned vessel,
                                       shipsim_fault_kind fault)
{
  shipsim_sensor_kind kind;
  shipsim_sensor_fault what;
  if (s->sensors == NULL || vessel >= s->vessel_count || !sensor_fault_of(fault, &kind, &what))
    return 0;
  return shipsim_sensor_suite_config(s->sensors[vessel])->count[kind];
}

/*
 * The instructor's sensor faults live in the session's fault table (faults.c, issue 5);
 * each tick the suites take them up: a fault in the table and not yet on its sensor is
 * set (from the time it was injected), one gone from the table is cleared. A sensor has
 * one fault at a time: of several kinds on one sensor the first in the table wins.
 */
static void sync_faults(shipsim_session *s, unsigned v)
{
  shipsim_sensor_suite *suite = s->sensors[v];
  const shipsim_sensors_config *c = shipsim_sensor_suite_config(suite);
  const char *vessel_id = shipsim_session_vessel_id(s, v);
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++) {
    for (unsigned i = 0; i < c->count[k]; i++) {
      shipsim_sensor_fault wanted = SHIPSIM_SENSOR_FAULT_NONE;
      double value = 0.0;
      int64_t since = s->time_ns;
      for (unsigned f = 0; f < shipsim_session_fault_count(s); f++) {
        const shipsim_fault *fault = shipsim_session_fault(s, f);
        shipsim_sensor_kind kind;
        shipsim_sensor_fault what;
        if (strcmp(fault->vessel_id, vessel_id) != 0 || fault->target != i ||
            !sensor_fault_of(fault->kind, &kind, &what) || kind != (shipsim_sensor_kind)k)
          continue;
        wanted = what;
        value = fault->value;
        since = fault->since_ns;
        break;
      }
      if (wanted != shipsim_sensor_suite_fault(suite, (shipsim_sensor_kind)k, i))
        shipsim_sensor_suite_set_fault(suite, (shipsim_sensor_kind)k, i, wanted, value, since);
    }
  }
}

void shipsim__session_sensors_step(shipsim_session *s)
{
  if (s->sensors == NULL || s->motion == NULL)
    return;
  /* the sensors see the total motion (low frequency + wave frequency, as VesselState
   * reports it) and the wind of this instant (mean + gust) */
  const shipsim_environment_sample *env = &s->sample;
  for (unsigned i = 0; i < s->vessel_count; i++) {
    sync_faults(s, i);
    const shipsim_vessel_motion *m = &s->motion[i];
    shipsim_sensor_truth truth = {
        .time_ns = s->time_ns, .eta = m->eta, .nu = m->nu, .nu_dot = m->nu_dot,
        .wind_speed = env->wind_speed, .wind_direction = env->wind_direction,
        .origin_latitude = s->scenario->origin.latitude_deg * SHIPSIM_DEG,
        .origin_longitude = s->scenario->origin.longitude_deg * SHIPSIM_DEG};
    shipsim_sensor_suite_step(s->sensors[i], &truth);
  }
}
