/*
 * shipsim-motion — the motion-platform driver station: VesselState of one vessel in,
 * leg commands out at a fixed rate on MotionPlatformState (and optionally UDP).
 *
 * The pipeline and the safety state machine are pure (motion_driver.h); this file is
 * the station around them, and the only DDS code of the program:
 *
 *   one waitset, woken by  a read condition on VesselState (a sample: take it, hand it to
 *                          the driver with its arrival time), the reader's
 *                          requested-deadline-missed status (the server fell silent: the
 *                          driver parks at once, before its own timeout), and a read
 *                          condition on SimulationStatus (which vessel is the own ship);
 *                          its timeout is the next output tick (CLOCK_MONOTONIC), so
 *                          input is taken the moment it arrives and output leaves on time
 *   every tick             one driver step -> MotionPlatformState (+ datagram), state
 *                          changes said on stdout (or in the view)
 *   phase                  the tick schedule is nudged, by at most 2 % of a period per
 *                          sample, until ticks fall a little after the samples arrive
 *                          (after all but the latest half percent of them):
 *                          with periodic input (a realtime server) a sample is then used
 *                          within a fraction of a millisecond instead of up to a whole
 *                          output period, while the output stays at its fixed rate (a
 *                          first-order phase-locked loop; with irregular input it only
 *                          dithers within that 2 %)
 *   between ticks          heartbeats (role "motion"), stdin commands or view keys
 *
 * No listener: nothing is created or done on DDS's threads. SIGINT/SIGTERM, `quit` and
 * --duration disengage first and exit once the platform is parked; a second signal
 * exits at once.
 */
#include <errno.h>
#include <math.h>
#include <sched.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "client_dds.h"
#include "client_options.h"
#include "client_station.h"
#include "motion_console.h"
#include "motion_options.h"
#include "motion_udp.h"
#include "motion_view.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

#define PROGRAM "shipsim-motion"
#define VIEW_PERIOD_S 0.1
/* A tick this late (suspended process, overloaded host) restarts the schedule from now. */
#define RESYNC_LATENESS_S 0.1
/* After the ramp back to neutral has had its time, give up waiting for PARKED. */
#define STOP_GRACE_S 2.0
/* Phase lock: ticks aim to fall a lead after a sample is expected: PHASE_LEAD_MIN_S
 * plus the 99.5th percentile of how late samples come (tracked by stochastic
 * approximation, steps of PHASE_QUANTILE_STEP_S), at most half a period, so that a late
 * sample rarely misses its tick; each sample moves the schedule by PHASE_GAIN of the
 * error, at most PHASE_SLEW of a period. */
#define PHASE_LEAD_MIN_S 0.0002
#define PHASE_QUANTILE 0.995
#define PHASE_QUANTILE_STEP_S 0.00005
#define PHASE_GAIN 0.2
#define PHASE_SLEW 0.02

typedef struct station {
  shipsim_motion_options options;
  shipsim_platform_config *config;
  char platform_path[4096];
  shipsim_motion_driver *driver;
  shipsim_motion_udp *udp;
  shipsim_motion_view *view;
  shipsim_console console;
  shipsim_station_link *link;
  dds_entity_t participant, state_reader, status_reader, writer, waitset;
  dds_entity_t state_condition, status_condition;
  char vessel[128];
  dds_instance_handle_t vessel_instance;
  int64_t last_sim_time_ns;
  shipsim_motion_output out;
  shipsim_platform_state reported_state;
  bool reported_lost;
  char message[256];
  bool engage_pending;            /* --engage: once, when a vessel state is there */
  bool stopping;
  double stop_deadline;
  uint64_t refused_samples, overruns;
  double rate_window_start, achieved_rate;
  unsigned long rate_window_ticks;
  double period, next_tick;       /* s, CLOCK_MONOTONIC */
  double lateness;                /* s, 99.5th percentile of arrivals after the locked phase */
} station;

/* ---- saying things --------------------------------------------------------------------- */

/* One line for the operator: the view's message line, or stdout (unless --quiet and not
 * an answer). */
static void say(station *s, bool answer, const char *format, ...) __attribute__((format(printf, 3, 4)));

static void say(station *s, bool answer, const char *format, ...)
{
  va_list args;
  va_start(args, format);
  vsnprintf(s->message, sizeof s->message, format, args);
  va_end(args);
  if (s->view == NULL && (answer || !s->options.quiet)) {
    printf("%s\n", s->message);
    fflush(stdout);
  }
}

