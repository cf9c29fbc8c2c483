/* instructor_watch.c — stations list and live status view (instructor_watch.h). */
#include "instructor_watch.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "client_dds.h"
#include "client_session.h"
#include "instructor.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

#define MAX_VESSELS 16
#define EVENT_LINES 10
#define SETTLE_S 0.5      /* after the first status: time for the latched topics to arrive */

typedef struct view {
  shipsim_station_link *link;
  dds_entity_t status_reader, authority_reader;
  shipsim_SimulationStatus *status;
  shipsim_ControlAuthority authority[MAX_VESSELS];
  unsigned authority_count;
  char events[EVENT_LINES][240];
  unsigned event_count;
} view;

static void take_authority(dds_entity_t reader, view *v)
{
  shipsim_ControlAuthority fresh;
  void *samples[1] = {&fresh};
  dds_sample_info_t info;
  memset(&fresh, 0, sizeof fresh);
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    unsigned slot = v->authority_count;
    for (unsigned i = 0; i < v->authority_count; i++)
      if (strcmp(v->authority[i].vessel_id, fresh.vessel_id) == 0)
        slot = i;
    if (!info.valid_data || (slot == v->authority_count && slot == MAX_VESSELS)) {
      shipsim_ControlAuthority_free(&fresh, DDS_FREE_CONTENTS);
    } else {
      if (slot == v->authority_count)
        v->authority_count++;
      else
        shipsim_ControlAuthority_free(&v->authority[slot], DDS_FREE_CONTENTS);
      v->authority[slot] = fresh;
    }
    memset(&fresh, 0, sizeof fresh);
  }
}

static void remember_event(const shipsim_Event *e, void *context)
{
  view *v = context;
  static const char *const kinds[] = {"ack", "REFUSED", "ALARM", "cleared", "notice"};
  unsigned k = (unsigned)e->kind < 5 ? (unsigned)e->kind : 4;
  memmove(v->events[1], v->events[0], sizeof v->events[0] * (EVENT_LINES - 1));
  snprintf(v->events[0], sizeof v->events[0], "%9.1f s  %-7s %-16s %s%s%s",
           (double)e->sim_time_ns * 1e-9, kinds[k], e->code, e->station_id,
           e->station_id[0] != '\0' ? ": " : "", e->text);
  if (v->event_count < EVENT_LINES)
    v->event_count++;
}

/* What station_id holds, "steering, propulsor:0 of ownship; ...". */
static void holdings(const view *v, const char *station_id, char *out, size_t size)
{
  size_t used = 0;
  out[0] = '\0';
  for (unsigned i = 0; i < v->authority_count; i++) {
    const shipsim_ControlAuthority *a = &v->authority[i];
    bool any = false;
    for (uint32_t k = 0; k < a->holders._length && used + 1 < size; k++) {
      if (strcmp(a->holders._buffer[k].station_id, station_id) != 0)
        continue;
      int n = snprintf(out + used, size - used, "%s%s", any ? ", " : used > 0 ? "; " : "",
                       a->holders._buffer[k].group);
      used += n > 0 ? (size_t)n : 0;
      any = true;
    }
    if (any && used + 1 < size) {
      int n = snprintf(out + used, size - used, " of %s", a->vessel_id);
      used += n > 0 ? (size_t)n : 0;
    }
  }
  if (used >= size)
    out[size - 1] = '\0';
}

/* The stations (all, or the live ones and how many have gone). */
static void print_stations(const view *v, bool all)
{
  const shipsim_SimulationStatus *s = v->status;
  unsigned gone = 0;
  printf("%-28s %-11s %-12s %-5s %12s  %s\n", "STATION", "ROLE", "VESSEL", "ALIVE",
         "LAST HEARD", "HOLDS");
  for (uint32_t i = 0; i < s->stations._length; i++) {
    const shipsim_StationInfo *st = &s->stations._buffer[i];
    if (!all && !st->alive) {
      gone++;
      continue;
    }
    char held[200];
    holdings(v, st->station_id, held, sizeof held);
    printf("%-28s %-11s %-12s %-5s %10.1f s  %s\n", st->station_id, st->role,
           st->vessel_id[0] != '\0' ? st->vessel_id : "-", st->alive ? "yes" : "no",
           (double)st->last_heartbeat_ns * 1e-9, held[0] != '\0' ? held : "-");
  }
  if (gone > 0)
    printf("(and %u that have left or been lost)\n", gone);
}

static const char *run_state(shipsim_RunState s)
{
  switch (s) {
  case shipsim_RUN_STARTING: return "starting";
  case shipsim_RUN_RUNNING: return "RUNNING";
  case shipsim_RUN_PAUSED: return "PAUSED";
  case shipsim_RUN_WAITING: return "WAITING (lockstep)";
  case shipsim_RUN_STOPPING: return "stopping";
  }
  return "?";
}

static const char *clock_name(shipsim_ClockMode c)
{
  switch (c) {
  case shipsim_CLOCK_REALTIME: return "realtime";
  case shipsim_CLOCK_SCALED: return "scaled";
  case shipsim_CLOCK_FAST: return "fast";
  case shipsim_CLOCK_LOCKSTEP: return "lockstep";
  }
  return "?";
}

static void print_refusals(const shipsim_RefusalCounters *r)
{
  const struct {
    const char *name;
    unsigned long long n;
  } counts[] = {{"not_finite", r->not_finite},       {"out_of_range", r->out_of_range},
                {"unknown_vessel", r->unknown_vessel}, {"unknown_station", r->unknown_station},
                {"no_authority", r->no_authority},   {"malformed", r->malformed},
                {"rate_limited", r->rate_limited},   {"impersonation", r->impersonation},
                {"unsupported", r->unsupported},     {"wrong_state", r->wrong_state}};
  bool any = false;
  for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++) {
    if (counts[i].n == 0)
      continue;
    printf("%s%s %llu", any ? ", " : " (", counts[i].name, counts[i].n);
    any = true;
  }
  printf("%s\n", any ? ")" : "");
}

