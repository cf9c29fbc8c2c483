/*
 * bench_motion — figures for shipsim-motion (issue 7); asserts nothing.
 *
 *   1. pipeline alone: driver steps per CPU second on a moving sea, in this process
 *      (cue, washout, kinematics, limiters, forward kinematics; no DDS), and what that
 *      is of one core at the output rate;
 *   2. the real program: shipsim-motion --engage --rate R is started as a child on a
 *      domain of its own; this process publishes VesselState of a rolling, heaving
 *      vessel at --input-hz and reads MotionPlatformState. Reported:
 *        - latency from a VesselState sample reaching the driver to the first leg
 *          command that uses it: the input_latency_ns of the first output after each
 *          new sample (the driver stamps each output with the time since the newest
 *          sample arrived; a drop in it marks the first output that used a new one).
 *          Median and 99th percentile. An output this process misses makes the next
 *          one count instead, which only overstates the latency.
 *        - end to end, for reference: from this process's write of a VesselState to
 *          its receipt of that first output (two DDS hops on loopback included);
 *        - the output rate from the sequence numbers;
 *        - the driver's CPU share (user + system from /proc/PID/stat) over the run.
 *
 * The VesselState stream runs 0.1 % slower than --input-hz: a stream at exactly the
 * driver's clock would keep one phase against its ticks for the whole run (and give a
 * different latency on every run); drifting, it visits every phase. With
 * --no-phase-lock the driver's ticks stay where they are and the latency shows all
 * phases; by default it locks onto the stream.
 *
 * --realtime N passes --realtime N to the driver (SCHED_FIFO): on a shared, busy host
 * the driver is otherwise now and then not scheduled for milliseconds, which is what
 * the 99th percentile then measures.
 *
 *   bench_motion --motion PATH [--rate HZ] [--seconds S] [--input-hz HZ] [--domain N]
 *                [--no-phase-lock] [--realtime N]
 *
 * Run from the repository root (CYCLONEDDS_URI defaults to the loopback profile).
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "client_dds.h"
#include "motion_driver.h"
#include "shipsim/measure.h"
#include "shipsim/scalar_math.h"
#include "shipsim/topics.h"

#define MAX_SAMPLES 200000

/* A vessel rolling 10 deg / 12 s, pitching 2 deg / 8 s and heaving 1 m / 10 s at 5 m/s. */
static void vessel_at(double t, shipsim_motion_sample *s)
{
  const double wr = 2 * SHIPSIM_PI / 12.0, wp = 2 * SHIPSIM_PI / 8.0, wh = 2 * SHIPSIM_PI / 10.0;
  memset(s, 0, sizeof *s);
  s->sim_time_ns = llround(t * 1e9);
  s->pose[0] = 5.0 * t;
  s->pose[2] = 1.0 * sin(wh * t);
  s->pose[3] = 10 * SHIPSIM_DEG * sin(wr * t);
  s->pose[4] = 2 * SHIPSIM_DEG * sin(wp * t);
  s->velocity[0] = 5.0;
  s->velocity[2] = wh * cos(wh * t);
  s->velocity[3] = 10 * SHIPSIM_DEG * wr * cos(wr * t);
  s->velocity[4] = 2 * SHIPSIM_DEG * wp * cos(wp * t);
  s->acceleration[2] = -wh * wh * sin(wh * t);
  s->acceleration[3] = -10 * SHIPSIM_DEG * wr * wr * sin(wr * t);
  s->acceleration[4] = -2 * SHIPSIM_DEG * wp * wp * sin(wp * t);
  memcpy(s->wave_motion, s->pose, sizeof s->wave_motion);
  s->wave_motion[0] = 0.0;
}

