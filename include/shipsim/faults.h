/*
 * shipsim/faults.h — faults the instructor injects into a vessel, and clears again.
 *
 * Actuator faults act on the vessel's actuators every tick until cleared:
 *   RUDDER_JAM        rudder `target` stays where it is; orders are taken but do not move it
 *   STEERING_PUMP     one steering-gear pump of rudder `target` lost: the rudder moves at
 *                     `value` times the gear's rate (0 = the default 0.5: half rate)
 *   ENGINE_TRIP       propulsor `target` trips: the shaft runs down to 0 rpm at its
 *                     max_rpm_rate whatever is ordered (the telegraph order is kept)
 *   THRUSTER_FAILURE  propulsor `target` delivers no thrust at once (its rpm drops to 0)
 * The actuator is reported `failed` in VesselState while a fault is on it; cleared, it
 * follows its order again at the normal rate.
 *
 * Sensor faults — each of GNSS, gyro, MRU and wind sensor can drop out, freeze, drift or
 * jump — are checked, stored and announced like the others; the sensor suites
 * (shipsim/sensors.h, server/core/session_sensors.c) take them up at the next tick. Their
 * `target` is the sensor's index among the vessel's sensors of that kind; `value` is the
 * drift rate (GNSS m/s, the others rad/s) or the jump (GNSS m, the others rad); the MRU's
 * drift and jump act on roll and on pitch, the wind sensor's on its direction.
 *
 * Every inject and clear is an ALARM / ALARM_CLEARED event (code "fault"); a reset of the
 * session clears every fault.
 */
#ifndef SHIPSIM_FAULTS_H
#define SHIPSIM_FAULTS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "shipsim/commands.h"
#include "shipsim/session.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Values as in FaultKind of session_types.idl. */
typedef enum shipsim_fault_kind {
  SHIPSIM_FAULT_RUDDER_JAM = 0,
  SHIPSIM_FAULT_STEERING_PUMP,
  SHIPSIM_FAULT_ENGINE_TRIP,
  SHIPSIM_FAULT_THRUSTER_FAILURE,
  SHIPSIM_FAULT_GNSS_DROPOUT,
  SHIPSIM_FAULT_GNSS_FREEZE,
  SHIPSIM_FAULT_GNSS_JUMP,
  SHIPSIM_FAULT_GYRO_DRIFT,
  SHIPSIM_FAULT_GYRO_FREEZE,
  SHIPSIM_FAULT_MRU_DROPOUT,
  SHIPSIM_FAULT_WIND_SENSOR_DROPOUT,
  /* appended after the first eleven, so those keep their values */
  SHIPSIM_FAULT_GNSS_DRIFT,
  SHIPSIM_FAULT_GYRO_DROPOUT,
  SHIPSIM_FAULT_GYRO_JUMP,
  SHIPSIM_FAULT_MRU_FREEZE,
  SHIPSIM_FAULT_MRU_DRIFT,
  SHIPSIM_FAULT_MRU_JUMP,
  SHIPSIM_FAULT_WIND_SENSOR_FREEZE,
  SHIPSIM_FAULT_WIND_SENSOR_DRIFT,
  SHIPSIM_FAULT_WIND_SENSOR_JUMP,
  SHIPSIM_FAULT_KIND_COUNT
} shipsim_fault_kind;

/* Sensor indices a sensor fault may name (the sensors are issue 6's). */
#define SHIPSIM_MAX_FAULT_SENSORS 16
/* Rate factor of STEERING_PUMP when the instructor gives value 0. */
#define SHIPSIM_STEERING_PUMP_DEFAULT_FACTOR 0.5

/* An active fault. Plain value. */
typedef struct shipsim_fault {
  char vessel_id[64];
  shipsim_fault_kind kind;
  unsigned target;          /* rudder, propulsor or sensor index */
  double value;             /* as given (STEERING_PUMP: the factor in force) */
  int64_t since_ns;         /* sim time it was injected */
} shipsim_fault;

/* A fault as the instructor orders it (SimulationControl.fault). Strings borrowed. */
typedef struct shipsim_fault_order {
  const char *vessel_id;    /* "" = the own ship */
  shipsim_fault_kind kind;
  unsigned target;
  double value;
} shipsim_fault_order;

/* "rudder_jam", "steering_pump", ... (the FaultKind literal without FAULT_, lower case);
 * never NULL. */
const char *shipsim_fault_kind_name(shipsim_fault_kind kind);
/* Does the kind act on actuators (true) or on sensors (false)? */
bool shipsim_fault_kind_is_actuator(shipsim_fault_kind kind);


/*
 * Inject (or, if the same kind is already on the same target, update) a fault. Checks
 * the vessel, the kind, the target (an existing rudder / propulsor / sensor of the kind)
 * and the value (finite; STEERING_PUMP: 0 or in (0, 1)).
 * Returns SHIPSIM_OK with a sentence for the acknowledgement in `text`, or
 * SHIPSIM_E_REFUSED with `why` filled (nothing changed, nothing counted: the caller
 * answers). Announces the fault with an ALARM event.
 */
int shipsim_session_inject_fault(shipsim_session *session, const shipsim_fault_order *order,
                                 char *text, size_t size, shipsim_refusal *why);
/* Clear the fault of that kind on that target (the value is ignored). Refused with
 * wrong_state if there is none. */
int shipsim_session_clear_fault(shipsim_session *session, const shipsim_fault_order *order,
                                char *text, size_t size, shipsim_refusal *why);

unsigned shipsim_session_fault_count(const shipsim_session *session);
const shipsim_fault *shipsim_session_fault(const shipsim_session *session, unsigned index);
/* The active fault of `kind` on `target` of vessel `vessel_id`, or NULL: for the sensor
 * models. */
const shipsim_fault *shipsim_session_find_fault(const shipsim_session *session,
                                                const char *vessel_id, shipsim_fault_kind kind,
                                                unsigned target);

#ifdef __cplusplus
}
#endif

#endif
