/*
 * shipsim-instructor — the instructor's station: one verb per run (pause, resume, step,
 * time-scale, reset, load, wind, current, sea, fault, grant, revoke, override, release),
 * answered by the server with an event that is printed; `stations` lists who is there;
 * `watch` is a live status view (instructor_watch.c). See docs/instructor.md.
 *
 *   shipsim-instructor [options] VERB [ARGS]
 *
 * The station announces itself (role "instructor": it has the instructor's rights), waits
 * for the server's "joined" notice, sends the verb, waits for the answer and exits with 0
 * if it was applied, 1 if it was refused or nothing answered, 2 for bad usage.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_dds.h"
#include "client_options.h"
#include "client_session.h"
#include "client_station.h"
#include "instructor.h"
#include "instructor_watch.h"
#include "shipsim/topics.h"

static const char *program = "shipsim-instructor";

typedef struct options {
  shipsim_common_options common;
  double wait_s;            /* for the server, the joined notice */
  double answer_s;          /* for the answer to the verb */
  bool hold;                /* override: keep the group until Ctrl-C */
  int verb_index;
  int argc;                 /* argc without a --hold after the verb */
} options;

static void usage(void)
{
  printf("usage: shipsim-instructor [options] VERB [ARGS]\n"
         "The instructor's station: runs the exercise and watches it. Every verb is\n"
         "answered by the server, the answer is printed, and the exit status is 0 if it\n"
         "was applied, 1 if it was refused or not answered, 2 for bad usage.\n\n"
         "Verbs:\n%s\nOptions:\n"
         "  --wait S            wait up to S s for the server and its welcome (default 10)\n"
         "  --answer-timeout S  wait up to S s for the answer to the verb (default 5)\n"
         "  --hold              with override: stay, holding the group (the trainee cannot\n"
         "                      take it) until Ctrl-C, then give it back\n%s",
         instructor_verbs_help, shipsim_common_options_help());
}

static void parse(options *o, int argc, char **argv, char *id, unsigned id_size)
{
  shipsim_common_options_init(&o->common, "instructor", id, id_size);
  o->wait_s = 10.0;
  o->answer_s = 5.0;
  o->hold = false;
  o->argc = argc;
  o->verb_index = argc;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage();
      exit(SHIPSIM_EXIT_OK);
    }
    if (shipsim_common_option(&o->common, program, argc, argv, &i))
      continue;
    if (strcmp(a, "--wait") == 0) {
      o->wait_s = shipsim_parse_double(program, a, shipsim_option_value(program, argc, argv, &i),
                                       0.1, 3600.0);
    } else if (strcmp(a, "--hold") == 0) {
      o->hold = true;
    } else if (strcmp(a, "--answer-timeout") == 0) {
      o->answer_s = shipsim_parse_double(program, a,
                                         shipsim_option_value(program, argc, argv, &i), 0.1, 600);
    } else if (a[0] == '-' && a[1] == '-') {
      fprintf(stderr, "%s: unknown option '%s' (see --help)\n", program, a);
      exit(SHIPSIM_EXIT_USAGE);
    } else {
      o->verb_index = i;
      /* --hold may also follow the verb (override steering --hold) */
      for (int k = i; k < argc; k++) {
        if (strcmp(argv[k], "--hold") != 0)
          continue;
        o->hold = true;
        for (int m = k; m + 1 < argc; m++)
          argv[m] = argv[m + 1];
        argc--;
        argv[argc] = NULL;
        k--;
      }
      o->argc = argc;
      return;
    }
  }
}

/* The SimulationControl of a verb (strings point into the verb / argv). */
static void simulation_sample(const instructor_verb *v, const char *station, const char *vessel,
                              uint64_t id, shipsim_SimulationControl *c, shipsim_SeaSystem *sea)
{
  memset(c, 0, sizeof *c);
  c->station_id = (char *)station;
  c->schema_version = shipsim_SCHEMA_VERSION;
  c->command_id = id;
  c->action = (shipsim_SimulationAction)v->action;
  c->step_count = v->step_count;
  c->time_scale = v->time_scale;
  c->scenario = (char *)v->scenario;
  c->environment.set_wind = v->set_wind;
  c->environment.wind_speed = v->wind_speed;
  c->environment.wind_direction = v->wind_direction;
  c->environment.set_current = v->set_current;
  c->environment.current_speed = v->current_speed;
  c->environment.current_direction = v->current_direction;
  c->environment.set_sea = v->set_sea;
  c->environment.ramp_time = v->ramp_time;
  if (v->set_sea) {
    memset(sea, 0, sizeof *sea);
    sea->spectrum = shipsim_SPECTRUM_JONSWAP;
    sea->hs = v->sea_hs;
    sea->tp = v->sea_tp;
    sea->direction = v->sea_direction;
    c->environment.sea._buffer = sea;
    c->environment.sea._length = c->environment.sea._maximum = 1;
  }
  c->fault.vessel_id = (char *)vessel;
  c->fault.kind = (shipsim_FaultKind)v->fault_kind;
  c->fault.target = v->fault_target;
  c->fault.value = v->fault_value;
}

