/*
 * dp_bench.c — `shipsim-dp bench`: the console's observer, controller and allocation
 * against the core physics and the server's sensor models in-process (dp_sim.h, the
 * same code the station runs; only the transport differs), keeping station in a stated
 * weather case, with figures of merit (dp_trials.h).
 *
 *   shipsim-dp bench --vessel osv --hs 2.5 --wind-mps 12 --current-mps 0.5 --minutes 30
 *                    [--direction-deg D] [--heading-deg H] [--warmup-s S]
 *                    [--fail-thruster N] [--seed N] [--no-wind-feedforward] [--json]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_options.h"
#include "dp_commands.h"
#include "dp_trials.h"
#include "shipsim/config.h"
#include "shipsim/scalar_math.h"

#define PROGRAM "shipsim-dp bench"

static const char usage[] =
    "usage: shipsim-dp bench [--vessel NAME|FILE] [--hs M] [--tp S] [--wind-mps W]\n"
    "                        [--current-mps C] [--no-gusts]\n"
    "                        [--minutes T] [--direction-deg D] [--heading-deg H]\n"
    "                        [--warmup-s S] [--fail-thruster N] [--seed N]\n"
    "                        [--no-wind-feedforward] [--json]\n"
    "                        [--omega S,W,Y] [--zeta Z] [--integral-ratio R]\n"
    "                        [--reference-omega P,H]   (as `shipsim-dp tune` prints them)\n"
    "Keeps station in-process (core physics, the server's sensor models, the console's\n"
    "observer, controller and allocation) and prints footprint_p95_m, heading_p95_deg,\n"
    "max_excursion_m and the thruster utilisation. A JONSWAP sea (Hs, Tp, default 8 s),\n"
    "wind with NORSOK gusts and current all come from D (default 0: north); the vessel\n"
    "heads H (default: into them, = D). Exit 0, 1 (run failed), 2 (bad usage).\n";

int shipsim_dp_bench_main(int argc, char **argv)
{
  shipsim_dp_run_options run;
  shipsim_dp_run_options_init(&run);
  double hs = 0.0, tp = 8.0, wind = 0.0, current = 0.0, minutes = 30.0, direction = 0.0;
  double warmup = 120.0;
  bool gusts = true;
  double heading = NAN;
  long fail = -1;
  bool feedforward = true;
  shipsim_dp_controller_gains gains;
  shipsim_dp_reference_limits reference;
  shipsim_dp_controller_gains_default(&gains);
  shipsim_dp_reference_limits_default(&reference);
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (shipsim_dp_gain_option(PROGRAM, argc, argv, &i, &gains, &reference) ||
        shipsim_dp_run_option(PROGRAM, usage, argc, argv, &i, &run)) {
      continue;
    } else if (strcmp(a, "--hs") == 0) {
      hs = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0, 20);
    } else if (strcmp(a, "--tp") == 0) {
      tp = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 2, 25);
    } else if (strcmp(a, "--no-gusts") == 0) {
      gusts = false;
    } else if (strcmp(a, "--wind-mps") == 0) {
      wind = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0, 60);
    } else if (strcmp(a, "--current-mps") == 0) {
      current = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0, 5);
    } else if (strcmp(a, "--minutes") == 0) {
      minutes = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0.1, 1440);
    } else if (strcmp(a, "--direction-deg") == 0) {
      direction = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), -360, 360);
    } else if (strcmp(a, "--heading-deg") == 0) {
      heading = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), -360, 360);
    } else if (strcmp(a, "--warmup-s") == 0) {
      warmup = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0, 3600);
    } else if (strcmp(a, "--fail-thruster") == 0) {
      fail = shipsim_parse_long(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0, 7);
    } else if (strcmp(a, "--no-wind-feedforward") == 0) {
      feedforward = false;
    } else {
      fprintf(stderr, "%s: unknown option '%s'\n%s", PROGRAM, a, usage);
      return SHIPSIM_EXIT_USAGE;
    }
  }
  char path[1024];
  shipsim_vessel_config *vessel =
      shipsim_dp_load_vessel(PROGRAM, run.vessel_name, path, sizeof path);
  if (vessel == NULL)
    return SHIPSIM_EXIT_USAGE;
  if (fail >= (long)vessel->propulsor_count) {
    fprintf(stderr, "%s: --fail-thruster %ld: '%s' has %u thrusters (0..%u)\n", PROGRAM, fail,
            vessel->name, vessel->propulsor_count, vessel->propulsor_count - 1);
    shipsim_config_free_vessel(&vessel);
    return SHIPSIM_EXIT_USAGE;
  }
  if (isnan(heading))
    heading = direction;
  shipsim_dp_sim_options o = {
      .vessel = vessel,
      .weather = {.hs = hs, .tp = tp, .wind_speed = wind, .current_speed = current,
                  .direction = direction * SHIPSIM_DEG, .gusts = gusts},
      .heading = heading * SHIPSIM_DEG, .seed = (uint64_t)run.seed, .gains = &gains,
      .reference = &reference, .wind_feedforward = feedforward};
  shipsim_dp_keeping_result r;
  char error[256] = "";
  int rc = shipsim_dp_trial_keeping(&o, warmup, minutes * 60.0, (int)fail, &r, error, sizeof error);
  if (rc != SHIPSIM_OK) {
    fprintf(stderr, "%s: %s\n", PROGRAM, error);
    shipsim_config_free_vessel(&vessel);
    return SHIPSIM_EXIT_FAILURE;
  }
  shipsim_dp_model model;
  shipsim_dp_model_from_vessel(vessel, &model);
  if (run.json) {
    printf("{\"vessel\": \"%s\", \"vessel_file\": \"%s\", \"hs_m\": %g, \"tp_s\": %g, "
           "\"wind_mps\": %g, \"gusts\": %s, \"current_mps\": %g, "
           "\"direction_deg\": %g, \"heading_deg\": %g, \"minutes\": %g, \"warmup_s\": %g, "
           "\"fail_thruster\": %ld, \"seed\": %ld, \"wind_feedforward\": %s, "
           "\"footprint_p95_m\": %.3f, \"footprint_lf_p95_m\": %.3f, \"heading_p95_deg\": %.3f, "
           "\"heading_lf_p95_deg\": %.3f, \"max_excursion_m\": %.3f, "
           "\"saturated_fraction\": %.4f, \"capacity_saturated_fraction\": %.4f, "
           "\"alarms_raised\": %u, \"cpu_s\": %.2f, "
           "\"thruster_utilisation\": [",
           vessel->name, path, hs, tp, wind, gusts ? "true" : "false", current, direction, heading,
           minutes, warmup, fail, run.seed,
           feedforward ? "true" : "false", r.footprint_p95, r.footprint_lf_p95,
           r.heading_p95 / SHIPSIM_DEG, r.heading_lf_p95 / SHIPSIM_DEG,
           r.max_excursion, r.saturated_fraction, r.capacity_saturated_fraction,
           r.alarms_raised, r.wall);
    for (unsigned j = 0; j < r.thruster_count; j++)
      printf("%s{\"name\": \"%s\", \"mean\": %.3f, \"max\": %.3f}", j > 0 ? ", " : "",
             model.thrusters[j].name, r.utilisation_mean[j], r.utilisation_max[j]);
    printf("]}\n");
  } else {
    printf("%s (%s): Hs %.1f m Tp %.0f s, wind %.1f m/s%s, current %.2f m/s, all from %.0f deg, "
           "heading %.0f deg, %.0f min after %.0f s%s\n",
           vessel->name, path, hs, tp, wind, gusts ? " gusting" : "", current, direction, heading,
           minutes, warmup,
           fail >= 0 ? " (a thruster fails at the start)" : "");
    printf("  footprint_p95_m %.3f (low-frequency %.3f)  heading_p95_deg %.3f (low-frequency %.3f)  "
           "max_excursion_m %.3f  saturated %.1f %% (capacity %.1f %%)  alarms %u  (%.1f s CPU)\n",
           r.footprint_p95, r.footprint_lf_p95, r.heading_p95 / SHIPSIM_DEG,
           r.heading_lf_p95 / SHIPSIM_DEG, r.max_excursion,
           100.0 * r.saturated_fraction, 100.0 * r.capacity_saturated_fraction,
           r.alarms_raised, r.wall);
    for (unsigned j = 0; j < r.thruster_count; j++)
      printf("  %-26s utilisation mean %5.1f %%  max %5.1f %%%s\n", model.thrusters[j].name,
             100.0 * r.utilisation_mean[j], 100.0 * r.utilisation_max[j],
             (long)j == fail ? "  (failed)" : "");
  }
  shipsim_config_free_vessel(&vessel);
  return SHIPSIM_EXIT_OK;
}
