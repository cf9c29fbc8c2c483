/*
 * shipsim-view — a live text view of one vessel: time, position, heading, speed, rudder
 * and shaft speed, plus the session's state and its latest events. Read-only: it sends
 * heartbeats (so the instructor sees it) but never a command.
 *
 * On a terminal the view redraws in place about 5 times a second; otherwise (a pipe, a
 * log file) it prints one line per second. If VesselState misses its deadline the view
 * says the server is silent at once, and carries on when it returns.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "client_dds.h"
#include "client_options.h"
#include "client_session.h"
#include "client_station.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

#define RAD2DEG (180.0 / SHIPSIM_PI)
#define MPS2KN (3600.0 / 1852.0)
#define EVENT_LINES 5

typedef struct view {
  shipsim_common_options common;
  double refresh;           /* s between redraws */
  bool tty;
  bool once;                /* --once: print one line and exit when a state arrives */
  char own_vessel[64];
  char events[EVENT_LINES][200];
  unsigned event_count;
  bool have_state;
  bool silent;
  shipsim_VesselState state;
  shipsim_SimulationStatus status;
  bool have_status;
} view;

static const char usage[] =
    "usage: shipsim-view [options]\n"
    "Shows the own ship's state (or --vessel ID) live in the terminal until Ctrl-C.\n"
    "\n"
    "  --refresh S         seconds between redraws (default 0.2; 1 when not a terminal)\n"
    "  --once              print one line as soon as a state arrives, then exit\n";

static void remember_event(const shipsim_Event *e, void *context)
{
  view *v = context;
  static const char *const severity[] = {"info", "warning", "ALARM", "ERROR"};
  unsigned s = (unsigned)e->severity < 4 ? (unsigned)e->severity : 0;
  memmove(v->events[1], v->events[0], sizeof v->events[0] * (EVENT_LINES - 1));
  snprintf(v->events[0], sizeof v->events[0], "%9.1f s  %-7s %s%s%s", (double)e->sim_time_ns * 1e-9,
           severity[s], e->station_id != NULL && e->station_id[0] ? e->station_id : "",
           e->station_id != NULL && e->station_id[0] ? ": " : "", e->text != NULL ? e->text : "");
  if (v->event_count < EVENT_LINES)
    v->event_count++;
}

static const char *run_state(shipsim_RunState s)
{
  switch (s) {
  case shipsim_RUN_STARTING: return "starting";
  case shipsim_RUN_RUNNING: return "running";
  case shipsim_RUN_PAUSED: return "PAUSED";
  case shipsim_RUN_WAITING: return "waiting for lockstep stations";
  case shipsim_RUN_STOPPING: return "stopping";
  }
  return "?";
}

static void format_position(double angle, char pos, char neg, char *out, size_t size)
{
  double deg = fabs(angle) * RAD2DEG;
  double whole = floor(deg);
  snprintf(out, size, "%3.0f %06.3f' %c", whole, (deg - whole) * 60.0, angle >= 0.0 ? pos : neg);
}

static void draw(view *v)
{
  const shipsim_VesselState *s = &v->state;
  char lat[32], lon[32];
  format_position(s->latitude, 'N', 'S', lat, sizeof lat);
  format_position(s->longitude, 'E', 'W', lon, sizeof lon);
  double rudder = s->rudders._length > 0 ? s->rudders._buffer[0].angle * RAD2DEG : 0.0;
  double rudder_order = s->rudders._length > 0 ? s->rudders._buffer[0].order * RAD2DEG : 0.0;
  double rpm = s->propulsors._length > 0 ? s->propulsors._buffer[0].rpm : 0.0;
  double rpm_order = s->propulsors._length > 0 ? s->propulsors._buffer[0].rpm_order : 0.0;
  double t = (double)s->sim_time_ns * 1e-9;

  if (!v->tty || v->once) {
    printf("t=%.1fs %s %s hdg=%05.1f sog=%.2fkn stw=%.2fkn rot=%+.1fdeg/min rudder=%+.1f(%+.1f)deg "
           "rpm=%.0f(%.0f)%s\n",
           t, lat, lon, s->pose.yaw * RAD2DEG, s->speed_over_ground * MPS2KN,
           s->speed_through_water * MPS2KN, s->velocity.yaw * RAD2DEG * 60.0, rudder, rudder_order,
           rpm, rpm_order, v->silent ? " SERVER SILENT" : "");
    fflush(stdout);
    return;
  }
  printf("\033[H\033[2J");
  printf("shipsim  vessel %-16s  %s\n", s->vessel_id,
         v->have_status ? run_state(v->status.state) : "");
  if (v->silent)
    printf("\033[1;41m  SERVER SILENT: no vessel state within %d ms  \033[0m\n",
           SHIPSIM_STATE_DEADLINE_MS);
  else
    printf("\n");
  int h = (int)floor(t / 3600.0), m = (int)floor(fmod(t, 3600.0) / 60.0);
  printf("  time        %02d:%02d:%06.3f  (step %llu)\n", h, m, fmod(t, 60.0),
         (unsigned long long)s->step);
  printf("  position    %s  %s   (N %.1f m, E %.1f m)\n", lat, lon, s->pose.north, s->pose.east);
  printf("  heading     %05.1f deg      rate of turn %+6.1f deg/min\n", s->pose.yaw * RAD2DEG,
         s->velocity.yaw * RAD2DEG * 60.0);
  printf("  speed       %5.2f kn over ground, course %05.1f deg;  %5.2f kn through water\n",
         s->speed_over_ground * MPS2KN, s->course_over_ground * RAD2DEG,
         s->speed_through_water * MPS2KN);
  printf("  attitude    roll %+5.2f deg  pitch %+5.2f deg  heave %+5.2f m\n",
         s->pose.roll * RAD2DEG, s->pose.pitch * RAD2DEG, s->pose.down);
  printf("  rudder      %+5.1f deg  (order %+5.1f deg)\n", rudder, rudder_order);
  for (uint32_t i = 0; i < s->propulsors._length; i++) {
    const shipsim_PropulsorActual *p = &s->propulsors._buffer[i];
    printf("  propulsor %u %6.1f rpm (order %6.1f)  thrust %7.1f kN  power %6.0f kW\n", i, p->rpm,
           p->rpm_order, p->thrust * 1e-3, p->power * 1e-3);
  }
  if (v->have_status)
    printf("\n  session     '%s'  clock x%.2g  tick %.0f Hz  commands %llu accepted, %llu refused\n",
           v->status.scenario, v->status.time_scale, 1.0 / v->status.tick_period,
           (unsigned long long)v->status.commands_accepted,
           (unsigned long long)v->status.commands_refused);
  printf("\n  events\n");
  for (unsigned i = 0; i < v->event_count; i++)
    printf("  %s\n", v->events[i]);
  printf("\n  Ctrl-C to quit\n");
  fflush(stdout);
}

