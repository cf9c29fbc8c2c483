/*
 * dp_station_main.c — `shipsim-dp [run]`: the DP console as a station of a session (the
 * DDS side of shipsim-dp; the algorithms are the pure modules of shipsim/dp_*.h).
 *
 * Start-up: learn the own ship from SimulationStatus (or --vessel), its thrusters from
 * VesselDescription (and its mass and damping from --vessel-file, else estimates), join
 * with heartbeats, and ask for the "propulsors" group with a ControlRequest (the authority
 * rule of idl/README.md: the answer is an Event; ControlAuthority says who holds what).
 * Then, for every VesselState of the vessel (every tick):
 *   sensor samples (GnssPosition, GyroHeading, MotionReference, WindSensor) -> console;
 *   thruster feedback (VesselState.propulsors) -> console;
 *   every 0.1 s of simulation time: a console step, and its orders on ThrusterCommand;
 *   lockstep: StepAck after the orders.
 * Scheduled and typed commands use the line protocol (shipsim/dp_protocol.h): from the
 * ncurses view's prompt and keys, or from stdin with --no-view. The server is counted as
 * silent when no VesselState has come for 1 s of wall time (alarm server_lost).
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "client_dds.h"
#include "client_options.h"
#include "client_station.h"
#include "dp_commands.h"
#include "dp_view.h"
#include "shipsim/config.h"
#include "shipsim/dp_protocol.h"
#include "shipsim/topics.h"

#define PROGRAM "shipsim-dp"
#define CONTROL_PERIOD_NS 100000000LL
#define SERVER_SILENCE_S 1.0
#define MAX_SCHEDULED 128
#define BATCH 16

typedef struct station {
  shipsim_common_options common;
  char id_buffer[96];
  bool lockstep, view, quiet;
  const char *vessel_file;
  double duration, wait, status_period;
  const char *initial[16];
  unsigned initial_count;

  dds_entity_t participant, waitset, state_condition;
  dds_entity_t state_reader, description_reader, status_reader, authority_reader;
  dds_entity_t sensor_readers[4];
  dds_entity_t thruster_writer, control_writer, event_writer;
  uint64_t event_id;
  shipsim_station_link *link;

  char vessel_id[64];
  char clock[64];
  char authority[96];
  bool may_command;
  char last_reply[256];
  shipsim_dp_console console;
  bool have_model;
  shipsim_vessel_config *vessel_file_config;

  int64_t last_time_ns, next_control_ns, next_status_ns;
  uint64_t last_step;
  bool have_state;
  double last_state_wall;
  unsigned refusals_shown;
  shipsim_dp_command scheduled[MAX_SCHEDULED];
  unsigned scheduled_count;
  bool stdin_open, quit;
} station;

static const char usage[] =
    "usage: shipsim-dp [run] [options]\n"
    "       shipsim-dp bench --help | shipsim-dp tune --help\n"
    "The DP console: holds the vessel's position and heading with its thrusters from the\n"
    "server's sensors, with an operator view (ncurses) or a line protocol on stdin.\n"
    "\n"
    "  --vessel-file NAME|FILE  the vessel's file, for its mass and damping (default:\n"
    "                           estimates from VesselDescription)\n"
    "  --lockstep               take part in a lockstep server's steps\n"
    "  --no-view                no ncurses view: commands on stdin, replies and alarms on\n"
    "                           stdout (the default when stdout is not a terminal)\n"
    "  --command LINE           a line-protocol command to run at start (may repeat),\n"
    "                           e.g. --command 'mode auto-position' --command 'at 100 move 10 0'\n"
    "  --status-period S        print a status JSON line every S s of simulation time\n"
    "  --duration S             leave after S s of simulation time\n"
    "  --wait S                 how long to wait for the server (default 10)\n"
    "  --quiet                  no replies, only errors and alarms\n"
    "Line protocol: docs/dp.md. Exit 0, 1 (no server, DDS failure), 2 (bad usage).\n";

/* ---- start-up ------------------------------------------------------------------------ */

