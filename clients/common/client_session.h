/*
 * client_session.h — what a station that gives orders needs besides its heartbeat: find
 * the server (its SimulationStatus, which names the own ship), make sure a writer has
 * reached the server's reader before the first order goes out, and send one command and
 * wait for the server's answer (the Event that names the station and the command id).
 */
#ifndef SHIPSIM_CLIENT_SESSION_H
#define SHIPSIM_CLIENT_SESSION_H

#include <stdbool.h>
#include <stdint.h>

#include <dds/dds.h>

#include "client_station.h"
#include "shipsim/protocol.h"

/*
 * Take every SimulationStatus waiting on `reader` (a reader of
 * shipsim_topic_simulation_status) and keep the newest valid one in *status; the sample
 * *status held is freed first when *have is true. Returns true if a valid sample came
 * (*have is then true). The caller frees *status (shipsim_SimulationStatus_free(status,
 * DDS_FREE_CONTENTS)) once *have.
 */
bool shipsim_client_take_status(dds_entity_t reader, shipsim_SimulationStatus *status,
                                bool *have);

/*
 * Wait up to timeout seconds for the server's SimulationStatus on `reader` (a reader of
 * shipsim_topic_simulation_status), sending the link's heartbeats meanwhile (link may be
 * NULL). On true *out holds the newest sample (free with shipsim_SimulationStatus_free(out,
 * DDS_FREE_CONTENTS)); false: no server.
 */
bool shipsim_client_wait_status(dds_entity_t reader, double timeout, shipsim_station_link *link,
                                shipsim_SimulationStatus *out);

/* Wait up to timeout seconds until `writer` has matched a reader (the server's), sending
 * heartbeats meanwhile. Returns true when matched. */
bool shipsim_client_wait_matched(dds_entity_t writer, double timeout, shipsim_station_link *link);

/* The answer to one command, copied out of the Event. */
typedef struct shipsim_client_answer {
  bool answered;
  bool applied;                  /* kind ACK */
  char code[32];
  char field[64];
  char text[256];
} shipsim_client_answer;

/*
 * Write `sample` (of the writer's type, its command_id set to `command_id`) with
 * dds_write and wait up to timeout seconds for the answer. Returns the answer
 * (answered = false if none came). Other events are handed to on_other (may be NULL).
 */
shipsim_client_answer shipsim_client_command(shipsim_station_link *link, dds_entity_t writer,
                                             const void *sample, uint64_t command_id,
                                             double timeout,
                                             void (*on_other)(const shipsim_Event *, void *),
                                             void *context);

/* "ACK applied: text" / "REFUSED code (field): text" / "no answer" — for a person. */
void shipsim_client_answer_format(const shipsim_client_answer *answer, char *buffer,
                                  unsigned size);

#endif