static void report_changes(station *s)
{
  const shipsim_motion_output *o = &s->out;
  const bool lost = (o->limit_flags & SHIPSIM_MOTION_LIMIT_STATE_LOST) != 0;
  if (o->state != s->reported_state) {
    if (o->state == SHIPSIM_PLATFORM_PARKING)
      say(s, false, "state parking: no vessel state for %.1f s, back to neutral within %.1f s",
          s->config->state_timeout, s->config->park_time);
    else if (o->state == SHIPSIM_PLATFORM_FAULT)
      say(s, false, "state FAULT: no forward kinematics for the legs; they return to "
          "neutral, 'disengage' clears it there");
    else
      say(s, false, "state %s", shipsim_platform_state_name(o->state));
    s->reported_state = o->state;
  } else if (lost != s->reported_lost && o->state == SHIPSIM_PLATFORM_PARKED) {
    say(s, false, lost ? "no vessel state" : "vessel state received from '%s'", s->vessel);
  }
  s->reported_lost = lost;
}

/* ---- commands ---------------------------------------------------------------------------- */

/* `answer`: asked for on stdin or by a key (always answered), or by --engage. */
static void engage(station *s, double now, bool answer)
{
  const char *why = NULL;
  if (shipsim_motion_driver_engage(s->driver, now, &why) == SHIPSIM_OK)
    say(s, answer, "ok engaging");
  else
    say(s, true, "refused: %s", why);
}

static void disengage(station *s)
{
  const char *why = NULL;
  if (shipsim_motion_driver_disengage(s->driver, &why) != SHIPSIM_OK)
    say(s, true, "refused: %s", why);
  else if (shipsim_motion_driver_state(s->driver) == SHIPSIM_PLATFORM_PARKED)
    say(s, true, "ok parked");
  else
    say(s, true, "ok disengaging");
}

static void request_stop(station *s, double now)
{
  if (s->stopping)
    return;
  s->stopping = true;
  s->stop_deadline = now + s->config->disengage_time + s->config->park_time + STOP_GRACE_S;
  const char *why = NULL;
  (void)shipsim_motion_driver_disengage(s->driver, &why);
}

static void status_line(station *s)
{
  const shipsim_motion_output *o = &s->out;
  say(s, true,
      "status %s mode %s flags 0x%02x latency_ms %.2f vessel %s legs %.4f %.4f %.4f %.4f %.4f %.4f",
      shipsim_platform_state_name(o->state), shipsim_platform_mode_name(o->mode), o->limit_flags,
      o->input_latency < 0.0 ? -1.0 : o->input_latency * 1e3,
      s->vessel[0] != '\0' ? s->vessel : "-", o->leg_length[0], o->leg_length[1],
      o->leg_length[2], o->leg_length[3], o->leg_length[4], o->leg_length[5]);
}

static void handle_input(station *s, double now)
{
  if (s->view != NULL) {
    int key;
    while ((key = shipsim_motion_view_key(s->view)) >= 0) {
      if (key == 'e' || key == 'E')
        engage(s, now, true);
      else if (key == 'd' || key == 'D')
        disengage(s);
      else if (key == 'q' || key == 'Q')
        request_stop(s, now);
    }
    return;
  }
  char line[256];
  while (shipsim_console_poll(&s->console, line, sizeof line)) {
    switch (shipsim_console_parse(line)) {
    case SHIPSIM_CONSOLE_NONE: break;
    case SHIPSIM_CONSOLE_ENGAGE: engage(s, now, true); break;
    case SHIPSIM_CONSOLE_DISENGAGE: disengage(s); break;
    case SHIPSIM_CONSOLE_STATUS: status_line(s); break;
    case SHIPSIM_CONSOLE_QUIT:
      say(s, true, "ok quitting");
      request_stop(s, now);
      break;
    case SHIPSIM_CONSOLE_UNKNOWN:
      say(s, true, "refused: unknown command '%s' (engage, disengage, status, quit)", line);
      break;
    }
  }
}

/* ---- DDS in -------------------------------------------------------------------------------- */