static void parse(station *s, int argc, char **argv)
{
  shipsim_common_options_init(&s->common, "dp", s->id_buffer, sizeof s->id_buffer);
  s->view = isatty(STDOUT_FILENO) && isatty(STDIN_FILENO);
  s->wait = 10.0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0) {
      printf("%s\n%s", usage, shipsim_common_options_help());
      exit(SHIPSIM_EXIT_OK);
    } else if (shipsim_common_option(&s->common, PROGRAM, argc, argv, &i)) {
      continue;
    } else if (strcmp(a, "--vessel-file") == 0) {
      s->vessel_file = shipsim_option_value(PROGRAM, argc, argv, &i);
    } else if (strcmp(a, "--lockstep") == 0) {
      s->lockstep = true;
    } else if (strcmp(a, "--no-view") == 0) {
      s->view = false;
    } else if (strcmp(a, "--quiet") == 0) {
      s->quiet = true;
    } else if (strcmp(a, "--command") == 0) {
      if (s->initial_count == 16) {
        fprintf(stderr, "%s: at most 16 --command options\n", PROGRAM);
        exit(SHIPSIM_EXIT_USAGE);
      }
      s->initial[s->initial_count++] = shipsim_option_value(PROGRAM, argc, argv, &i);
    } else if (strcmp(a, "--status-period") == 0) {
      s->status_period = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0.1, 3600);
    } else if (strcmp(a, "--duration") == 0) {
      s->duration = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0.1, 1e7);
    } else if (strcmp(a, "--wait") == 0) {
      s->wait = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0.1, 3600);
    } else {
      fprintf(stderr, "%s: unknown option '%s' (see --help)\n", PROGRAM, a);
      exit(SHIPSIM_EXIT_USAGE);
    }
  }
  for (unsigned k = 0; k < s->initial_count; k++) {
    shipsim_dp_command cmd;
    char error[160];
    if (shipsim_dp_command_parse(s->initial[k], &cmd, error, sizeof error) != SHIPSIM_OK) {
      fprintf(stderr, "%s: --command '%s': %s\n", PROGRAM, s->initial[k], error);
      exit(SHIPSIM_EXIT_USAGE);
    }
  }
}

static dds_entity_t reader(station *s, const shipsim_topic *topic)
{
  return shipsim_reader_create(s->participant, topic, NULL);
}

static int open_dds(station *s)
{
  s->participant = shipsim_client_participant(s->common.domain, s->common.dds_config);
  if (s->participant < 0)
    return -1;
  s->state_reader = reader(s, &shipsim_topic_vessel_state);
  s->description_reader = reader(s, &shipsim_topic_vessel_description);
  s->status_reader = reader(s, &shipsim_topic_simulation_status);
  s->authority_reader = reader(s, &shipsim_topic_control_authority);
  s->sensor_readers[0] = reader(s, &shipsim_topic_gnss);
  s->sensor_readers[1] = reader(s, &shipsim_topic_gyro);
  s->sensor_readers[2] = reader(s, &shipsim_topic_mru);
  s->sensor_readers[3] = reader(s, &shipsim_topic_wind_sensor);
  s->thruster_writer = shipsim_writer_create(s->participant, &shipsim_topic_thruster_command);
  s->control_writer = shipsim_writer_create(s->participant, &shipsim_topic_control_request);
  s->event_writer = shipsim_writer_create(s->participant, &shipsim_topic_event);
  s->waitset = dds_create_waitset(s->participant);
  if (s->state_reader < 0 || s->description_reader < 0 || s->status_reader < 0 ||
      s->authority_reader < 0 || s->sensor_readers[0] < 0 || s->sensor_readers[1] < 0 ||
      s->sensor_readers[2] < 0 || s->sensor_readers[3] < 0 || s->thruster_writer < 0 ||
      s->control_writer < 0 || s->event_writer < 0 || s->waitset < 0) {
    fprintf(stderr, "%s: cannot create the DDS readers and writers\n", PROGRAM);
    return -1;
  }
  s->state_condition = dds_create_readcondition(s->state_reader, DDS_ANY_STATE);
  if (s->state_condition < 0 || dds_waitset_attach(s->waitset, s->state_condition, 0) < 0)
    return -1;
  return 0;
}

