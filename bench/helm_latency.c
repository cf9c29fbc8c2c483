/*
 * helm_latency — how long from a helm command being written to the first VesselState
 * that carries the new order. A figure for a person, not a test (bench/README in
 * bench/helm_latency.sh).
 *
 *   helm_latency --domain N [--count 1000] [--station bench-helm]
 *
 * Joins a running server as a helm station, takes steering, and COUNT times: waits a
 * pseudo-random 0..25 ms (so the orders fall at every phase of the tick), writes a
 * HelmCommand with a rudder order that differs from the one in force, and waits (on a
 * waitset) for the VesselState of the own ship whose rudders[0].order equals it. Both
 * times are CLOCK_MONOTONIC of this process. Prints the median, the 90th and 99th
 * percentiles and the largest, with the server's tick period for comparison: the order
 * is taken at the start of the next tick, so the median is about half a tick and the
 * 99th percentile a little under one tick, plus the step and the publication.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_dds.h"
#include "client_options.h"
#include "client_session.h"
#include "probe_station.h"
#include "shipsim/measure.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

static const char *program = "helm_latency";

/* Wait for the own ship's VesselState carrying `order`; returns the wall time it came. */
static double wait_for_order(dds_entity_t reader, dds_entity_t waitset, const char *vessel,
                             double order, double timeout, shipsim_station_link *link)
{
  const double end = shipsim_client_now() + timeout;
  for (;;) {
    shipsim_VesselState st;
    void *samples[1] = {&st};
    dds_sample_info_t info;
    memset(&st, 0, sizeof st);
    while (dds_take(reader, samples, &info, 1, 1) > 0) {
      const double now = shipsim_client_now();
      bool carries = info.valid_data && strcmp(st.vessel_id, vessel) == 0 &&
                     st.rudders._length > 0 && st.rudders._buffer[0].order == order;
      shipsim_VesselState_free(&st, DDS_FREE_CONTENTS);
      memset(&st, 0, sizeof st);
      if (carries)
        return now;
    }
    const double now = shipsim_client_now();
    if (now >= end)
      return -1.0;
    shipsim_station_link_heartbeat(link, 0, false);
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(20));
  }
}

int main(int argc, char **argv)
{
  shipsim_common_options common;
  char id[128];
  shipsim_common_options_init(&common, "bench-helm", id, sizeof id);
  unsigned count = 1000;
  for (int i = 1; i < argc; i++) {
    if (shipsim_common_option(&common, program, argc, argv, &i))
      continue;
    if (strcmp(argv[i], "--count") == 0) {
      count = (unsigned)shipsim_parse_long(program, "--count",
                                           shipsim_option_value(program, argc, argv, &i), 10,
                                           1000000);
    } else {
      fprintf(stderr, "usage: %s --domain N [--count N]\n", program);
      return SHIPSIM_EXIT_USAGE;
    }
  }
  probe_station probe;
  if (!probe_station_join(&probe, program, &common, true))
    return SHIPSIM_EXIT_FAILURE;
  shipsim_station_link *link = probe.link;
  const char *vessel = probe.vessel;
  const double tick = probe.tick_period;
  dds_entity_t waitset = dds_create_waitset(probe.participant);
  if (waitset < 0) {
    fprintf(stderr, "%s: no server on domain %d\n", program, common.domain);
    return SHIPSIM_EXIT_FAILURE;
  }
  dds_waitset_attach(waitset, dds_create_readcondition(probe.state_reader, DDS_ANY_STATE), 0);
  uint64_t request_id = shipsim_station_link_next_command_id(link);
  shipsim_ControlRequest r = {.vessel_id = probe.vessel, .station_id = (char *)common.station_id,
                              .schema_version = shipsim_SCHEMA_VERSION,
                              .command_id = request_id, .action = shipsim_CONTROL_REQUEST,
                              .group = "steering", .target_station = ""};
  shipsim_client_answer a =
      shipsim_client_command(link, probe.control_writer, &r, request_id, 5.0, NULL, NULL);
  if (!a.applied) {
    fprintf(stderr, "%s: no control of steering: %s\n", program, a.text);
    return SHIPSIM_EXIT_FAILURE;
  }
  double *latency = calloc(count, sizeof *latency);
  if (latency == NULL)
    return SHIPSIM_EXIT_FAILURE;
  unsigned done = 0, lost = 0;
  unsigned seed = 12345u;
  shipsim_HelmCommand c;
  probe_station_helm_command(&probe, &c);
  for (unsigned k = 0; k < count; k++) {
    seed = seed * 1103515245u + 12345u;
    shipsim_client_sleep((double)(seed >> 16 & 0x7fff) / 32768.0 * 0.025);
    shipsim_station_link_take_events(link, NULL, NULL); /* the ACKs of earlier orders */
    c.command_id = shipsim_station_link_next_command_id(link);
    c.rudder_order = ((double)(k % 20) - 9.5) * SHIPSIM_DEG; /* never the one before */
    const double written = shipsim_client_now();
    dds_write(probe.helm_writer, &c);
    const double seen =
        wait_for_order(probe.state_reader, waitset, vessel, c.rudder_order, 2.0, link);
    if (seen < 0.0) {
      lost++;
      continue;
    }
    latency[done++] = seen - written;
  }
  if (done == 0) {
    fprintf(stderr, "%s: no order ever showed in VesselState\n", program);
    return SHIPSIM_EXIT_FAILURE;
  }
  const double median = shipsim_percentile(latency, done, 0.5);
  const double p90 = shipsim_percentile(latency, done, 0.9);
  const double p99 = shipsim_percentile(latency, done, 0.99);
  const double max = shipsim_percentile(latency, done, 1.0);
  printf("helm command -> first VesselState carrying it, %u orders (%u not seen within 2 s), "
         "tick %.1f ms:\n", done, lost, tick * 1e3);
  printf("  median %.2f ms   p90 %.2f ms   p99 %.2f ms   max %.2f ms   (target p99 <= one tick "
         "+ 1 ms = %.1f ms: %s)\n",
         median * 1e3, p90 * 1e3, p99 * 1e3, max * 1e3, (tick + 0.001) * 1e3,
         p99 <= tick + 0.001 ? "met" : "NOT met");
  free(latency);
  probe_station_leave(&probe);
  return SHIPSIM_EXIT_OK;
}
