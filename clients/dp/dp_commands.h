/* dp_commands.h — the sub-commands of shipsim-dp (dp_main.c dispatches). */
#ifndef SHIPSIM_DP_COMMANDS_H
#define SHIPSIM_DP_COMMANDS_H

#include <stdbool.h>

#include "shipsim/dp_controller.h"
#include "shipsim/dp_reference.h"

/* `shipsim-dp bench ...` (dp_bench.c) and `shipsim-dp tune ...` (dp_tune.c): in-process,
 * no DDS. Return the exit status. */
int shipsim_dp_bench_main(int argc, char **argv);
int shipsim_dp_tune_main(int argc, char **argv);

/* `shipsim-dp [run] ...` (dp_station_main.c): the station over DDS. */
int shipsim_dp_station_main(int argc, char **argv);

/* Load the vessel `name` (found by shipsim_dp_find_vessel); prints why not and returns
 * NULL. path receives the file used (dp_run_options.c). */
struct shipsim_vessel_config *shipsim_dp_load_vessel(const char *program, const char *name,
                                                     char *path, unsigned size);

/* The options `bench` and `tune` share (dp_run_options.c). */
typedef struct shipsim_dp_run_options {
  const char *vessel_name;      /* --vessel NAME|FILE (default "osv") */
  long seed;                    /* --seed N (default 1) */
  bool json;                    /* --json */
} shipsim_dp_run_options;

void shipsim_dp_run_options_init(shipsim_dp_run_options *options);

/* Consume argv[*i] (and its value) if it is --vessel, --seed or --json and return true;
 * --help prints usage and exits 0; a bad value exits with status 2; false otherwise. */
bool shipsim_dp_run_option(const char *program, const char *usage, int argc, char **argv,
                           int *i, shipsim_dp_run_options *options);

/* --omega a,b,c --zeta z --integral-ratio r --reference-omega p,h (dp_gain_options.c):
 * consume argv[*i] (and its value) into gains / reference and return true, or false if it
 * is not one of them. A bad value exits with status 2. */
bool shipsim_dp_gain_option(const char *program, int argc, char **argv, int *i,
                            shipsim_dp_controller_gains *gains,
                            shipsim_dp_reference_limits *reference);

#endif