static bool same(const char *a, const char *b)
{
  return a != NULL && b != NULL && strcmp(a, b) == 0;
}

/* Wait for the server's status (own ship, clock). */
static bool find_server(station *s)
{
  const double end = shipsim_client_now() + s->wait;
  while (shipsim_client_now() < end) {
    shipsim_SimulationStatus st;
    memset(&st, 0, sizeof st);
    void *samples[1] = {&st};
    dds_sample_info_t info;
    if (dds_read(s->status_reader, samples, &info, 1, 1) > 0 && info.valid_data) {
      static const char *const clocks[] = {"realtime", "scaled", "fast", "lockstep"};
      snprintf(s->clock, sizeof s->clock, "%s", (unsigned)st.clock < 4 ? clocks[st.clock] : "?");
      if (s->common.vessel_id == NULL)
        snprintf(s->vessel_id, sizeof s->vessel_id, "%s", st.own_vessel_id);
      else
        snprintf(s->vessel_id, sizeof s->vessel_id, "%s", s->common.vessel_id);
      shipsim_SimulationStatus_free(&st, DDS_FREE_CONTENTS);
      return true;
    }
    shipsim_client_sleep(0.02);
  }
  return false;
}

static shipsim_dp_thruster_kind kind_of(shipsim_PropulsorKind k)
{
  switch (k) {
  case shipsim_PROPULSOR_TUNNEL: return SHIPSIM_DP_TUNNEL;
  case shipsim_PROPULSOR_AZIMUTH:
  case shipsim_PROPULSOR_POD: return SHIPSIM_DP_AZIMUTH;
  case shipsim_PROPULSOR_SHAFT: break;
  }
  return SHIPSIM_DP_FIXED;
}

/* The console's model: thrusters from the description, M and D from the vessel file. */
static int build_model(station *s, const shipsim_VesselDescription *d, shipsim_dp_model *m)
{
  memset(m, 0, sizeof *m);
  if (s->vessel_file_config != NULL) {
    if (shipsim_dp_model_from_vessel(s->vessel_file_config, m) != SHIPSIM_OK ||
        m->thruster_count != d->propulsors._length) {
      fprintf(stderr, "%s: --vessel-file '%s' has %u thrusters, vessel '%s' has %u\n", PROGRAM,
              s->vessel_file, m->thruster_count, s->vessel_id, d->propulsors._length);
      return -1;
    }
    return 0;
  }
  shipsim_dp_model_estimate(d->mass, d->length, d->beam, m);
  shipsim_vessel_config guess;
  memset(&guess, 0, sizeof guess);
  guess.particulars.length = d->length;
  shipsim_sensors_config sensors;
  shipsim_sensors_config_defaults(&sensors, &guess);
  memcpy(m->gnss_antenna, sensors.sensors[SHIPSIM_SENSOR_GNSS][0].position, sizeof m->gnss_antenna);
  for (uint32_t j = 0; j < d->propulsors._length && j < SHIPSIM_DP_MAX_THRUSTERS; j++) {
    const shipsim_PropulsorDescription *p = &d->propulsors._buffer[j];
    shipsim_dp_thruster *t = &m->thrusters[j];
    snprintf(t->name, sizeof t->name, "%s", p->name != NULL ? p->name : "thruster");
    t->kind = kind_of(p->kind);
    t->x = p->position.x;
    t->y = p->position.y;
    t->max_rpm = p->max_rpm;
    t->min_rpm = p->min_rpm;
    t->max_thrust = p->max_thrust;
    t->thrust_coefficient = p->max_rpm > 0.0 ? p->max_thrust / (p->max_rpm * p->max_rpm) : 0.0;
    t->min_thrust = t->kind == SHIPSIM_DP_AZIMUTH ? 0.0 : shipsim_dp_rpm_to_thrust(t, p->min_rpm);
    t->min_azimuth = p->min_azimuth;
    t->max_azimuth = p->max_azimuth;
    t->max_azimuth_rate = p->max_azimuth_rate;
    t->available = true;
    m->thruster_count = j + 1;
  }
  shipsim_dp_model_add_zones(m);
  return m->thruster_count > 0 ? 0 : -1;
}

