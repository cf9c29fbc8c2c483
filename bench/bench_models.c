/*
 * bench_models — how fast each force model runs one vessel on the core, in calm water:
 * simulated seconds per CPU second, at the server's tick (50 Hz) and at shipsim-validate's
 * (the time to sail 0.01 L), for a straight run followed by a 20 deg turn. Also the
 * whole S-175 turning circle as shipsim-validate runs it (approach included).
 * Reports figures; asserts nothing (machines are shared and noisy).
 *
 *   build/bin/bench_models [--seconds S] [--vessel NAME ...]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "validate.h"
#include "shipsim/measure.h"
#include "shipsim/scalar_math.h"

#define MAX_VESSELS 16

/* Straight for a tenth of the run, then 20 deg of helm; CPU of the ticks alone. */
static int measure(const char *vessel, double tick, double seconds)
{
  validate_options o;
  validate_options_init(&o);
  o.vessel = vessel;
  o.tick = tick;
  validate_result r;
  validate_result_init(&r);
  validate_error error = {0};
  validate_ship *ship = validate_begin(&o, "bench", &r, &error);
  if (ship == NULL) {
    fprintf(stderr, "bench_models: %s: %s\n", vessel, error.message);
    return -1;
  }
  const double used_tick = r.tick;
  const long ticks = lround(seconds / used_tick);
  long steps0 = 0, rhs0 = 0, steps1 = 0, rhs1 = 0;
  shipsim_vessel_solver_stats(validate_ship_vessel(ship), &steps0, &rhs0);
  const double start = shipsim_cpu_seconds();
  for (long k = 0; k < ticks; k++) {
    if (k == ticks / 10)
      validate_ship_helm(ship, 20.0 * SHIPSIM_PI / 180.0);
    if (validate_ship_step(ship, &r, &error) != 0) {
      fprintf(stderr, "bench_models: %s: %s\n", vessel, error.message);
      validate_finish(&ship, &r);
      validate_result_free(&r);
      return -1;
    }
  }
  const double cpu = shipsim_cpu_seconds() - start;
  shipsim_vessel_solver_stats(validate_ship_vessel(ship), &steps1, &rhs1);
  printf("  %-11s %-10s tick %6.3f s: %7.0f s in %7.4f s CPU = %8.0f x real time"
         "  (%.2f steps, %.1f rhs per tick)\n",
         vessel, r.model, used_tick, (double)ticks * used_tick, cpu,
         (double)ticks * used_tick / cpu, (double)(steps1 - steps0) / (double)ticks,
         (double)(rhs1 - rhs0) / (double)ticks);
  validate_finish(&ship, &r);
  validate_result_free(&r);
  return 0;
}

int main(int argc, char **argv)
{
  const char *vessels[MAX_VESSELS] = {"s175", "kvlcc2", "kvlcc2_l7", "osv", "rescue_tug",
                                      "heavy_lift"};
  unsigned count = 6, given = 0;
  double seconds = 1800.0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      seconds = atof(argv[++i]);
    } else if (strcmp(argv[i], "--vessel") == 0 && i + 1 < argc && given < MAX_VESSELS) {
      vessels[given++] = argv[++i];
      count = given;
    } else {
      fprintf(stderr, "usage: bench_models [--seconds S] [--vessel NAME ...]\n");
      return 2;
    }
  }
  if (!(seconds > 0.0)) {
    fprintf(stderr, "bench_models: --seconds must be > 0\n");
    return 2;
  }
  printf("calm water, straight then 20 deg of helm, %.0f s simulated:\n", seconds);
  for (unsigned i = 0; i < count; i++) {
    if (measure(vessels[i], 0.02, seconds) != 0 || measure(vessels[i], NAN, seconds) != 0)
      return 1;
  }
  /* The yardstick: an 800 s S-175 turning circle, as shipsim-validate runs it. */
  validate_options o;
  validate_options_init(&o);
  o.vessel = "s175";
  o.speed_kn = 14.0;
  validate_result r;
  validate_result_init(&r);
  validate_error error = {0};
  const double start = shipsim_cpu_seconds();
  if (validate_turning(&o, &r, &error) != 0) {
    fprintf(stderr, "bench_models: %s\n", error.message);
    return 1;
  }
  const double cpu = shipsim_cpu_seconds() - start;
  printf("S-175 35 deg turning circle at 14 kn (shipsim-validate turning, approach included):\n"
         "  %.0f s of turn (720 deg) in %.1f ms CPU, %.0f x real time for the turn alone\n",
         r.simulated_s, cpu * 1000.0, r.simulated_s / cpu);
  validate_result_free(&r);
  return 0;
}
