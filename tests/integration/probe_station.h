/*
 * probe_station.h — a measuring station (flood_probe, bench/helm_latency) joined to a
 * running server: role helm, readers of SimulationStatus and VesselState, a HelmCommand
 * writer (and a ControlRequest writer when asked for), matched before the first order.
 */
#ifndef SHIPSIM_PROBE_STATION_H
#define SHIPSIM_PROBE_STATION_H

#include <stdbool.h>

#include <dds/dds.h>

#include "client_options.h"
#include "client_station.h"
#include "shipsim/protocol.h"

typedef struct probe_station {
  dds_entity_t participant;
  dds_entity_t status_reader, state_reader;
  dds_entity_t helm_writer, control_writer;   /* control_writer 0 unless asked for */
  shipsim_station_link *link;
  const char *station_id;                     /* common->station_id (not owned) */
  char vessel[64];                            /* the own ship, as the server names it */
  double tick_period;                         /* s, the server's */
} probe_station;

/*
 * Join the server on common->domain within 10 s: its SimulationStatus, its notice of the
 * station, the server's readers of the writers. On failure prints "PROGRAM: no server on
 * domain N" or "PROGRAM: the server did not take the station in" and returns false.
 */
bool probe_station_join(probe_station *p, const char *program,
                        const shipsim_common_options *common, bool control);

/* A follow-up HelmCommand of the own ship from the station; the caller sets command_id
 * and rudder_order. The strings are the probe's. */
void probe_station_helm_command(const probe_station *p, shipsim_HelmCommand *c);

/* The link and the participant with all its entities. */
void probe_station_leave(probe_station *p);

#endif