static bool find_description(station *s)
{
  const double end = shipsim_client_now() + s->wait;
  while (shipsim_client_now() < end) {
    void *samples[BATCH] = {NULL};
    dds_sample_info_t infos[BATCH];
    dds_return_t n = dds_read(s->description_reader, samples, infos, BATCH, BATCH);
    bool found = false;
    for (dds_return_t i = 0; i < n && !found; i++) {
      const shipsim_VesselDescription *d = samples[i];
      if (!infos[i].valid_data || !same(d->vessel_id, s->vessel_id))
        continue;
      shipsim_dp_model model;
      if (build_model(s, d, &model) != 0) {
        dds_return_loan(s->description_reader, samples, n);
        return false;
      }
      shipsim_dp_console_init(&s->console, &model, NULL, NULL, NULL, NULL);
      s->have_model = true;
      found = true;
    }
    if (n > 0)
      dds_return_loan(s->description_reader, samples, n);
    if (found)
      return true;
    shipsim_client_sleep(0.02);
  }
  fprintf(stderr, "%s: no VesselDescription of '%s' within %.0f s\n", PROGRAM, s->vessel_id, s->wait);
  return false;
}

static void say(station *s, const char *format, ...) __attribute__((format(printf, 2, 3)));

static void say(station *s, const char *format, ...)
{
  va_list ap;
  va_start(ap, format);
  vsnprintf(s->last_reply, sizeof s->last_reply, format, ap);
  va_end(ap);
  if (!s->view) {
    printf("%.2f %s\n", (double)s->last_time_ns * 1e-9, s->last_reply);
    fflush(stdout);
  }
}

/* Write a ControlRequest for the "propulsors" group; returns its command id. */
static uint64_t control_request(station *s, shipsim_ControlAction action)
{
  shipsim_ControlRequest r;
  memset(&r, 0, sizeof r);
  r.vessel_id = s->vessel_id;
  r.station_id = (char *)s->common.station_id;
  r.schema_version = shipsim_SCHEMA_VERSION;
  r.command_id = shipsim_station_link_next_command_id(s->link);
  r.action = action;
  r.group = "propulsors";
  r.target_station = "";
  dds_write(s->control_writer, &r);
  return r.command_id;
}

static void request_control(station *s)
{
  const uint64_t id = control_request(s, shipsim_CONTROL_REQUEST);
  shipsim_Event answer;
  if (!shipsim_station_link_wait_answer(s->link, id, 5.0, &answer, NULL, NULL)) {
    snprintf(s->authority, sizeof s->authority, "no answer to the control request");
    s->may_command = true; /* an older server that does not answer still takes commands */
    return;
  }
  s->may_command = answer.kind == shipsim_EVENT_ACK;
  shipsim_dp_console_command(&s->console, s->may_command);
  snprintf(s->authority, sizeof s->authority, "%s (%s)", s->may_command ? "propulsors" : "refused",
           answer.code != NULL ? answer.code : "");
  say(s, "control request: %s %s: %s", s->may_command ? "ACK" : "REFUSED",
      answer.code != NULL ? answer.code : "", answer.text != NULL ? answer.text : "");
  shipsim_Event_free(&answer, DDS_FREE_CONTENTS);
}

/* ControlAuthority: does another station hold our vessel's thrusters? */
static void read_authority(station *s)
{
  void *samples[BATCH] = {NULL};
  dds_sample_info_t infos[BATCH];
  dds_return_t n = dds_take(s->authority_reader, samples, infos, BATCH, BATCH);
  for (dds_return_t i = 0; i < n; i++) {
    const shipsim_ControlAuthority *a = samples[i];
    if (!infos[i].valid_data || !same(a->vessel_id, s->vessel_id))
      continue;
    /* in command only while every propulsor group is this station's: a free group is
     * not (the server refuses orders for it: ask first, docs/authority.md) */
    unsigned groups = 0, mine = 0;
    const char *other = NULL;
    for (uint32_t k = 0; k < a->holders._length; k++) {
      const shipsim_AuthorityHolder *h = &a->holders._buffer[k];
      if (h->group == NULL || strncmp(h->group, "propulsor", 9) != 0)
        continue;
      groups++;
      if (same(h->station_id, s->common.station_id))
        mine++;
      else if (other == NULL)
        other = h->station_id != NULL && h->station_id[0] != '\0' ? h->station_id : "nobody";
    }
    if (groups == 0)
      continue;
    s->may_command = mine == groups;
    if (s->may_command)
      snprintf(s->authority, sizeof s->authority, "propulsors (this station)");
    else
      snprintf(s->authority, sizeof s->authority, "%s holds propulsors ('control' asks)",
               other != NULL ? other : "nobody");
    shipsim_dp_console_command(&s->console, s->may_command);
  }
  if (n > 0)
    dds_return_loan(s->authority_reader, samples, n);
}

