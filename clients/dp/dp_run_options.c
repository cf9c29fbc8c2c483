/*
 * dp_run_options.c — what the in-process sub-commands `bench` and `tune` share on their
 * command lines (--help, --vessel, --seed, --json), and loading the vessel a sub-command
 * or the station names (dp_commands.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_options.h"
#include "dp_commands.h"
#include "dp_sim.h"
#include "shipsim/config.h"

struct shipsim_vessel_config *shipsim_dp_load_vessel(const char *program, const char *name,
                                                     char *path, unsigned size)
{
  if (shipsim_dp_find_vessel(name, path, size) != SHIPSIM_OK) {
    fprintf(stderr, "%s: no vessel '%s' (a file, or a name under config/vessels)\n", program,
            name);
    return NULL;
  }
  shipsim_vessel_config *v = NULL;
  shipsim_diagnostic d;
  if (shipsim_config_load_vessel(path, &v, &d) != SHIPSIM_OK) {
    char message[1024];
    shipsim_diagnostic_format(&d, message, sizeof message);
    fprintf(stderr, "%s: %s\n", program, message);
    return NULL;
  }
  return v;
}

void shipsim_dp_run_options_init(shipsim_dp_run_options *o)
{
  o->vessel_name = "osv";
  o->seed = 1;
  o->json = false;
}

bool shipsim_dp_run_option(const char *program, const char *usage, int argc, char **argv,
                           int *i, shipsim_dp_run_options *o)
{
  const char *a = argv[*i];
  if (strcmp(a, "--help") == 0) {
    fputs(usage, stdout);
    exit(SHIPSIM_EXIT_OK);
  } else if (strcmp(a, "--vessel") == 0) {
    o->vessel_name = shipsim_option_value(program, argc, argv, i);
  } else if (strcmp(a, "--seed") == 0) {
    o->seed = shipsim_parse_long(program, a, shipsim_option_value(program, argc, argv, i), 0,
                                 1L << 30);
  } else if (strcmp(a, "--json") == 0) {
    o->json = true;
  } else {
    return false;
  }
  return true;
}
