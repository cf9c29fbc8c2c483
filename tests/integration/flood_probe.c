/*
 * flood_probe — a misbehaving station: it joins a running server as station "flooder"
 * (role helm, without control) and writes HelmCommand (rudder 30 deg, increasing ids) at
 * --rate Hz for --seconds, then reads what the server says about it.
 *
 *   flood_probe --domain N [--rate 10000] [--seconds 3] [--check]
 *   flood_probe --domain N --keys K [--seconds 3] [--check]
 *
 * It prints what it sent and, from the server's SimulationStatus before and after, how
 * far the clock went against the wall clock, the refusal counters, the worst tick
 * lateness and overruns, and whether the own ship's rudder order moved. With --check it
 * exits 1 unless: it really flooded (at least half the rate), the server's clock kept
 * ticking (simulated time >= 0.8 x wall time, a realtime server), rate_limited refusals
 * grew, and the rudder order is as it was. For tests/integration (station_cli.sh flood)
 * and bench/flood_lateness.sh.
 *
 * With --keys K it floods keys instead of samples: once a second it writes a heartbeat
 * and a HelmCommand under each of K invented station ids ("junk-0" ...) from its one
 * participant, keeping them all alive for --seconds. --check then asks: the clock kept
 * ticking and the refusals of the invented ids were counted (station_cli.sh flood checks
 * meanwhile that a real console can still join and be obeyed, so the rudder may move).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "client_dds.h"
#include "client_options.h"
#include "client_session.h"
#include "probe_station.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

#define BATCH_PERIOD_S 0.001
#define STATIONS_PER_PARTICIPANT 16   /* the server admits as many per process (shipsim/session.h) */

static const char *program = "flood_probe";

typedef struct snapshot {
  double sim, wall;              /* s: the server's clocks in one status sample */
  unsigned long long refused, rate_limited, no_authority, overruns;
  double worst_lateness;
} snapshot;

static snapshot snap(const shipsim_SimulationStatus *s)
{
  return (snapshot){(double)s->sim_time_ns * 1e-9, s->wall_time,
                    (unsigned long long)s->commands_refused,
                    (unsigned long long)s->refused.rate_limited,
                    (unsigned long long)s->refused.no_authority,
                    (unsigned long long)s->overruns, s->worst_lateness};
}

/* The newest status after `after` wall seconds from now (statuses come at 1 Hz). */
static bool fresh_status(dds_entity_t reader, shipsim_station_link *link, double after,
                         snapshot *out)
{
  const double start = shipsim_client_now();
  shipsim_SimulationStatus s;
  while (shipsim_client_now() - start < after) {
    shipsim_station_link_heartbeat(link, 0, false);
    shipsim_client_sleep(0.01);
  }
  /* drop what is older, then wait for the next */
  if (shipsim_client_wait_status(reader, 0.0, link, &s))
    shipsim_SimulationStatus_free(&s, DDS_FREE_CONTENTS);
  if (!shipsim_client_wait_status(reader, 3.0, link, &s))
    return false;
  *out = snap(&s);
  shipsim_SimulationStatus_free(&s, DDS_FREE_CONTENTS);
  return true;
}

/* The own ship's rudder order from its newest VesselState. */
static bool rudder_order(dds_entity_t reader, const char *vessel, double *out)
{
  const double end = shipsim_client_now() + 3.0;
  bool have = false;
  do {
    shipsim_VesselState st;
    void *samples[1] = {&st};
    dds_sample_info_t info;
    memset(&st, 0, sizeof st);
    while (dds_take(reader, samples, &info, 1, 1) > 0) {
      if (info.valid_data && strcmp(st.vessel_id, vessel) == 0 && st.rudders._length > 0) {
        *out = st.rudders._buffer[0].order;
        have = true;
      }
      shipsim_VesselState_free(&st, DDS_FREE_CONTENTS);
      memset(&st, 0, sizeof st);
    }
    if (have)
      return true;
    shipsim_client_sleep(0.01);
  } while (shipsim_client_now() < end);
  return false;
}

/* Once a second, a heartbeat and a HelmCommand under each of `keys` invented station ids,
 * for `seconds`; the probe's own heartbeat in between. Returns the samples written. */
static unsigned long long flood_keys(probe_station *probe, const shipsim_HelmCommand *model,
                                     unsigned keys, double seconds)
{
  dds_entity_t heartbeat_writer =
      shipsim_writer_create(probe->participant, &shipsim_topic_station_heartbeat);
  if (heartbeat_writer < 0)
    return 0;
  unsigned long long sent = 0;
  const double start = shipsim_client_now();
  double next_round = start;
  char id[32], host[] = "flood_probe", role[] = "helm";
  while (shipsim_client_now() - start < seconds) {
    if (shipsim_client_now() >= next_round) {
      for (unsigned k = 0; k < keys; k++) {
        snprintf(id, sizeof id, "junk-%u", k);
        shipsim_StationHeartbeat hb;
        memset(&hb, 0, sizeof hb);
        hb.schema_version = shipsim_SCHEMA_VERSION;
        hb.station_id = id;
        hb.role = role;
        hb.vessel_id = model->vessel_id;
        hb.host = host;
        hb.pid = 1;
        hb.beat = (unsigned long long)(next_round - start) + 1;
        dds_write(heartbeat_writer, &hb);
        shipsim_HelmCommand c = *model;
        c.station_id = id;
        c.command_id = hb.beat;
        dds_write(probe->helm_writer, &c);
        sent += 2;
      }
      next_round += 1.0;
    }
    shipsim_station_link_heartbeat(probe->link, 0, false);
    shipsim_client_sleep(0.01);
  }
  return sent;
}