/* ---- per tick ------------------------------------------------------------------------ */

static void take_sensors(station *s)
{
  for (int k = 0; k < 4; k++) {
    for (;;) {
      void *samples[BATCH] = {NULL};
      dds_sample_info_t infos[BATCH];
      dds_return_t n = dds_take(s->sensor_readers[k], samples, infos, BATCH, BATCH);
      if (n <= 0)
        break;
      for (dds_return_t i = 0; i < n; i++) {
        if (!infos[i].valid_data)
          continue;
        if (k == 0) {
          const shipsim_GnssPosition *g = samples[i];
          if (same(g->vessel_id, s->vessel_id))
            shipsim_dp_console_gnss(&s->console, (double)g->sim_time_ns * 1e-9,
                                    (shipsim_sensor_quality)g->quality, g->north, g->east);
        } else if (k == 1) {
          const shipsim_GyroHeading *g = samples[i];
          if (same(g->vessel_id, s->vessel_id))
            shipsim_dp_console_gyro(&s->console, (double)g->sim_time_ns * 1e-9,
                                    (shipsim_sensor_quality)g->quality, g->heading, g->rate_of_turn);
        } else if (k == 2) {
          const shipsim_MotionReference *m = samples[i];
          if (same(m->vessel_id, s->vessel_id))
            shipsim_dp_console_mru(&s->console, (double)m->sim_time_ns * 1e-9,
                                   (shipsim_sensor_quality)m->quality, m->roll, m->pitch);
        } else {
          const shipsim_WindSensor *w = samples[i];
          if (same(w->vessel_id, s->vessel_id))
            shipsim_dp_console_wind(&s->console, (double)w->sim_time_ns * 1e-9,
                                    (shipsim_sensor_quality)w->quality, w->apparent_speed,
                                    w->apparent_direction);
        }
      }
      dds_return_loan(s->sensor_readers[k], samples, n);
      if (n < BATCH)
        break;
    }
  }
}

static void send_orders(station *s, const shipsim_dp_orders *o)
{
  if (!o->command || !s->may_command)
    return;
  shipsim_PropulsorOrder orders[SHIPSIM_DP_MAX_THRUSTERS];
  for (unsigned j = 0; j < o->count; j++) {
    const bool turns = s->console.model.thrusters[j].kind == SHIPSIM_DP_AZIMUTH;
    orders[j] = (shipsim_PropulsorOrder){.propulsor = j, .rpm = o->rpm[j], .pitch_ratio = 0.0,
                                         .azimuth = turns ? o->azimuth[j] : 0.0};
  }
  shipsim_ThrusterCommand c;
  memset(&c, 0, sizeof c);
  c.vessel_id = s->vessel_id;
  c.station_id = (char *)s->common.station_id;
  c.schema_version = shipsim_SCHEMA_VERSION;
  c.command_id = shipsim_station_link_next_command_id(s->link);
  c.sim_time_ns = s->last_time_ns;
  c.propulsors._buffer = orders;
  c.propulsors._length = c.propulsors._maximum = o->count;
  dds_write(s->thruster_writer, &c);
}