static void to_sample(const shipsim_VesselState *v, shipsim_motion_sample *out)
{
  memset(out, 0, sizeof *out);
  out->sim_time_ns = v->sim_time_ns;
  const shipsim_Pose *p = &v->pose, *w = &v->wave_motion;
  const shipsim_Dof6 *n = &v->velocity, *a = &v->acceleration;
  const double pose[6] = {p->north, p->east, p->down, p->roll, p->pitch, p->yaw};
  const double wave[6] = {w->north, w->east, w->down, w->roll, w->pitch, w->yaw};
  const double nu[6] = {n->surge, n->sway, n->heave, n->roll, n->pitch, n->yaw};
  const double nu_dot[6] = {a->surge, a->sway, a->heave, a->roll, a->pitch, a->yaw};
  memcpy(out->pose, pose, sizeof pose);
  memcpy(out->wave_motion, wave, sizeof wave);
  memcpy(out->velocity, nu, sizeof nu);
  memcpy(out->acceleration, nu_dot, sizeof nu_dot);
}

/*
 * A sample of ours arrived at `arrival`: move the tick schedule towards the lead after
 * it, the shorter way round (a tick just before the arrival is moved later, one long
 * after it earlier).
 */
static void lock_phase(station *s, double arrival)
{
  const double h = s->period;
  const double lead = fmin(PHASE_LEAD_MIN_S + s->lateness, 0.5 * h);
  double error = (s->next_tick - arrival) - lead;
  error -= h * floor(error / h + 0.5); /* into [-h/2, h/2): negative = later than expected */
  const double late = -error;
  s->lateness += PHASE_QUANTILE_STEP_S * (late > s->lateness ? PHASE_QUANTILE : PHASE_QUANTILE - 1.0);
  s->lateness = fmax(0.0, s->lateness);
  double step = -PHASE_GAIN * error;
  step = fmax(-PHASE_SLEW * h, fmin(PHASE_SLEW * h, step));
  s->next_tick += step;
}

static void take_states(station *s)
{
  shipsim_VesselState state;
  void *samples[1] = {&state};
  dds_sample_info_t info;
  memset(&state, 0, sizeof state);
  while (dds_take(s->state_reader, samples, &info, 1, 1) > 0) {
    /* the arrival time is the moment it is taken: the waitset woke for it */
    const double now = shipsim_client_now();
    if (info.valid_data && s->vessel[0] != '\0' && strcmp(state.vessel_id, s->vessel) == 0) {
      shipsim_motion_sample sample;
      to_sample(&state, &sample);
      s->vessel_instance = info.instance_handle;
      s->last_sim_time_ns = state.sim_time_ns;
      if (shipsim_motion_driver_input(s->driver, &sample, now)) {
        if (s->options.phase_lock)
          lock_phase(s, now);
      }
      else if (s->refused_samples++ == 0)
        say(s, false, "a VesselState of '%s' with values that are not finite was ignored "
            "(and every such one after it)", s->vessel);
    }
    shipsim_VesselState_free(&state, DDS_FREE_CONTENTS);
    memset(&state, 0, sizeof state);
  }
}

static void take_status(station *s)
{
  shipsim_SimulationStatus status;
  void *samples[1] = {&status};
  dds_sample_info_t info;
  memset(&status, 0, sizeof status);
  while (dds_take(s->status_reader, samples, &info, 1, 1) > 0) {
    if (info.valid_data && s->options.common.vessel_id == NULL && status.own_vessel_id != NULL &&
        strcmp(s->vessel, status.own_vessel_id) != 0) {
      snprintf(s->vessel, sizeof s->vessel, "%s", status.own_vessel_id);
      s->vessel_instance = 0;
      say(s, false, "following the own ship '%s'", s->vessel);
    }
    shipsim_SimulationStatus_free(&status, DDS_FREE_CONTENTS);
    memset(&status, 0, sizeof status);
  }
}

/* The state reader's deadline (SHIPSIM_STATE_DEADLINE_MS) passed for our vessel. */
static void check_deadline(station *s)
{
  dds_requested_deadline_missed_status_t missed;
  if (dds_get_requested_deadline_missed_status(s->state_reader, &missed) != DDS_RETCODE_OK ||
      missed.total_count_change == 0)
    return;
  if (s->vessel_instance != 0 && missed.last_instance_handle == s->vessel_instance)
    shipsim_motion_driver_input_lost(s->driver);
}

/* ---- DDS out -------------------------------------------------------------------------------- */

