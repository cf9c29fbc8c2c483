/*
 * sensor_faults.c — what an injected fault does to a sensor's reading, and how the
 * sensor reports it (shipsim/sensors.h; the mapping is the table in docs/sensors.md).
 *
 *   fault    reading                                        quality reported
 *   DROPOUT  no measurement: values NaN (GNSS 0 satellites,  INVALID (GGA fix 0, HDT/MWV
 *            HDOP 99.9)                                      status V)
 *   FREEZE   the last healthy reading, repeated              as before (the sensor does not
 *                                                            know; the console must see it)
 *   DRIFT    GNSS: position + v (t - t0) along a fixed       GNSS: NORMAL (a fix that wanders
 *            direction; gyro/MRU: angle + v (t - t0);        is what a receiver gives when it
 *            wind: direction + v (t - t0)                    has lost its corrections; age of
 *                                                            differential 0); others: as
 *                                                            before
 *   JUMP     GNSS: position + J along a fixed direction;     GNSS: DEGRADED (receiver
 *            gyro/MRU: angle + J; wind: direction + J        integrity monitoring flags the
 *                                                            inconsistent fix, HDOP 4);
 *                                                            others: as before
 * The `fault` member always names the injected fault, for the instructor's debrief.
 */
#include <math.h>

#include "sensors_internal.h"
#include "shipsim/geodesy.h"
#include "shipsim/scalar_math.h"

#define JUMP_HDOP 4.0
#define DROPOUT_HDOP 99.9

static void dropout(shipsim_sensor_sample *s)
{
  const double nan = NAN;
  s->quality = SHIPSIM_QUALITY_INVALID;
  switch (s->kind) {
  case SHIPSIM_SENSOR_GNSS:
    s->value.gnss.north = s->value.gnss.east = nan;
    s->value.gnss.latitude = s->value.gnss.longitude = nan;
    s->value.gnss.speed_over_ground = s->value.gnss.course_over_ground = nan;
    s->value.gnss.hdop = DROPOUT_HDOP;
    s->value.gnss.satellites = 0;
    s->value.gnss.age_of_differential = 0.0;
    break;
  case SHIPSIM_SENSOR_GYRO:
    s->value.gyro.heading = s->value.gyro.rate_of_turn = nan;
    break;
  case SHIPSIM_SENSOR_MRU:
    s->value.mru.roll = s->value.mru.pitch = s->value.mru.heave = nan;
    s->value.mru.roll_rate = s->value.mru.pitch_rate = s->value.mru.heave_rate = nan;
    for (int i = 0; i < 3; i++)
      s->value.mru.acceleration[i] = nan;
    break;
  case SHIPSIM_SENSOR_WIND:
  case SHIPSIM_SENSOR_KIND_COUNT:
    s->value.wind.apparent_speed = s->value.wind.apparent_direction = nan;
    s->value.wind.true_speed = s->value.wind.true_direction = nan;
    break;
  }
}

/* Offset the reading by `amount` (m for GNSS, rad otherwise). */
static void offset(sensor_state *st, const shipsim_sensor_truth *truth,
                   shipsim_sensor_sample *s, double amount)
{
  switch (s->kind) {
  case SHIPSIM_SENSOR_GNSS: {
    shipsim_gnss_reading *g = &s->value.gnss;
    g->north += amount * cos(st->fault_direction);
    g->east += amount * sin(st->fault_direction);
    shipsim_geodesy_from_ned(truth->origin_latitude, truth->origin_longitude, g->north,
                             g->east, &g->latitude, &g->longitude);
    break;
  }
  case SHIPSIM_SENSOR_GYRO:
    s->value.gyro.heading = shipsim_wrap_2pi(s->value.gyro.heading + amount);
    break;
  case SHIPSIM_SENSOR_MRU:
    s->value.mru.roll += amount;
    s->value.mru.pitch += amount;
    break;
  case SHIPSIM_SENSOR_WIND:
  case SHIPSIM_SENSOR_KIND_COUNT:
    s->value.wind.apparent_direction =
        shipsim_wrap_2pi(s->value.wind.apparent_direction + amount);
    s->value.wind.true_direction = shipsim_wrap_2pi(s->value.wind.true_direction + amount);
    break;
  }
}

void shipsim__sensor_apply_fault(sensor_state *st, const shipsim_sensor_truth *truth,
                                 shipsim_sensor_sample *s)
{
  s->fault = st->fault;
  const double since = (double)(s->time_ns - st->fault_since_ns) * 1e-9;
  switch (st->fault) {
  case SHIPSIM_SENSOR_FAULT_NONE:
    st->frozen = *s;
    st->frozen_valid = true;
    return;
  case SHIPSIM_SENSOR_FAULT_DROPOUT:
    dropout(s);
    return;
  case SHIPSIM_SENSOR_FAULT_FREEZE:
    if (st->frozen_valid) {
      int64_t t = s->time_ns;
      *s = st->frozen;
      s->time_ns = t;
      s->fault = SHIPSIM_SENSOR_FAULT_FREEZE;
    }
    return;
  case SHIPSIM_SENSOR_FAULT_DRIFT:
    offset(st, truth, s, st->fault_value * (since > 0.0 ? since : 0.0));
    if (s->kind == SHIPSIM_SENSOR_GNSS) {
      s->quality = SHIPSIM_QUALITY_NORMAL;
      s->value.gnss.age_of_differential = 0.0;
    }
    return;
  case SHIPSIM_SENSOR_FAULT_JUMP:
    offset(st, truth, s, st->fault_value);
    if (s->kind == SHIPSIM_SENSOR_GNSS) {
      s->quality = SHIPSIM_QUALITY_DEGRADED;
      s->value.gnss.hdop = JUMP_HDOP;
    }
    return;
  }
}
