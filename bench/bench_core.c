/*
 * bench_core — how fast the core runs a scenario on its own (no DDS): ticks per CPU
 * second and simulated seconds per CPU second, as the `fast` clock would see them
 * without publishing. Reports figures; asserts nothing.
 *
 *   build/bin/bench_core [--scenario NAME|FILE] [--seconds S]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/config.h"
#include "shipsim/measure.h"
#include "shipsim/session.h"

int main(int argc, char **argv)
{
  const char *name = "default";
  double seconds = 3600.0;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--scenario") == 0 && i + 1 < argc)
      name = argv[++i];
    else if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc)
      seconds = atof(argv[++i]);
    else {
      fprintf(stderr, "usage: bench_core [--scenario NAME|FILE] [--seconds S]\n");
      return 2;
    }
  }
  char path[4096];
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_scenario *scenario = NULL;
  if (shipsim_config_find_scenario(name, path, sizeof path) != SHIPSIM_OK ||
      shipsim_config_load_scenario(path, &scenario, &diag) != SHIPSIM_OK) {
    char msg[1024];
    shipsim_diagnostic_format(&diag, msg, sizeof msg);
    fprintf(stderr, "bench_core: %s\n", msg);
    return 2;
  }
  shipsim_session *session = shipsim_session_create(scenario, &diag);
  if (session == NULL) {
    fprintf(stderr, "bench_core: %s\n", diag.message);
    return 2;
  }
  const long ticks = (long)(seconds * 1e9 / (double)shipsim_session_tick_ns(session));
  shipsim_event e;
  double start = shipsim_cpu_seconds();
  for (long k = 0; k < ticks; k++) {
    if (shipsim_session_step(session) != SHIPSIM_OK) {
      fprintf(stderr, "bench_core: integrator failure at tick %ld\n", k);
      return 1;
    }
    while (shipsim_session_pop_event(session, &e)) {
    }
  }
  double cpu = shipsim_cpu_seconds() - start;
  long steps = 0, rhs = 0;
  shipsim_vessel_solver_stats(shipsim_session_vessel(session, 0), &steps, &rhs);
  printf("scenario %s: %ld ticks (%.0f s simulated, %u vessel(s)) in %.3f s CPU\n",
         scenario->name, ticks, seconds, shipsim_session_vessel_count(session), cpu);
  printf("  %.0f ticks per CPU second, %.0f x real time\n", (double)ticks / cpu, seconds / cpu);
  printf("  integrator: %ld steps, %ld right-hand-side evaluations (%.2f steps per tick)\n", steps,
         rhs, (double)steps / (double)ticks);
  shipsim_session_destroy(&session);
  shipsim_config_free_scenario(&scenario);
  return 0;
}
