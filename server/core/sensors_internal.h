/* sensors_internal.h — state of one modelled sensor, shared by sensors*.c (internal). */
#ifndef SHIPSIM_CORE_SENSORS_INTERNAL_H
#define SHIPSIM_CORE_SENSORS_INTERNAL_H

#include "shipsim/sensor_random.h"
#include "shipsim/sensors.h"

#define SENSOR_LATENCY_QUEUE 8

typedef struct sensor_state {
  shipsim_sensor_kind kind;
  unsigned index;
  const shipsim_sensor_config *config;
  shipsim_sensor_rng rng;
  int64_t period_ns;
  int64_t next_due_ns;
  int64_t latency_ns;
  double bias[2];               /* Gauss-Markov bias (GNSS north/east, gyro heading) */
  int64_t bias_time_ns;         /* time of the last bias update */
  bool started;

  shipsim_sensor_fault fault;
  double fault_value;
  int64_t fault_since_ns;
  double fault_direction;       /* GNSS drift/jump direction, rad */
  bool frozen_valid;
  shipsim_sensor_sample frozen; /* FREEZE: the reading repeated */

  shipsim_sensor_sample pending[SENSOR_LATENCY_QUEUE];
  int64_t release_ns[SENSOR_LATENCY_QUEUE];
  unsigned pending_count;
} sensor_state;

/* Measure the truth with sensor s (healthy sensor: noise, bias, nominal quality). */
void shipsim__sensor_measure(sensor_state *s, const shipsim_sensor_truth *truth,
                             shipsim_sensor_sample *out);

/* Apply the sensor's fault (if any) to a healthy reading, in place. */
void shipsim__sensor_apply_fault(sensor_state *s, const shipsim_sensor_truth *truth,
                                 shipsim_sensor_sample *sample);

#endif