static void bench_pipeline(double rate)
{
  char path[4096];
  shipsim_platform_config *config = NULL;
  shipsim_diagnostic diag;
  if (shipsim_platform_config_find("hexapod-1500", path, sizeof path) != SHIPSIM_OK ||
      shipsim_platform_config_load(path, &config, &diag) != SHIPSIM_OK) {
    fprintf(stderr, "bench_motion: cannot load the platform hexapod-1500\n");
    exit(2);
  }
  const shipsim_platform_mode modes[2] = {SHIPSIM_PLATFORM_CUEING, SHIPSIM_PLATFORM_REPLICATION};
  for (int m = 0; m < 2; m++) {
    shipsim_motion_driver *d = shipsim_motion_driver_create(config, modes[m], rate, NULL, &diag);
    const double h = 1.0 / rate;
    const long steps = (long)(600.0 * rate); /* ten minutes of output */
    shipsim_motion_sample s;
    shipsim_motion_output out;
    const char *why = NULL;
    vessel_at(0.0, &s);
    shipsim_motion_driver_input(d, &s, 0.0);
    shipsim_motion_driver_engage(d, 0.0, &why);
    double start = shipsim_cpu_seconds();
    for (long k = 0; k < steps; k++) {
      const double t = (double)k * h;
      if (k % (long)(rate / 50.0) == 0) {
        vessel_at(t, &s);
        shipsim_motion_driver_input(d, &s, t);
      }
      shipsim_motion_driver_step(d, t, &out);
    }
    double cpu = shipsim_cpu_seconds() - start;
    printf("pipeline alone, %s: %ld steps in %.3f s CPU = %.2f us per step; at %.0f Hz "
           "that is %.2f %% of one core\n", shipsim_platform_mode_name(modes[m]), steps, cpu,
           cpu / (double)steps * 1e6, rate, 100.0 * cpu / (double)steps * rate);
    shipsim_motion_driver_destroy(&d);
  }
  shipsim_platform_config_free(&config);
}

static double process_cpu(pid_t pid)
{
  char name[64], text[1024];
  snprintf(name, sizeof name, "/proc/%d/stat", (int)pid);
  FILE *f = fopen(name, "r");
  if (f == NULL)
    return NAN;
  size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  const char *after = strrchr(text, ')'); /* the command name may hold spaces */
  unsigned long utime = 0, stime = 0;
  if (after == NULL || sscanf(after + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu",
                              &utime, &stime) != 2)
    return NAN;
  return (double)(utime + stime) / (double)sysconf(_SC_CLK_TCK);
}

typedef struct run {
  double *latency_ms, *end_to_end_ms;
  size_t count;
  double *write_lateness_ms;         /* this process's VesselState writes behind schedule */
  size_t writes;
  double last_write;                 /* monotonic time of the newest VesselState written */
  long long previous_latency;
  unsigned long outputs;
  uint64_t first_sequence, last_sequence;
  double first_time, last_time;
  bool engaged;
} run;

static void take_outputs(dds_entity_t reader, run *r, bool measuring)
{
  shipsim_MotionPlatformState m;
  void *samples[1] = {&m};
  dds_sample_info_t info;
  memset(&m, 0, sizeof m);
  while (dds_take(reader, samples, &info, 1, 1) > 0) {
    const double now = shipsim_client_now();
    if (info.valid_data) {
      r->engaged = m.state == shipsim_PLATFORM_ENGAGED;
      if (measuring && r->engaged) {
        if (r->outputs++ == 0) {
          r->first_sequence = m.sequence_number;
          r->first_time = now;
        }
        r->last_sequence = m.sequence_number;
        r->last_time = now;
        if (m.input_latency_ns >= 0 && m.input_latency_ns < r->previous_latency &&
            r->count < MAX_SAMPLES) {
          r->latency_ms[r->count] = (double)m.input_latency_ns * 1e-6;
          r->end_to_end_ms[r->count] = (now - r->last_write) * 1e3;
          r->count++;
        }
      }
      r->previous_latency = m.input_latency_ns;
    }
    shipsim_MotionPlatformState_free(&m, DDS_FREE_CONTENTS);
    memset(&m, 0, sizeof m);
  }
}