int main(int argc, char **argv)
{
  shipsim_common_options common;
  char id[128];
  shipsim_common_options_init(&common, "flooder", id, sizeof id);
  common.station_id = "flooder";
  double rate = 10000.0, seconds = 3.0;
  bool check = false;
  unsigned keys = 0;
  for (int i = 1; i < argc; i++) {
    if (shipsim_common_option(&common, program, argc, argv, &i))
      continue;
    if (strcmp(argv[i], "--rate") == 0)
      rate = shipsim_parse_double(program, "--rate", shipsim_option_value(program, argc, argv, &i),
                                  1.0, 1e6);
    else if (strcmp(argv[i], "--seconds") == 0)
      seconds = shipsim_parse_double(program, "--seconds",
                                     shipsim_option_value(program, argc, argv, &i), 0.1, 3600.0);
    else if (strcmp(argv[i], "--check") == 0)
      check = true;
    else if (strcmp(argv[i], "--keys") == 0)
      keys = (unsigned)shipsim_parse_double(program, "--keys",
                                            shipsim_option_value(program, argc, argv, &i), 1,
                                            100000);
    else {
      fprintf(stderr, "usage: %s --domain N [--rate HZ | --keys K] [--seconds S] [--check]\n",
              program);
      return SHIPSIM_EXIT_USAGE;
    }
  }
  probe_station probe;
  if (!probe_station_join(&probe, program, &common, false))
    return SHIPSIM_EXIT_FAILURE;
  shipsim_station_link *link = probe.link;
  dds_entity_t status_reader = probe.status_reader, state_reader = probe.state_reader;
  const char *vessel = probe.vessel;
  snapshot before, after;
  double order_before = 0.0, order_after = 0.0;
  if (!fresh_status(status_reader, link, 0.0, &before) ||
      !rudder_order(state_reader, vessel, &order_before)) {
    fprintf(stderr, "%s: no status or state from the server\n", program);
    return SHIPSIM_EXIT_FAILURE;
  }

  shipsim_HelmCommand c;
  probe_station_helm_command(&probe, &c);
  c.rudder_order = 30.0 * SHIPSIM_DEG;
  unsigned long long sent = 0;
  const double start = shipsim_client_now();
  double next = start;
  if (keys > 0) {
    sent = flood_keys(&probe, &c, keys, seconds);
    rate = (double)keys / seconds;   /* for the "it really flooded" check below */
  }
  while (keys == 0 && shipsim_client_now() - start < seconds) {
    /* every millisecond, the writes that are due: rate x elapsed in all */
    const unsigned long long due = (unsigned long long)((shipsim_client_now() - start) * rate);
    while (sent < due) {
      c.command_id = shipsim_station_link_next_command_id(link);
      dds_write(probe.helm_writer, &c);
      sent++;
    }
    shipsim_station_link_heartbeat(link, 0, false);
    next += BATCH_PERIOD_S;
    double pause = next - shipsim_client_now();
    if (pause > 0.0)
      shipsim_client_sleep(pause);
  }
  const double flood_wall = shipsim_client_now() - start;
  if (!fresh_status(status_reader, link, 0.2, &after) ||
      !rudder_order(state_reader, vessel, &order_after)) {
    fprintf(stderr, "%s: the server did not answer after the flood\n", program);
    return SHIPSIM_EXIT_FAILURE;
  }
  const double sim = after.sim - before.sim, wall = after.wall - before.wall;
  if (keys > 0)
    printf("flood: %llu heartbeats and HelmCommands under %u station ids in %.2f s from one "
           "participant\n", sent, keys, flood_wall);
  else
    printf("flood: %llu HelmCommand in %.2f s from one station (%.0f Hz)\n", sent, flood_wall,
           (double)sent / flood_wall);
  printf("server: %.2f s simulated in %.2f s of its wall time (ratio %.3f)\n", sim, wall,
         wall > 0.0 ? sim / wall : 0.0);
  printf("server: refusals +%llu (rate_limited +%llu, no_authority +%llu), overruns %llu -> %llu, "
         "worst lateness since start %.2f ms -> %.2f ms\n",
         after.refused - before.refused, after.rate_limited - before.rate_limited,
         after.no_authority - before.no_authority, before.overruns, after.overruns,
         before.worst_lateness * 1e3, after.worst_lateness * 1e3);
  printf("own ship's rudder order: %.3f deg before, %.3f deg after\n", order_before / SHIPSIM_DEG,
         order_after / SHIPSIM_DEG);
  probe_station_leave(&probe);
  if (!check)
    return SHIPSIM_EXIT_OK;
  bool ok = true;
  if ((double)sent < 0.5 * rate * seconds) {
    printf("FAIL: sent only %llu, not a flood of %.0f Hz\n", sent, rate);
    ok = false;
  }
  if (!(wall > 0.0 && sim >= 0.8 * wall)) {
    printf("FAIL: the clock did not keep ticking (%.2f s simulated in %.2f s)\n", sim, wall);
    ok = false;
  }
  if (keys == 0 && after.rate_limited <= before.rate_limited) {
    printf("FAIL: no rate_limited refusals counted\n");
    ok = false;
  }
  if (keys > 0 && after.refused - before.refused < keys - STATIONS_PER_PARTICIPANT) {
    printf("FAIL: %llu refusals counted for %u invented station ids\n",
           after.refused - before.refused, keys);
    ok = false;
  }
  if (keys == 0 && order_after != order_before) {
    printf("FAIL: the flood moved the rudder order\n");
    ok = false;
  }
  printf("%s\n", ok ? "flood: the clock kept ticking, the refusals were counted, the ship is unharmed"
                    : "flood: FAILED");
  return ok ? SHIPSIM_EXIT_OK : SHIPSIM_EXIT_FAILURE;
}