static void publish(station *s)
{
  const shipsim_motion_output *o = &s->out;
  shipsim_MotionPlatformState m;
  memset(&m, 0, sizeof m);
  m.platform_id = (char *)shipsim_station_link_id(s->link);
  m.schema_version = shipsim_SCHEMA_VERSION;
  m.vessel_id = s->vessel;
  m.sim_time_ns = o->sim_time_ns;
  m.sequence_number = o->sequence;
  m.state = (shipsim_PlatformState)o->state;
  m.mode = (shipsim_PlatformMode)o->mode;
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++) {
    m.leg_length[i] = o->leg_length[i];
    m.leg_velocity[i] = o->leg_velocity[i];
  }
  /* Pose is the protocol's NED pose struct; here north/east/down carry x/y/z of the
   * platform frame (surge, sway, heave down). */
  const double *c = o->pose_command, *r = o->pose_reached;
  m.pose_command = (shipsim_Pose){c[0], c[1], c[2], c[3], c[4], c[5]};
  m.pose_reached = (shipsim_Pose){r[0], r[1], r[2], r[3], r[4], r[5]};
  m.cue_specific_force = (shipsim_Vector3){o->cue_specific_force[0], o->cue_specific_force[1],
                                           o->cue_specific_force[2]};
  m.cue_angular_velocity = (shipsim_Vector3){
      o->cue_angular_velocity[0], o->cue_angular_velocity[1], o->cue_angular_velocity[2]};
  m.limit_flags = o->limit_flags;
  m.input_latency_ns = o->input_latency < 0.0 ? -1 : llround(o->input_latency * 1e9);
  dds_write(s->writer, &m);
}

/* ---- set-up and the loop ------------------------------------------------------------------- */

static int load_platform(station *s)
{
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  int r = shipsim_platform_config_find(s->options.platform, s->platform_path,
                                       sizeof s->platform_path);
  if (r != SHIPSIM_OK) {
    fprintf(stderr, PROGRAM ": --platform: no platform file '%s' (looked in "
            "$SHIPSIM_PLATFORM_DIR, $SHIPSIM_CONFIG_DIR/platforms, ./config/platforms and the "
            "source tree's config/platforms)\n", s->options.platform);
    return SHIPSIM_EXIT_USAGE;
  }
  r = shipsim_platform_config_load(s->platform_path, &s->config, &diag);
  if (r != SHIPSIM_OK) {
    char text[1024];
    shipsim_diagnostic_format(&diag, text, sizeof text);
    fprintf(stderr, PROGRAM ": %s\n", text);
    return SHIPSIM_EXIT_USAGE;
  }
  s->driver = shipsim_motion_driver_create(s->config, s->options.mode, s->options.rate,
                                           s->options.have_cue_point ? s->options.cue_point : NULL,
                                           &diag);
  if (s->driver == NULL) {
    fprintf(stderr, PROGRAM ": --rate: %s\n", diag.message);
    return SHIPSIM_EXIT_USAGE;
  }
  /* moving the tick phase shortens a period by up to PHASE_SLEW: the legs keep their
   * limits in real time, not only per tick */
  if (s->options.phase_lock &&
      shipsim_motion_driver_set_period_tolerance(s->driver, PHASE_SLEW) != SHIPSIM_OK)
    return SHIPSIM_EXIT_FAILURE;
  return SHIPSIM_EXIT_OK;
}

static void print_check(const station *s)
{
  const shipsim_platform_config *c = s->config;
  const shipsim_stewart_geometry *g = &c->geometry;
  const double deg = 1.0 / SHIPSIM_DEG;
  printf("%s: platform '%s' (%s) is valid\n", PROGRAM, c->name, s->platform_path);
  printf("  legs %.3f .. %.3f m, %.2f m/s, %.1f m/s^2; at neutral %.4f %.4f %.4f %.4f %.4f %.4f m\n",
         g->min_length, g->max_length, g->max_velocity, g->max_acceleration, c->neutral_lengths[0],
         c->neutral_lengths[1], c->neutral_lengths[2], c->neutral_lengths[3],
         c->neutral_lengths[4], c->neutral_lengths[5]);
  printf("  workspace surge %.2f sway %.2f heave %.2f m, roll %.1f pitch %.1f yaw %.1f deg\n",
         c->workspace[0], c->workspace[1], c->workspace[2], c->workspace[3] * deg,
         c->workspace[4] * deg, c->workspace[5] * deg);
  const double *p = s->options.have_cue_point ? s->options.cue_point : c->cue_point;
  printf("  cue point %.1f %.1f %.1f m; mode %s at %.0f Hz\n", p[0], p[1], p[2],
         shipsim_platform_mode_name(s->options.mode), s->options.rate);
  printf("  engage %.1f s, disengage %.1f s; on lost state (%.2f s) parks within %.1f s\n",
         c->engage_time, c->disengage_time, c->state_timeout, c->state_timeout + c->park_time);
}