static void print_view(const view *v)
{
  const shipsim_SimulationStatus *s = v->status;
  const double t = (double)s->sim_time_ns * 1e-9;
  printf("session '%s' on %s   %s   clock %s x%g   tick %.0f Hz\n", s->scenario, s->server_id,
         run_state(s->state), clock_name(s->clock), s->time_scale,
         s->tick_period > 0.0 ? 1.0 / s->tick_period : 0.0);
  printf("  time %02d:%02d:%06.3f (step %llu)   server up %.1f s   worst lateness %.2f ms, %llu "
         "overruns\n",
         (int)floor(t / 3600.0), (int)floor(fmod(t, 3600.0) / 60.0), fmod(t, 60.0),
         (unsigned long long)s->step, s->wall_time, s->worst_lateness * 1e3,
         (unsigned long long)s->overruns);
  printf("  commands %llu applied, %llu refused", (unsigned long long)s->commands_accepted,
         (unsigned long long)s->commands_refused);
  print_refusals(&s->refused);
  printf("  vessels:");
  for (uint32_t i = 0; i < s->vessels._length; i++)
    printf(" %s%s", s->vessels._buffer[i],
           strcmp(s->vessels._buffer[i], s->own_vessel_id) == 0 ? " (own ship)" : "");
  printf("\n");
  for (unsigned i = 0; i < v->authority_count; i++) {
    const shipsim_ControlAuthority *a = &v->authority[i];
    printf("  control of %s:", a->vessel_id);
    for (uint32_t k = 0; k < a->holders._length; k++)
      printf("%s %s %s", k > 0 ? "," : "", a->holders._buffer[k].group,
             a->holders._buffer[k].station_id[0] != '\0' ? a->holders._buffer[k].station_id
                                                         : "(nobody)");
    printf("\n");
  }
  printf("  faults:%s\n", s->faults._length == 0 ? " none" : "");
  for (uint32_t i = 0; i < s->faults._length; i++) {
    const shipsim_FaultSetting *f = &s->faults._buffer[i];
    const uint32_t kind = (uint32_t)f->kind;
    if (instructor_fault_in_degrees(kind))
      printf("    %s on %u of %s (value %g deg)\n", instructor_fault_name(kind), f->target,
             f->vessel_id, f->value / SHIPSIM_DEG);
    else
      printf("    %s on %u of %s (value %g)\n", instructor_fault_name(kind), f->target,
             f->vessel_id, f->value);
  }
  printf("\n");
  print_stations(v, false);
  printf("\nevents (newest first)\n");
  for (unsigned i = 0; i < v->event_count; i++)
    printf("  %s\n", v->events[i]);
  fflush(stdout);
}

static void release(view *v)
{
  for (unsigned i = 0; i < v->authority_count; i++)
    shipsim_ControlAuthority_free(&v->authority[i], DDS_FREE_CONTENTS);
  v->authority_count = 0;
}

/* Take what has come: the newest status, each vessel's authority, the events. */
static void take_all(view *v)
{
  bool have = true;
  shipsim_client_take_status(v->status_reader, v->status, &have);
  take_authority(v->authority_reader, v);
  shipsim_station_link_take_events(v->link, remember_event, v);
}

/*
 * A view of *status (kept up to date from status_reader): reads ControlAuthority and lets
 * the latched topics (authority, recent events) arrive for SETTLE_S, keeping the station
 * alive. Returns false if the reader cannot be created.
 */
static bool open_view(view *v, dds_entity_t participant, shipsim_station_link *link,
                      dds_entity_t status_reader, shipsim_SimulationStatus *status)
{
  memset(v, 0, sizeof *v);
  v->link = link;
  v->status_reader = status_reader;
  v->status = status;
  v->authority_reader = shipsim_reader_create(participant, &shipsim_topic_control_authority, NULL);
  if (v->authority_reader < 0)
    return false;
  const double end = shipsim_client_now() + SETTLE_S;
  while (shipsim_client_now() < end) {
    shipsim_station_link_heartbeat(link, 0, false);
    take_all(v);
    shipsim_client_sleep(0.02);
  }
  return true;
}

int instructor_stations(dds_entity_t participant, shipsim_station_link *link,
                        dds_entity_t status_reader, shipsim_SimulationStatus *status)
{
  view v;
  if (!open_view(&v, participant, link, status_reader, status))
    return 1;
  print_stations(&v, true);
  release(&v);
  return 0;
}

int instructor_watch(dds_entity_t participant, shipsim_station_link *link,
                     dds_entity_t status_reader, shipsim_SimulationStatus *status, bool once,
                     volatile int *stop)
{
  view v;
  if (!open_view(&v, participant, link, status_reader, status))
    return 1;
  const bool tty = isatty(STDOUT_FILENO) != 0;
  double next = 0.0;
  while (!*stop) {
    shipsim_station_link_heartbeat(link, status->sim_time_ns, false);
    take_all(&v);
    const double now = shipsim_client_now();
    if (now >= next) {
      if (tty && !once)
        printf("\033[H\033[2J");
      else if (!once)
        printf("----\n");
      print_view(&v);
      if (once)
        break;
      next = now + (tty ? 0.5 : 1.0);
    }
    shipsim_client_sleep(0.05);
  }
  release(&v);
  return 0;
}
