/* probe_station.c — a measuring station joined to a running server (probe_station.h). */
#include "probe_station.h"

#include <stdio.h>
#include <string.h>

#include "client_dds.h"
#include "client_session.h"
#include "shipsim/topics.h"

bool probe_station_join(probe_station *p, const char *program,
                        const shipsim_common_options *common, bool control)
{
  memset(p, 0, sizeof *p);
  p->station_id = common->station_id;
  p->participant = shipsim_client_participant(common->domain, common->dds_config);
  if (p->participant < 0)
    return false;
  p->status_reader = shipsim_reader_create(p->participant, &shipsim_topic_simulation_status,
                                           NULL);
  p->state_reader = shipsim_reader_create(p->participant, &shipsim_topic_vessel_state, NULL);
  p->helm_writer = shipsim_writer_create(p->participant, &shipsim_topic_helm_command);
  if (control)
    p->control_writer = shipsim_writer_create(p->participant, &shipsim_topic_control_request);
  p->link = shipsim_station_link_create(p->participant, common->station_id, "helm", "", false);
  shipsim_SimulationStatus status;
  if (p->status_reader < 0 || p->state_reader < 0 || p->helm_writer < 0 ||
      p->control_writer < 0 || p->link == NULL ||
      !shipsim_client_wait_status(p->status_reader, 10.0, p->link, &status)) {
    fprintf(stderr, "%s: no server on domain %d\n", program, common->domain);
    return false;
  }
  snprintf(p->vessel, sizeof p->vessel, "%s", status.own_vessel_id);
  p->tick_period = status.tick_period;
  shipsim_SimulationStatus_free(&status, DDS_FREE_CONTENTS);
  if (!shipsim_station_link_wait_joined(p->link, 10.0, NULL, NULL) ||
      !shipsim_client_wait_matched(p->helm_writer, 10.0, p->link) ||
      (control && !shipsim_client_wait_matched(p->control_writer, 10.0, p->link))) {
    fprintf(stderr, "%s: the server did not take the station in\n", program);
    return false;
  }
  return true;
}

void probe_station_helm_command(const probe_station *p, shipsim_HelmCommand *c)
{
  memset(c, 0, sizeof *c);
  c->vessel_id = (char *)p->vessel;
  c->station_id = (char *)p->station_id;
  c->schema_version = shipsim_SCHEMA_VERSION;
  c->steering_valid = true;
  c->steering_mode = shipsim_STEERING_FOLLOW_UP;
}

void probe_station_leave(probe_station *p)
{
  shipsim_station_link_destroy(&p->link);
  dds_delete(p->participant);
}