static void run_command(station *s, const shipsim_dp_command *cmd)
{
  char reply[200] = "";
  switch (cmd->verb) {
  case SHIPSIM_DP_VERB_NONE:
    return;
  case SHIPSIM_DP_VERB_QUIT:
    s->quit = true;
    say(s, "quit");
    return;
  case SHIPSIM_DP_VERB_CONTROL:
    /* not waited for: ControlAuthority says when the thrusters are ours, a refusal comes
     * as an event (on_event) */
    control_request(s, shipsim_CONTROL_REQUEST);
    say(s, "ok control of the propulsors requested");
    return;
  case SHIPSIM_DP_VERB_STATUS: {
    char line[4096];
    shipsim_dp_status_json(&s->console, line, sizeof line);
    if (!s->view) {
      printf("%s\n", line);
      fflush(stdout);
    }
    return;
  }
  default:
    break;
  }
  int rc = shipsim_dp_command_apply(&s->console, cmd, reply, sizeof reply);
  if (rc == SHIPSIM_OK) {
    if (!s->quiet)
      say(s, "ok %s", reply);
  } else {
    say(s, "error %s", reply);
  }
}

static void accept_line(station *s, const char *line)
{
  shipsim_dp_command cmd;
  char error[200];
  if (shipsim_dp_command_parse(line, &cmd, error, sizeof error) != SHIPSIM_OK) {
    say(s, "error %s", error);
    return;
  }
  if (!cmd.scheduled) {
    run_command(s, &cmd);
    return;
  }
  if (s->scheduled_count == MAX_SCHEDULED) {
    say(s, "error at most %d scheduled commands", MAX_SCHEDULED);
    return;
  }
  /* keep the queue in time order (stable for equal times) */
  unsigned k = s->scheduled_count;
  while (k > 0 && s->scheduled[k - 1].at > cmd.at) {
    s->scheduled[k] = s->scheduled[k - 1];
    k--;
  }
  s->scheduled[k] = cmd;
  s->scheduled_count++;
}

static void run_due(station *s, double t)
{
  while (s->scheduled_count > 0 && s->scheduled[0].at <= t + 1e-9) {
    shipsim_dp_command cmd = s->scheduled[0];
    memmove(&s->scheduled[0], &s->scheduled[1], (s->scheduled_count - 1) * sizeof cmd);
    s->scheduled_count--;
    cmd.scheduled = false;
    run_command(s, &cmd);
  }
}

/*
 * A DP alarm on the Event topic, so that the instructor's watch, the helm's alarm banner
 * and a script see what the DP operator sees: source and station_id this station, code
 * "dp_" + the alarm's name (dp_position, dp_thruster_failed, ...), severity warning or
 * alarm (info when cleared, as the server's own clears are).
 */
static void publish_alarm(station *s, shipsim_dp_alarm alarm, bool active, bool is_alarm,
                          double time, const char *what)
{
  char code[48], text[200], station_id[96], none[1] = "";
  snprintf(code, sizeof code, "dp_%s", shipsim_dp_alarm_name(alarm));
  snprintf(station_id, sizeof station_id, "%s", s->common.station_id);
  snprintf(text, sizeof text, "DP %s", what);
  shipsim_Event e;
  memset(&e, 0, sizeof e);
  e.schema_version = shipsim_SCHEMA_VERSION;
  e.event_id = ++s->event_id;
  e.sim_time_ns = (int64_t)llround(time * 1e9);
  e.severity = !active ? shipsim_SEVERITY_INFO
               : is_alarm ? shipsim_SEVERITY_ALARM : shipsim_SEVERITY_WARNING;
  e.kind = active ? shipsim_EVENT_ALARM : shipsim_EVENT_ALARM_CLEARED;
  e.source = station_id;
  e.vessel_id = s->vessel_id;
  e.station_id = station_id;
  e.topic = none;
  e.field = none;
  e.code = code;
  e.text = text;
  dds_write(s->event_writer, &e);
}

/* On leaving: what this console still shows as raised is cleared for the others. */
static void clear_alarms_on_exit(station *s)
{
  for (unsigned a = 0; a < SHIPSIM_DP_ALARM_COUNT; a++)
    if (s->console.alarm_active[a])
      publish_alarm(s, (shipsim_dp_alarm)a, false, false, s->console.time,
                    "console closed: its alarms are no longer watched");
}

