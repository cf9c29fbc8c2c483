/* client_session.c — finding the server, matching, one command and its answer. */
#include "client_session.h"

#include <stdio.h>
#include <string.h>

#include "client_dds.h"

bool shipsim_client_take_status(dds_entity_t reader, shipsim_SimulationStatus *status,
                                bool *have)
{
  bool came = false;
  shipsim_SimulationStatus fresh;
  void *samples[1] = {&fresh};
  dds_sample_info_t info;
  memset(&fresh, 0, sizeof fresh);
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    if (!info.valid_data) {
      shipsim_SimulationStatus_free(&fresh, DDS_FREE_CONTENTS);
      memset(&fresh, 0, sizeof fresh);
      continue;
    }
    if (*have)
      shipsim_SimulationStatus_free(status, DDS_FREE_CONTENTS);
    *status = fresh;
    *have = came = true;
    memset(&fresh, 0, sizeof fresh);
  }
  return came;
}

bool shipsim_client_wait_status(dds_entity_t reader, double timeout, shipsim_station_link *link,
                                shipsim_SimulationStatus *out)
{
  const double end = shipsim_client_now() + timeout;
  bool have = false;
  memset(out, 0, sizeof *out);
  do {
    if (shipsim_client_take_status(reader, out, &have))
      return true;
    if (link != NULL)
      shipsim_station_link_heartbeat(link, 0, false);
    shipsim_client_sleep(0.01);
  } while (shipsim_client_now() < end);
  return false;
}

bool shipsim_client_wait_matched(dds_entity_t writer, double timeout, shipsim_station_link *link)
{
  const double end = shipsim_client_now() + timeout;
  do {
    dds_publication_matched_status_t status;
    if (dds_get_publication_matched_status(writer, &status) == DDS_RETCODE_OK &&
        status.current_count > 0)
      return true;
    if (link != NULL)
      shipsim_station_link_heartbeat(link, 0, false);
    shipsim_client_sleep(0.005);
  } while (shipsim_client_now() < end);
  return false;
}

static void copy(char *dst, size_t size, const char *src)
{
  snprintf(dst, size, "%s", src != NULL ? src : "");
}

shipsim_client_answer shipsim_client_command(shipsim_station_link *link, dds_entity_t writer,
                                             const void *sample, uint64_t command_id,
                                             double timeout,
                                             void (*on_other)(const shipsim_Event *, void *),
                                             void *context)
{
  shipsim_client_answer a;
  memset(&a, 0, sizeof a);
  if (dds_write(writer, sample) < 0) {
    snprintf(a.text, sizeof a.text, "the command could not be written");
    return a;
  }
  shipsim_Event e;
  if (!shipsim_station_link_wait_answer(link, command_id, timeout, &e, on_other, context)) {
    snprintf(a.text, sizeof a.text, "no answer from the server within %g s", timeout);
    return a;
  }
  a.answered = true;
  a.applied = e.kind == shipsim_EVENT_ACK;
  copy(a.code, sizeof a.code, e.code);
  copy(a.field, sizeof a.field, e.field);
  copy(a.text, sizeof a.text, e.text);
  shipsim_Event_free(&e, DDS_FREE_CONTENTS);
  return a;
}

void shipsim_client_answer_format(const shipsim_client_answer *a, char *buffer, unsigned size)
{
  if (!a->answered)
    snprintf(buffer, size, "%s", a->text);
  else if (a->applied)
    snprintf(buffer, size, "ACK %s: %s", a->code, a->text);
  else if (a->field[0] != '\0')
    snprintf(buffer, size, "REFUSED %s (%s): %s", a->code, a->field, a->text);
  else
    snprintf(buffer, size, "REFUSED %s: %s", a->code, a->text);
}