/* --realtime: before DDS starts its threads, so that they inherit the policy. */
static void go_realtime(int priority)
{
  struct sched_param param;
  memset(&param, 0, sizeof param);
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
    fprintf(stderr, PROGRAM ": --realtime %d: %s; running with normal scheduling\n", priority,
            strerror(errno));
  else if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    fprintf(stderr, PROGRAM ": --realtime: cannot lock memory (%s); page faults may delay "
            "the output\n", strerror(errno));
}

static int open_dds(station *s)
{
  s->participant = shipsim_client_participant(s->options.common.domain,
                                              s->options.common.dds_config);
  if (s->participant < 0)
    return SHIPSIM_EXIT_FAILURE;
  s->state_reader = shipsim_reader_create(s->participant, &shipsim_topic_vessel_state, NULL);
  s->status_reader = shipsim_reader_create(s->participant, &shipsim_topic_simulation_status, NULL);
  s->writer = shipsim_writer_create(s->participant, &shipsim_topic_motion_platform_state);
  s->link = shipsim_station_link_create(s->participant, s->options.common.station_id, "motion",
                                        s->vessel, false);
  s->waitset = dds_create_waitset(s->participant);
  if (s->state_reader < 0 || s->status_reader < 0 || s->writer < 0 || s->link == NULL ||
      s->waitset < 0) {
    fprintf(stderr, PROGRAM ": cannot create the DDS readers and writers\n");
    return SHIPSIM_EXIT_FAILURE;
  }
  s->state_condition = dds_create_readcondition(s->state_reader, DDS_ANY_STATE);
  s->status_condition = dds_create_readcondition(s->status_reader, DDS_ANY_STATE);
  if (s->state_condition < 0 || s->status_condition < 0 ||
      dds_set_status_mask(s->state_reader, DDS_REQUESTED_DEADLINE_MISSED_STATUS) < 0 ||
      dds_waitset_attach(s->waitset, s->state_condition, 0) < 0 ||
      dds_waitset_attach(s->waitset, s->status_condition, 0) < 0 ||
      dds_waitset_attach(s->waitset, s->state_reader, 0) < 0) {
    fprintf(stderr, PROGRAM ": cannot set up the waitset\n");
    return SHIPSIM_EXIT_FAILURE;
  }
  return SHIPSIM_EXIT_OK;
}

static void close_all(station *s)
{
  shipsim_motion_view_close(&s->view);
  shipsim_station_link_destroy(&s->link);
  if (s->participant > 0)
    dds_delete(s->participant);
  shipsim_motion_udp_close(&s->udp);
  shipsim_motion_driver_destroy(&s->driver);
  shipsim_platform_config_free(&s->config);
}

static void tick(station *s, double now, double *next_view)
{
  shipsim_motion_driver_step(s->driver, now, &s->out);
  publish(s);
  if (s->udp != NULL)
    shipsim_motion_udp_send(s->udp, &s->out);
  report_changes(s);
  s->rate_window_ticks++;
  if (now - s->rate_window_start >= 1.0) {
    s->achieved_rate = (double)s->rate_window_ticks / (now - s->rate_window_start);
    s->rate_window_start = now;
    s->rate_window_ticks = 0;
  }
  if (s->view != NULL && now >= *next_view) {
    shipsim_motion_view_info info = {
        .vessel_id = s->vessel, .station_id = shipsim_station_link_id(s->link),
        .rate = s->options.rate, .achieved_rate = s->achieved_rate, .message = s->message,
        .udp_failures = s->udp != NULL ? shipsim_motion_udp_failures(s->udp) : 0,
        .udp = s->udp != NULL};
    shipsim_motion_view_draw(s->view, s->config, &s->out, &info);
    *next_view = now + VIEW_PERIOD_S;
  }
}

/* Stopping: keep asking for neutral (a FAULT clears once the legs are there); true once
 * parked, or out of time to get there. */
static bool stopped(station *s, double now)
{
  const shipsim_platform_state state = s->out.state;
  if (state == SHIPSIM_PLATFORM_ENGAGING || state == SHIPSIM_PLATFORM_ENGAGED ||
      state == SHIPSIM_PLATFORM_FAULT) {
    const char *why = NULL;
    (void)shipsim_motion_driver_disengage(s->driver, &why);
  }
  return shipsim_motion_driver_state(s->driver) == SHIPSIM_PLATFORM_PARKED ||
         now >= s->stop_deadline;
}