static void parse(view *v, int argc, char **argv, char *id, unsigned id_size)
{
  shipsim_common_options_init(&v->common, "view", id, id_size);
  v->tty = isatty(STDOUT_FILENO) != 0;
  v->refresh = v->tty ? 0.2 : 1.0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0) {
      printf("%s%s", usage, shipsim_common_options_help());
      exit(0);
    } else if (shipsim_common_option(&v->common, "shipsim-view", argc, argv, &i)) {
    } else if (strcmp(argv[i], "--refresh") == 0) {
      v->refresh = shipsim_parse_double("shipsim-view", "--refresh",
                                        shipsim_option_value("shipsim-view", argc, argv, &i), 0.02, 60.0);
    } else if (strcmp(argv[i], "--once") == 0) {
      v->once = true;
    } else {
      fprintf(stderr, "shipsim-view: unknown option '%s' (see --help)\n", argv[i]);
      exit(SHIPSIM_EXIT_USAGE);
    }
  }
}

/* Keep the newest state of our vessel (samples are taken into memory we own). */
static void take_state(view *v, dds_entity_t reader)
{
  shipsim_VesselState fresh;
  void *samples[1] = {&fresh};
  dds_sample_info_t info;
  memset(&fresh, 0, sizeof fresh);
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    if (!info.valid_data || strcmp(fresh.vessel_id, v->own_vessel) != 0) {
      shipsim_VesselState_free(&fresh, DDS_FREE_CONTENTS);
      memset(&fresh, 0, sizeof fresh);
      continue;
    }
    if (v->have_state)
      shipsim_VesselState_free(&v->state, DDS_FREE_CONTENTS);
    v->state = fresh;
    v->have_state = true;
    v->silent = false;
    memset(&fresh, 0, sizeof fresh);
  }
}

static void take_status(view *v, dds_entity_t reader)
{
  if (shipsim_client_take_status(reader, &v->status, &v->have_status) &&
      v->common.vessel_id == NULL && v->status.own_vessel_id != NULL)
    snprintf(v->own_vessel, sizeof v->own_vessel, "%s", v->status.own_vessel_id);
}

int main(int argc, char **argv)
{
  view v;
  memset(&v, 0, sizeof v);
  char id[128];
  parse(&v, argc, argv, id, sizeof id);
  if (v.common.vessel_id != NULL)
    snprintf(v.own_vessel, sizeof v.own_vessel, "%s", v.common.vessel_id);

  volatile int *stop = shipsim_client_install_signals();
  dds_entity_t participant = shipsim_client_participant(v.common.domain, v.common.dds_config);
  if (participant < 0)
    return SHIPSIM_EXIT_FAILURE;
  dds_entity_t state_reader = shipsim_reader_create(participant, &shipsim_topic_vessel_state, NULL);
  dds_entity_t status_reader =
      shipsim_reader_create(participant, &shipsim_topic_simulation_status, NULL);
  shipsim_station_link *link =
      shipsim_station_link_create(participant, v.common.station_id, "view", v.own_vessel, false);
  if (state_reader < 0 || status_reader < 0 || link == NULL) {
    fprintf(stderr, "shipsim-view: cannot create the DDS readers\n");
    dds_delete(participant);
    return SHIPSIM_EXIT_FAILURE;
  }
  dds_set_status_mask(state_reader, DDS_REQUESTED_DEADLINE_MISSED_STATUS);

  if (v.tty && !v.once)
    printf("shipsim-view: waiting for the server on domain %d ...\n", v.common.domain);
  double next_draw = 0.0;
  while (!*stop) {
    shipsim_station_link_heartbeat(link, v.have_state ? v.state.sim_time_ns : 0, false);
    take_status(&v, status_reader);
    if (v.own_vessel[0] != '\0')
      take_state(&v, state_reader);
    shipsim_station_link_take_events(link, remember_event, &v);
    dds_requested_deadline_missed_status_t missed;
    if (dds_get_requested_deadline_missed_status(state_reader, &missed) == DDS_RETCODE_OK &&
        missed.total_count_change > 0)
      v.silent = true;
    double now = shipsim_client_now();
    if (v.have_state && now >= next_draw) {
      draw(&v);
      next_draw = now + v.refresh;
      if (v.once)
        break;
    }
    shipsim_client_sleep(0.02);
  }
  if (v.have_state)
    shipsim_VesselState_free(&v.state, DDS_FREE_CONTENTS);
  if (v.have_status)
    shipsim_SimulationStatus_free(&v.status, DDS_FREE_CONTENTS);
  shipsim_station_link_destroy(&link);
  dds_delete(participant);
  return SHIPSIM_EXIT_OK;
}