/* Send one verb and print its answer. Returns the exit status. */
static int send_verb(const options *o, const instructor_verb *v, dds_entity_t participant,
                     shipsim_station_link *link, const char *vessel)
{
  const shipsim_topic *topic = v->kind == INSTRUCTOR_CONTROL ? &shipsim_topic_control_request
                                                             : &shipsim_topic_simulation_control;
  dds_entity_t writer = shipsim_writer_create(participant, topic);
  if (writer < 0) {
    fprintf(stderr, "%s: cannot create the %s writer\n", program, topic->name);
    return SHIPSIM_EXIT_FAILURE;
  }
  if (!shipsim_station_link_wait_joined(link, o->wait_s, NULL, NULL)) {
    fprintf(stderr, "%s: the server did not announce station '%s' within %g s\n", program,
            o->common.station_id, o->wait_s);
    return SHIPSIM_EXIT_FAILURE;
  }
  if (!shipsim_client_wait_matched(writer, o->wait_s, link)) {
    fprintf(stderr, "%s: the server does not read %s\n", program, topic->name);
    return SHIPSIM_EXIT_FAILURE;
  }
  const uint64_t id = shipsim_station_link_next_command_id(link);
  shipsim_client_answer a;
  if (v->kind == INSTRUCTOR_CONTROL) {
    shipsim_ControlRequest c = {.vessel_id = (char *)vessel,
                                .station_id = (char *)o->common.station_id,
                                .schema_version = shipsim_SCHEMA_VERSION,
                                .command_id = id,
                                .action = (shipsim_ControlAction)v->control_action,
                                .group = (char *)v->group,
                                .target_station = (char *)v->target_station};
    a = shipsim_client_command(link, writer, &c, id, o->answer_s, NULL, NULL);
  } else {
    shipsim_SimulationControl c;
    shipsim_SeaSystem sea;
    simulation_sample(v, o->common.station_id, vessel, id, &c, &sea);
    a = shipsim_client_command(link, writer, &c, id, o->answer_s, NULL, NULL);
  }
  char text[400];
  shipsim_client_answer_format(&a, text, sizeof text);
  printf("%s: %s\n", v->word, text);
  return a.answered && a.applied ? SHIPSIM_EXIT_OK : SHIPSIM_EXIT_FAILURE;
}

/* After an override with --hold: stay a live station (heartbeats), so the group stays this
 * station's, until Ctrl-C or SIGTERM; leaving then gives it back (the server frees what a
 * station that leaves holds, with the orders in force kept). */
static void hold_until_stopped(shipsim_station_link *link, const instructor_verb *v,
                               const char *vessel, volatile int *stop)
{
  printf("holding %s of %s: Ctrl-C gives it back\n", v->group, vessel);
  fflush(stdout);
  while (!*stop) {
    shipsim_station_link_heartbeat(link, 0, false);
    shipsim_client_sleep(0.1);
  }
  printf("giving back %s of %s\n", v->group, vessel);
}

int main(int argc, char **argv)
{
  options o;
  char id[128];
  parse(&o, argc, argv, id, sizeof id);
  instructor_verb verb;
  char error[256];
  if (instructor_parse(o.argc - o.verb_index, argv + o.verb_index, &verb, error, sizeof error) <
      0) {
    fprintf(stderr, "%s: %s\n", program, error);
    return SHIPSIM_EXIT_USAGE;
  }
  if (o.hold && !(verb.kind == INSTRUCTOR_CONTROL &&
                  verb.control_action == shipsim_CONTROL_OVERRIDE)) {
    fprintf(stderr, "%s: --hold goes with override\n", program);
    return SHIPSIM_EXIT_USAGE;
  }
  volatile int *stop = shipsim_client_install_signals();
  dds_entity_t participant = shipsim_client_participant(o.common.domain, o.common.dds_config);
  if (participant < 0)
    return SHIPSIM_EXIT_FAILURE;
  int status = SHIPSIM_EXIT_FAILURE;
  dds_entity_t status_reader =
      shipsim_reader_create(participant, &shipsim_topic_simulation_status, NULL);
  shipsim_station_link *link = shipsim_station_link_create(
      participant, o.common.station_id, "instructor",
      o.common.vessel_id != NULL ? o.common.vessel_id : "", false);
  shipsim_SimulationStatus server;
  bool have_server = false;
  if (status_reader < 0 || link == NULL) {
    fprintf(stderr, "%s: cannot create the DDS entities\n", program);
    goto done;
  }
  have_server = shipsim_client_wait_status(status_reader, o.wait_s, link, &server);
  if (!have_server) {
    fprintf(stderr, "%s: no shipsim server on domain %d within %g s (is shipsim-server running "
            "on this domain with the same DDS profile?)\n",
            program, o.common.domain, o.wait_s);
    goto done;
  }
  const char *vessel = o.common.vessel_id != NULL ? o.common.vessel_id : server.own_vessel_id;
  switch (verb.kind) {
  case INSTRUCTOR_SIMULATION:
  case INSTRUCTOR_CONTROL:
    status = send_verb(&o, &verb, participant, link, vessel);
    if (status == SHIPSIM_EXIT_OK && o.hold)
      hold_until_stopped(link, &verb, vessel, stop);
    break;
  case INSTRUCTOR_STATIONS:
    status = instructor_stations(participant, link, status_reader, &server);
    break;
  case INSTRUCTOR_WATCH:
    status = instructor_watch(participant, link, status_reader, &server, verb.once, stop);
    break;
  }
done:
  if (have_server)
    shipsim_SimulationStatus_free(&server, DDS_FREE_CONTENTS);
  shipsim_station_link_destroy(&link);
  dds_delete(participant);
  return status;
}