static int run(station *s)
{
  volatile int *signalled = shipsim_client_install_signals();
  double now = shipsim_client_now();
  const double end = s->options.duration > 0.0 ? now + s->options.duration : HUGE_VAL;
  double next_view = now, next_housekeeping = now;
  s->period = 1.0 / s->options.rate;
  s->next_tick = now;
  s->rate_window_start = now;
  s->reported_state = SHIPSIM_PLATFORM_PARKED;
  s->reported_lost = true;
  if (!s->options.quiet && s->view == NULL)
    say(s, false, "%s on domain %d: platform %s, %s at %.0f Hz, parked%s", PROGRAM,
        s->options.common.domain, s->config->name, shipsim_platform_mode_name(s->options.mode),
        s->options.rate, s->engage_pending ? "; engages when the vessel state arrives" : "");
  for (;;) {
    now = shipsim_client_now();
    if (*signalled) {
      if (s->stopping)
        break; /* the second one: at once */
      *signalled = 0;
      request_stop(s, now);
    }
    if (now >= end)
      request_stop(s, now);
    if (now >= s->next_tick) {
      tick(s, now, &next_view);
      s->next_tick += s->period;
      if (now - s->next_tick > RESYNC_LATENESS_S) {
        s->next_tick = now + s->period;
        s->overruns++;
      }
      if (s->stopping && stopped(s, now))
        break;
    }
    if (s->engage_pending && shipsim_motion_driver_input_fresh(s->driver, now)) {
      s->engage_pending = false;
      engage(s, now, false);
    }
    shipsim_station_link_heartbeat(s->link, s->last_sim_time_ns, false);
    if (now >= next_housekeeping) {
      /* the server's events are not for this station; keep the reader empty */
      (void)shipsim_station_link_take_events(s->link, NULL, NULL);
      next_housekeeping = now + VIEW_PERIOD_S;
    }
    handle_input(s, now);

    now = shipsim_client_now();
    if (s->next_tick > now) {
      dds_duration_t wait = (dds_duration_t)((s->next_tick - now) * 1e9);
      (void)dds_waitset_wait(s->waitset, NULL, 0, wait);
    }
    take_status(s);
    take_states(s);
    check_deadline(s);
  }
  if (s->overruns > 0)
    fprintf(stderr, PROGRAM ": %llu times the output fell behind by more than %.0f ms (the "
            "process was not scheduled) and restarted its schedule\n",
            (unsigned long long)s->overruns, RESYNC_LATENESS_S * 1e3);
  return SHIPSIM_EXIT_OK;
}

int main(int argc, char **argv)
{
  station s;
  memset(&s, 0, sizeof s);
  char id[128];
  shipsim_motion_options_parse(&s.options, argc, argv, id, sizeof id);
  int status = load_platform(&s);
  if (status != SHIPSIM_EXIT_OK) {
    close_all(&s);
    return status;
  }
  if (s.options.check) {
    print_check(&s);
    close_all(&s);
    return SHIPSIM_EXIT_OK;
  }
  if (s.options.udp != NULL) {
    char error[512];
    bool usage = false;
    s.udp = shipsim_motion_udp_open(s.options.udp, error, sizeof error, &usage);
    if (s.udp == NULL) {
      fprintf(stderr, PROGRAM ": --udp: %s\n", error);
      close_all(&s);
      return usage ? SHIPSIM_EXIT_USAGE : SHIPSIM_EXIT_FAILURE;
    }
  }
  if (s.options.common.vessel_id != NULL)
    snprintf(s.vessel, sizeof s.vessel, "%s", s.options.common.vessel_id);
  s.engage_pending = s.options.engage;
  if (s.options.realtime_priority > 0)
    go_realtime(s.options.realtime_priority);
  status = open_dds(&s);
  if (status == SHIPSIM_EXIT_OK && s.options.view) {
    s.view = shipsim_motion_view_open();
    if (s.view == NULL) {
      fprintf(stderr, PROGRAM ": --view needs a terminal\n");
      status = SHIPSIM_EXIT_USAGE;
    }
  }
  shipsim_console_init(&s.console, STDIN_FILENO);
  if (status == SHIPSIM_EXIT_OK)
    status = run(&s);
  close_all(&s);
  return status;
}
