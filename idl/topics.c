/*
 * topics.c — names, types and QoS of every shipsim topic (documented in idl/README.md).
 *
 * QoS notes (Cyclone DDS 0.10.2):
 *  - Deadline is request/offered: a reader requesting a deadline matches only writers that
 *    offer one at least as short, so the state writer offers exactly what readers ask.
 *  - Setpoints are transient-local so a late-joining server or console sees the orders
 *    in force; one-off verbs (SimulationControl) are volatile so a restarted server does
 *    not replay an old "reset" or "step".
 *  - A transient-local writer keeps for late joiners what its durability-service history
 *    says (Cyclone's default: keep-last 1), so the event log sets it to its own depth.
 *  - Resource limits bound what one misbehaving peer can make the server hold: at most
 *    SHIPSIM_MAX_INSTANCES instances (station ids) per command reader. The bound is far
 *    above any session on purpose: a reliable reader at its instance limit rejects the
 *    samples of every new key, the heartbeats of a station that joins included, so a
 *    process that kept 600 invented ids alive locked every new console out with a limit
 *    of 256 (measured). The session bounds stations itself (64, 16 per participant);
 *    what is left is memory, about 200 bytes per key per reader.
 */
#include "shipsim/topics.h"

#define SHIPSIM_MAX_INSTANCES 65536
#define SHIPSIM_EVENT_DEPTH 64
#define SHIPSIM_ACTION_DEPTH 16

const shipsim_topic shipsim_topic_vessel_description = {
    "VesselDescription", &shipsim_VesselDescription_desc, SHIPSIM_QOS_LATCHED};
const shipsim_topic shipsim_topic_vessel_state = {
    "VesselState", &shipsim_VesselState_desc, SHIPSIM_QOS_STATE};
const shipsim_topic shipsim_topic_environment = {
    "Environment", &shipsim_Environment_desc, SHIPSIM_QOS_LATCHED};
const shipsim_topic shipsim_topic_gnss = {
    "GnssPosition", &shipsim_GnssPosition_desc, SHIPSIM_QOS_SAMPLED};
const shipsim_topic shipsim_topic_gyro = {
    "GyroHeading", &shipsim_GyroHeading_desc, SHIPSIM_QOS_SAMPLED};
const shipsim_topic shipsim_topic_mru = {
    "MotionReference", &shipsim_MotionReference_desc, SHIPSIM_QOS_SAMPLED};
const shipsim_topic shipsim_topic_wind_sensor = {
    "WindSensor", &shipsim_WindSensor_desc, SHIPSIM_QOS_SAMPLED};
const shipsim_topic shipsim_topic_helm_command = {
    "HelmCommand", &shipsim_HelmCommand_desc, SHIPSIM_QOS_SETPOINT};
const shipsim_topic shipsim_topic_thruster_command = {
    "ThrusterCommand", &shipsim_ThrusterCommand_desc, SHIPSIM_QOS_SETPOINT};
const shipsim_topic shipsim_topic_control_request = {
    "ControlRequest", &shipsim_ControlRequest_desc, SHIPSIM_QOS_ACTION};
const shipsim_topic shipsim_topic_control_authority = {
    "ControlAuthority", &shipsim_ControlAuthority_desc, SHIPSIM_QOS_LATCHED};
const shipsim_topic shipsim_topic_simulation_control = {
    "SimulationControl", &shipsim_SimulationControl_desc, SHIPSIM_QOS_ACTION};
const shipsim_topic shipsim_topic_simulation_status = {
    "SimulationStatus", &shipsim_SimulationStatus_desc, SHIPSIM_QOS_LATCHED};
const shipsim_topic shipsim_topic_station_heartbeat = {
    "StationHeartbeat", &shipsim_StationHeartbeat_desc, SHIPSIM_QOS_HANDSHAKE};
const shipsim_topic shipsim_topic_step_ack = {
    "StepAck", &shipsim_StepAck_desc, SHIPSIM_QOS_HANDSHAKE};
const shipsim_topic shipsim_topic_event = {
    "Event", &shipsim_Event_desc, SHIPSIM_QOS_EVENTS};
const shipsim_topic shipsim_topic_motion_platform_state = {
    "MotionPlatformState", &shipsim_MotionPlatformState_desc, SHIPSIM_QOS_SAMPLED};

const shipsim_topic *const shipsim_topics[] = {
    &shipsim_topic_vessel_description, &shipsim_topic_vessel_state,
    &shipsim_topic_environment,        &shipsim_topic_gnss,
    &shipsim_topic_gyro,               &shipsim_topic_mru,
    &shipsim_topic_wind_sensor,        &shipsim_topic_helm_command,
    &shipsim_topic_thruster_command,   &shipsim_topic_control_request,
    &shipsim_topic_control_authority,  &shipsim_topic_simulation_control,
    &shipsim_topic_simulation_status,  &shipsim_topic_station_heartbeat,
    &shipsim_topic_step_ack,           &shipsim_topic_event,
    &shipsim_topic_motion_platform_state, NULL};

dds_qos_t *shipsim_qos_create(shipsim_qos_class qos)
{
  dds_qos_t *q = dds_create_qos();
  if (q == NULL)
    return NULL;
  switch (qos) {
  case SHIPSIM_QOS_STATE:
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_deadline(q, DDS_MSECS(SHIPSIM_STATE_DEADLINE_MS));
    break;
  case SHIPSIM_QOS_SAMPLED:
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    break;
  case SHIPSIM_QOS_SETPOINT:
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, SHIPSIM_MAX_INSTANCES, 1);
    break;
  case SHIPSIM_QOS_LATCHED:
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    break;
  case SHIPSIM_QOS_ACTION:
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, SHIPSIM_ACTION_DEPTH);
    dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, SHIPSIM_MAX_INSTANCES,
                             SHIPSIM_ACTION_DEPTH);
    break;
  case SHIPSIM_QOS_EVENTS:
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, SHIPSIM_EVENT_DEPTH);
    /* What a late joiner is given comes from the durability-service history (default
     * keep-last 1), not from the writer's history. */
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, SHIPSIM_EVENT_DEPTH,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
    break;
  case SHIPSIM_QOS_HANDSHAKE:
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, SHIPSIM_MAX_INSTANCES, 1);
    break;
  }
  return q;
}

dds_entity_t shipsim_topic_create(dds_entity_t participant, const shipsim_topic *topic)
{
  return dds_create_topic(participant, topic->descriptor, topic->name, NULL, NULL);
}

dds_entity_t shipsim_writer_create(dds_entity_t participant, const shipsim_topic *topic)
{
  dds_entity_t t = shipsim_topic_create(participant, topic);
  if (t < 0)
    return t;
  dds_qos_t *q = shipsim_qos_create(topic->qos);
  if (q == NULL)
    return DDS_RETCODE_OUT_OF_RESOURCES;
  dds_entity_t w = dds_create_writer(participant, t, q, NULL);
  dds_delete_qos(q);
  return w;
}

dds_entity_t shipsim_reader_create(dds_entity_t participant, const shipsim_topic *topic,
                                   const dds_listener_t *listener)
{
  dds_entity_t t = shipsim_topic_create(participant, topic);
  if (t < 0)
    return t;
  dds_qos_t *q = shipsim_qos_create(topic->qos);
  if (q == NULL)
    return DDS_RETCODE_OUT_OF_RESOURCES;
  dds_entity_t r = dds_create_reader(participant, t, q, listener);
  dds_delete_qos(q);
  return r;
}