static void report_alarms(station *s)
{
  shipsim_dp_alarm_event e;
  while (shipsim_dp_console_take_event(&s->console, &e)) {
    publish_alarm(s, e.alarm, e.active, e.is_alarm, e.time, e.text);
    snprintf(s->last_reply, sizeof s->last_reply, "%s %s", e.is_alarm ? "ALARM" : "warning", e.text);
    if (!s->view) {
      printf("%.2f %s %s\n", e.time, e.is_alarm ? "ALARM" : "warning", e.text);
      fflush(stdout);
    }
  }
}

static void on_event(const shipsim_Event *e, void *context)
{
  station *s = context;
  if (e->kind == shipsim_EVENT_REFUSED && same(e->station_id, s->common.station_id) &&
      s->refusals_shown < 10) {
    s->refusals_shown++;
    say(s, "server refused command %llu: %s (%s)", (unsigned long long)e->command_id,
        e->code != NULL ? e->code : "", e->text != NULL ? e->text : "");
  }
}

/* One VesselState of our vessel. */
static void on_state(station *s, const shipsim_VesselState *st)
{
  if (s->have_state && st->step == s->last_step && st->sim_time_ns == s->last_time_ns)
    return; /* a keep-alive repeat while paused */
  if (s->have_state && st->sim_time_ns < s->last_time_ns) {
    /* the session was reset: start over at its new time */
    s->next_control_ns = 0;
  }
  s->have_state = true;
  s->last_step = st->step;
  s->last_time_ns = st->sim_time_ns;
  take_sensors(s);
  double rpm[SHIPSIM_DP_MAX_THRUSTERS], azimuth[SHIPSIM_DP_MAX_THRUSTERS];
  bool failed[SHIPSIM_DP_MAX_THRUSTERS];
  const unsigned n = st->propulsors._length < SHIPSIM_DP_MAX_THRUSTERS ? st->propulsors._length
                                                                       : SHIPSIM_DP_MAX_THRUSTERS;
  for (unsigned j = 0; j < n; j++) {
    rpm[j] = st->propulsors._buffer[j].rpm;
    azimuth[j] = st->propulsors._buffer[j].azimuth;
    failed[j] = st->propulsors._buffer[j].failed;
  }
  shipsim_dp_console_feedback(&s->console, n, rpm, azimuth, failed);
  const double t = (double)st->sim_time_ns * 1e-9;
  run_due(s, t);
  if (st->sim_time_ns >= s->next_control_ns) {
    const double dt = s->next_control_ns > 0 ? (double)CONTROL_PERIOD_NS * 1e-9 : 0.0;
    shipsim_dp_orders orders;
    shipsim_dp_console_step(&s->console, t, dt, &orders);
    send_orders(s, &orders);
    s->next_control_ns = (st->sim_time_ns / CONTROL_PERIOD_NS + 1) * CONTROL_PERIOD_NS;
    report_alarms(s);
  }
  if (s->status_period > 0.0 && st->sim_time_ns >= s->next_status_ns) {
    char line[4096];
    shipsim_dp_status_json(&s->console, line, sizeof line);
    printf("%s\n", line);
    fflush(stdout);
    s->next_status_ns = st->sim_time_ns + (int64_t)llround(s->status_period * 1e9);
  }
  if (s->lockstep)
    shipsim_station_link_ack_step(s->link, st->step, false);
}

static void take_states(station *s)
{
  for (;;) {
    void *samples[BATCH] = {NULL};
    dds_sample_info_t infos[BATCH];
    dds_return_t n = dds_take(s->state_reader, samples, infos, BATCH, BATCH);
    if (n <= 0)
      return;
    for (dds_return_t i = 0; i < n; i++) {
      const shipsim_VesselState *st = samples[i];
      if (infos[i].valid_data && same(st->vessel_id, s->vessel_id)) {
        on_state(s, st);
        s->last_state_wall = shipsim_client_now();
      }
    }
    dds_return_loan(s->state_reader, samples, n);
    if (n < BATCH)
      return;
  }
}