static void write_state(dds_entity_t writer, double t)
{
  shipsim_motion_sample s;
  vessel_at(t, &s);
  shipsim_VesselState v;
  memset(&v, 0, sizeof v);
  v.vessel_id = "bench";
  v.schema_version = shipsim_SCHEMA_VERSION;
  v.sim_time_ns = s.sim_time_ns;
  v.pose = (shipsim_Pose){s.pose[0], s.pose[1], s.pose[2], s.pose[3], s.pose[4], s.pose[5]};
  v.velocity = (shipsim_Dof6){s.velocity[0], s.velocity[1], s.velocity[2],
                              s.velocity[3], s.velocity[4], s.velocity[5]};
  v.acceleration = (shipsim_Dof6){s.acceleration[0], s.acceleration[1], s.acceleration[2],
                                  s.acceleration[3], s.acceleration[4], s.acceleration[5]};
  v.wave_motion = (shipsim_Pose){0, 0, s.pose[2], s.pose[3], s.pose[4], 0};
  dds_write(writer, &v);
}

typedef struct bench_options {
  const char *motion, *domain, *realtime;
  double rate, seconds, input_hz;
  bool phase_lock;
} bench_options;

static void bench_program(const bench_options *b)
{
  dds_entity_t participant = shipsim_client_participant(atoi(b->domain), NULL);
  dds_entity_t writer = shipsim_writer_create(participant, &shipsim_topic_vessel_state);
  dds_entity_t reader =
      shipsim_reader_create(participant, &shipsim_topic_motion_platform_state, NULL);
  dds_entity_t waitset = dds_create_waitset(participant);
  dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  if (participant < 0 || writer < 0 || reader < 0 || waitset < 0 || condition < 0 ||
      dds_waitset_attach(waitset, condition, 0) < 0) {
    fprintf(stderr, "bench_motion: cannot set up DDS\n");
    exit(1);
  }
  char rate_text[32];
  snprintf(rate_text, sizeof rate_text, "%g", b->rate);
  char *argv[16] = {(char *)b->motion, "--domain", (char *)b->domain, "--vessel", "bench",
                    "--engage", "--rate", rate_text, "--quiet"};
  int argc = 9;
  if (!b->phase_lock)
    argv[argc++] = "--no-phase-lock";
  if (b->realtime != NULL) {
    argv[argc++] = "--realtime";
    argv[argc++] = (char *)b->realtime;
  }
  argv[argc] = NULL;
  pid_t child = fork();
  if (child == 0) {
    int null = open("/dev/null", O_RDONLY);
    dup2(null, STDIN_FILENO);
    execv(b->motion, argv);
    _exit(127);
  }
  run r;
  memset(&r, 0, sizeof r);
  r.latency_ms = calloc(MAX_SAMPLES, sizeof *r.latency_ms);
  r.end_to_end_ms = calloc(MAX_SAMPLES, sizeof *r.end_to_end_ms);
  r.write_lateness_ms = calloc(MAX_SAMPLES, sizeof *r.write_lateness_ms);
  r.previous_latency = INT64_MAX;
  const double period = 1.001 / b->input_hz, start = shipsim_client_now();
  double next_write = start, cpu0 = NAN, wall0 = 0.0, measure_end = HUGE_VAL;
  for (;;) {
    double now = shipsim_client_now();
    if (now >= next_write) {
      write_state(writer, now - start);
      r.last_write = now;
      if (isfinite(cpu0) && r.writes < MAX_SAMPLES)
        r.write_lateness_ms[r.writes++] = (now - next_write) * 1e3;
      next_write += period;
    }
    bool measuring = isfinite(cpu0);
    take_outputs(reader, &r, measuring);
    if (!measuring && r.engaged) {
      cpu0 = process_cpu(child); /* the ramp is over: measure from here */
      wall0 = now;
      measure_end = now + b->seconds;
    }
    if (now >= measure_end || now - start > b->seconds + 60.0)
      break;
    double wait = next_write - shipsim_client_now();
    if (wait > 0)
      (void)dds_waitset_wait(waitset, NULL, 0, (dds_duration_t)(wait * 1e9));
  }
  const double cpu1 = process_cpu(child), wall1 = shipsim_client_now();
  kill(child, SIGTERM); /* it parks (the state stops) and exits, saying if it fell behind */
  waitpid(child, NULL, 0);
  if (r.count == 0) {
    fprintf(stderr, "bench_motion: the driver never engaged or sent nothing\n");
    exit(1);
  }
  const size_t n = r.count;
  const double rate_measured =
      (double)(r.last_sequence - r.first_sequence) / (r.last_time - r.first_time);
  printf("shipsim-motion --rate %.0f%s%s%s, VesselState at %.2f Hz, %.0f s engaged: output "
         "%.1f Hz, %lu outputs read, %zu new samples used\n", b->rate,
         b->phase_lock ? "" : " --no-phase-lock", b->realtime != NULL ? " --realtime " : "",
         b->realtime != NULL ? b->realtime : "", 1.0 / period, wall1 - wall0, rate_measured,
         r.outputs, n);
  printf("  latency, sample reaching the driver -> first leg command using it: median %.3f ms, "
         "p90 %.3f ms, p99 %.3f ms, max %.3f ms\n", shipsim_percentile(r.latency_ms, n, 0.5),
         shipsim_percentile(r.latency_ms, n, 0.9), shipsim_percentile(r.latency_ms, n, 0.99),
         shipsim_percentile(r.latency_ms, n, 1.0));
  printf("  end to end, VesselState written -> that output read here: median %.3f ms, "
         "p99 %.3f ms\n", shipsim_percentile(r.end_to_end_ms, n, 0.5),
         shipsim_percentile(r.end_to_end_ms, n, 0.99));
  printf("  driver CPU share: %.2f %% of one core\n", 100.0 * (cpu1 - cpu0) / (wall1 - wall0));
  printf("  (this process's VesselState writes were late on their schedule by: median %.3f ms, "
         "p99 %.3f ms; a sample that comes later than the tick locked for it waits for the "
         "next one)\n", shipsim_percentile(r.write_lateness_ms, r.writes, 0.5),
         shipsim_percentile(r.write_lateness_ms, r.writes, 0.99));
  free(r.write_lateness_ms);
  free(r.latency_ms);
  free(r.end_to_end_ms);
  dds_delete(participant);
}