static void read_stdin(station *s)
{
  static char buffer[4096];
  static size_t used;
  struct pollfd p = {.fd = STDIN_FILENO, .events = POLLIN};
  while (s->stdin_open && poll(&p, 1, 0) > 0) {
    ssize_t n = read(STDIN_FILENO, buffer + used, sizeof buffer - 1 - used);
    if (n <= 0) {
      s->stdin_open = false; /* EOF: the station carries on */
      return;
    }
    used += (size_t)n;
    buffer[used] = '\0';
    char *start = buffer, *nl;
    while ((nl = strchr(start, '\n')) != NULL) {
      *nl = '\0';
      accept_line(s, start);
      start = nl + 1;
    }
    used = strlen(start);
    memmove(buffer, start, used + 1);
    if (used == sizeof buffer - 1)
      used = 0; /* a line longer than the buffer: dropped */
  }
}

static int run(station *s)
{
  volatile int *stop = shipsim_client_install_signals();
  s->stdin_open = !s->view;
  double last_draw = 0.0;
  s->last_state_wall = shipsim_client_now();
  while (!*stop && !s->quit) {
    dds_attach_t triggered[1];
    dds_waitset_wait(s->waitset, triggered, 1, DDS_MSECS(20));
    shipsim_station_link_take_events(s->link, on_event, s);
    read_authority(s);
    take_states(s);
    const double now = shipsim_client_now();
    const bool silent = now - s->last_state_wall > SERVER_SILENCE_S;
    if (silent != s->console.server_silent) {
      shipsim_dp_console_server(&s->console, silent);
      shipsim_dp_orders ignored;
      shipsim_dp_console_step(&s->console, s->console.time, 0.0, &ignored);
      report_alarms(s);
    }
    shipsim_station_link_heartbeat(s->link, s->last_time_ns, false);
    if (s->view) {
      char line[160];
      int k;
      while ((k = shipsim_dp_view_key(&s->console, line, sizeof line)) != 0) {
        if (k < 0)
          s->quit = true;
        else
          accept_line(s, line);
      }
      if (now - last_draw > 0.2) {
        shipsim_dp_view_info info = {.vessel_id = s->vessel_id, .station_id = s->common.station_id,
                                     .clock = s->clock, .authority = s->authority,
                                     .last_reply = s->last_reply, .lockstep = s->lockstep};
        shipsim_dp_view_draw(&s->console, &info);
        last_draw = now;
      }
    } else {
      read_stdin(s);
    }
    if (s->duration > 0.0 && (double)s->last_time_ns * 1e-9 >= s->duration)
      break;
  }
  return SHIPSIM_EXIT_OK;
}

int shipsim_dp_station_main(int argc, char **argv)
{
  static station s;
  memset(&s, 0, sizeof s);
  parse(&s, argc, argv);
  if (s.vessel_file != NULL) {
    char path[1024];
    s.vessel_file_config = shipsim_dp_load_vessel(PROGRAM, s.vessel_file, path, sizeof path);
    if (s.vessel_file_config == NULL)
      return SHIPSIM_EXIT_USAGE;
  }
  int rc = SHIPSIM_EXIT_FAILURE;
  if (open_dds(&s) != 0)
    goto done;
  if (!find_server(&s)) {
    fprintf(stderr, "%s: no shipsim server on domain %d within %.0f s\n", PROGRAM,
            s.common.domain, s.wait);
    goto done;
  }
  s.link = shipsim_station_link_create(s.participant, s.common.station_id, "dp", s.vessel_id,
                                       s.lockstep);
  if (s.link == NULL || !find_description(&s))
    goto done;
  if (!shipsim_station_link_wait_joined(s.link, 5.0, NULL, NULL)) {
    fprintf(stderr, "%s: the server did not announce station '%s'\n", PROGRAM, s.common.station_id);
    goto done;
  }
  request_control(&s);
  for (unsigned k = 0; k < s.initial_count; k++)
    accept_line(&s, s.initial[k]);
  if (s.view && shipsim_dp_view_open() != 0)
    s.view = false;
  rc = run(&s);
  shipsim_dp_view_close();
  clear_alarms_on_exit(&s);
  control_request(&s, shipsim_CONTROL_RELEASE);
done:
  shipsim_station_link_destroy(&s.link);
  if (s.participant > 0)
    dds_delete(s.participant);
  shipsim_config_free_vessel(&s.vessel_file_config);
  return rc;
}