int main(int argc, char **argv)
{
  bench_options b = {NULL, "202", NULL, 500.0, 30.0, 50.0, true};
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--motion") == 0 && i + 1 < argc)
      b.motion = argv[++i];
    else if (strcmp(argv[i], "--rate") == 0 && i + 1 < argc)
      b.rate = atof(argv[++i]);
    else if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc)
      b.seconds = atof(argv[++i]);
    else if (strcmp(argv[i], "--input-hz") == 0 && i + 1 < argc)
      b.input_hz = atof(argv[++i]);
    else if (strcmp(argv[i], "--domain") == 0 && i + 1 < argc)
      b.domain = argv[++i];
    else if (strcmp(argv[i], "--realtime") == 0 && i + 1 < argc)
      b.realtime = argv[++i];
    else if (strcmp(argv[i], "--no-phase-lock") == 0)
      b.phase_lock = false;
    else {
      fprintf(stderr, "usage: bench_motion --motion PATH [--rate HZ] [--seconds S] "
                      "[--input-hz HZ] [--domain N] [--no-phase-lock] [--realtime N]\n");
      return 2;
    }
  }
  if (b.motion == NULL || !(b.rate >= 100.0 && b.rate <= 500.0) || !(b.seconds > 0.0) ||
      !(b.input_hz > 0.0 && b.input_hz <= 200.0)) {
    fprintf(stderr, "bench_motion: --motion PATH is needed; rate 100-500 Hz, input 1-200 Hz\n");
    return 2;
  }
  if (getenv("CYCLONEDDS_URI") == NULL) {
    char uri[4200], cwd[4096];
    if (getcwd(cwd, sizeof cwd) != NULL) {
      snprintf(uri, sizeof uri, "file://%s/config/cyclonedds/loopback.xml", cwd);
      setenv("CYCLONEDDS_URI", uri, 1);
    }
  }
  bench_pipeline(b.rate);
  bench_program(&b);
  return 0;
}
