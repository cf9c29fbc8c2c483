/*
 * shipsim-validate — IMO standard manoeuvres on the core alone (no DDS), as fast as the
 * CPU allows.
 *
 *   shipsim-validate MANOEUVRE [options]      one manoeuvre: a table, or --json
 *   shipsim-validate imo [options]            the IMO MSC.137(76) set, progress on stderr
 *
 * How it is built (library shipsim_validate, one file per concern):
 *   validate_main.c      this file: options, the table of subcommands, output, exit codes
 *   validate_run.c       run a vessel on the core: load, equilibrium search for the
 *                        approach speed, straight approach, orders, recorded ticks, CSV
 *   validate_turning.c   turning circle and initial turning
 *   validate_zigzag.c    zigzag delta/psi
 *   validate_stopping.c  crash stop, full astern from full ahead
 *   validate_spiral.c    Dieudonne spiral
 *   validate_imo.c       the MSC.137(76) criteria
 *   validate_report.c    table and JSON (jansson);  validate_plot.c  gnuplot PNGs
 * To add a subcommand (a `seakeeping` one, say): write validate_seakeeping.c with a
 * function of type validate_manoeuvre (validate.h) that opens the ship with
 * validate_ship_open(), runs it with validate_ship_step() and fills a validate_result;
 * declare it in validate.h, add a row to `commands` below, and add the file to
 * server/validate/CMakeLists.txt. Output, options and exit codes then come for free.
 *
 * Exit status: 0 the manoeuvre ran (whether or not the ship meets the IMO criteria:
 * that is a result, reported as imo_pass), 1 a runtime failure (the integrator, a speed
 * the engines cannot hold, gnuplot), 2 bad usage or a bad vessel file.
 */
#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "validate.h"
#include "validate_seakeeping.h"
#include "shipsim/measure.h"

typedef struct command {
  const char *name;
  const char *summary;
  validate_manoeuvre run;
} command;

static const command commands[] = {
    {"turning", "turning circle (35 deg unless --rudder-deg)", validate_turning},
    {"zigzag", "zigzag delta/psi (10/10 unless --rudder-deg, --heading-deg)", validate_zigzag},
    {"initial-turning", "10 deg rudder: distance run to 10 deg of heading change",
     validate_initial_turning},
    {"stopping", "full astern from full ahead: track reach", validate_stopping},
    {"spiral", "Dieudonne spiral: steady yaw rate against rudder angle", validate_spiral},
};
#define COMMAND_COUNT (sizeof commands / sizeof commands[0])

static void usage(FILE *out)
{
  fprintf(out,
          "usage: shipsim-validate MANOEUVRE [options]\n"
          "       shipsim-validate imo [options]   (the IMO MSC.137(76) set)\n"
          "       shipsim-validate seakeeping [options]   (a vessel in a given sea; --help)\n\n"
          "manoeuvres:\n");
  for (size_t i = 0; i < COMMAND_COUNT; i++)
    fprintf(out, "  %-16s %s\n", commands[i].name, commands[i].summary);
  fprintf(out,
          "\noptions:\n"
          "  --vessel NAME|FILE     vessel under config/vessels, or a .yaml path (s175)\n"
          "  --speed-kn V           approach speed (default: the vessel's full ahead)\n"
          "  --rudder-deg A         rudder (or steering azimuth) angle\n"
          "  --heading-deg H        zigzag heading change (default: the rudder angle)\n"
          "  --rudder-rate-dps R    steering gear rate (default: the vessel's)\n"
          "  --side port|starboard  first helm to (starboard)\n"
          "  --tick S               integration tick, s (default: the time to sail %g L)\n"
          "  --json                 one JSON object on stdout instead of the table\n"
          "  --csv FILE             the time series\n"
          "  --plot FILE.png        trajectory (and heading/rudder) with gnuplot\n"
          "  --quiet                no progress on stderr\n"
          "  --domain N             accepted for uniformity; shipsim-validate uses no DDS\n"
          "  --help\n"
          "\n"
          "exit status: 0 the manoeuvre ran (pass or fail is in the result: imo_pass),\n"
          "1 it could not be run (integrator, a speed the engines cannot hold, gnuplot),\n"
          "2 bad usage or a bad vessel file\n",
          VALIDATE_TICK_LENGTHS);
}

static bool parse_number(const char *text, double *out)
{
  char *end = NULL;
  errno = 0;
  double x = strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !isfinite(x))
    return false;
  *out = x;
  return true;
}

typedef struct arguments {
  validate_options options;
  const char *command;
  const char *csv, *plot;
  bool json, quiet;
} arguments;

static int parse(int argc, char **argv, arguments *a)
{
  validate_options_init(&a->options);
  a->options.progress = stderr;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i];
    const char *value = i + 1 < argc ? argv[i + 1] : NULL;
    double *number = NULL;
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
      usage(stdout);
      exit(0);
    } else if (strcmp(arg, "--json") == 0) {
      a->json = true;
    } else if (strcmp(arg, "--quiet") == 0) {
      a->quiet = true;
    } else if (arg[0] == '-' && value == NULL) {
      fprintf(stderr, "shipsim-validate: %s needs a value\n", arg);
      return 2;
    } else if (strcmp(arg, "--vessel") == 0) {
      a->options.vessel = argv[++i];
    } else if (strcmp(arg, "--csv") == 0) {
      a->csv = argv[++i];
    } else if (strcmp(arg, "--plot") == 0) {
      a->plot = argv[++i];
    } else if (strcmp(arg, "--side") == 0) {
      i++;
      if (strcmp(value, "starboard") == 0)
        a->options.side = 1;
      else if (strcmp(value, "port") == 0)
        a->options.side = -1;
      else {
        fprintf(stderr, "shipsim-validate: --side must be port or starboard, got '%s'\n", value);
        return 2;
      }
    } else if (strcmp(arg, "--speed-kn") == 0) {
      number = &a->options.speed_kn;
    } else if (strcmp(arg, "--rudder-deg") == 0) {
      number = &a->options.rudder_deg;
    } else if (strcmp(arg, "--heading-deg") == 0) {
      number = &a->options.heading_deg;
    } else if (strcmp(arg, "--rudder-rate-dps") == 0) {
      number = &a->options.rudder_rate_dps;
    } else if (strcmp(arg, "--tick") == 0) {
      number = &a->options.tick;
    } else if (strcmp(arg, "--domain") == 0) {
      double ignored;
      if (!parse_number(argv[++i], &ignored)) {
        fprintf(stderr, "shipsim-validate: --domain needs a number, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (arg[0] == '-') {
      fprintf(stderr, "shipsim-validate: unknown option '%s' (see --help)\n", arg);
      return 2;
    } else if (a->command == NULL) {
      a->command = arg;
    } else {
      fprintf(stderr, "shipsim-validate: one manoeuvre at a time, got '%s' and '%s'\n",
              a->command, arg);
      return 2;
    }
    if (number != NULL && !parse_number(argv[++i], number)) {
      fprintf(stderr, "shipsim-validate: %s needs a number, got '%s'\n", arg, argv[i]);
      return 2;
    }
  }
  if (a->command == NULL) {
    usage(stderr);
    return 2;
  }
  if (isfinite(a->options.speed_kn) && !(a->options.speed_kn > 0.0)) {
    fprintf(stderr, "shipsim-validate: --speed-kn must be > 0\n");
    return 2;
  }
  if (a->quiet)
    a->options.progress = NULL;
  return 0;
}

/* Run one manoeuvre into r. Returns the exit status. */
static int run_one(validate_manoeuvre run, const validate_options *o, validate_result *r)
{
  validate_error error = {0};
  validate_result_init(r);
  const double start = shipsim_cpu_seconds();
  if (run(o, r, &error) != 0) {
    fprintf(stderr, "shipsim-validate: %s\n", error.message);
    return error.status != 0 ? error.status : 1;
  }
  r->cpu_s = shipsim_cpu_seconds() - start;
  return 0;
}

static int print_result(const arguments *a, const validate_result *r)
{
  if (a->json) {
    char *text = validate_json(r);
    if (text == NULL) {
      fprintf(stderr, "shipsim-validate: cannot build the JSON output\n");
      return 1;
    }
    printf("%s\n", text);
    free(text);
  } else {
    validate_print_table(stdout, r);
  }
  return 0;
}

/* The IMO set: each standard manoeuvre once (turning both ways), as one report. */
static int run_imo_set(const arguments *a)
{
  struct entry {
    validate_manoeuvre run;
    double rudder;
    double heading;
    int side;
  } set[] = {
      {validate_turning, 35.0, NAN, 1},         {validate_turning, 35.0, NAN, -1},
      {validate_initial_turning, 10.0, NAN, 1}, {validate_zigzag, 10.0, 10.0, 1},
      {validate_zigzag, 10.0, 10.0, -1},        {validate_zigzag, 20.0, 20.0, 1},
      {validate_stopping, NAN, NAN, 1},
  };
  const size_t count = sizeof set / sizeof set[0];
  json_t *all = json_object(), *results = json_array();
  int overall = 1;
  for (size_t i = 0; i < count; i++) {
    validate_options o = a->options;
    o.rudder_deg = set[i].rudder;
    o.heading_deg = set[i].heading;
    o.side = set[i].side;
    validate_result r;
    int status = run_one(set[i].run, &o, &r);
    if (status != 0) {
      validate_result_free(&r);
      json_decref(all);
      json_decref(results);
      return status;
    }
    if (a->options.progress != NULL)
      fprintf(a->options.progress, "imo %zu/%zu: %s %s done (%.0f s simulated, %.3f s CPU)\n",
              i + 1, count, r.manoeuvre, r.side > 0 ? "starboard" : "port", r.simulated_s,
              r.cpu_s);
    if (r.imo_pass == 0)
      overall = 0;
    if (a->json) {
      char *text = validate_json(&r);
      json_t *object = text != NULL ? json_loads(text, 0, NULL) : NULL;
      free(text);
      if (object != NULL)
        json_array_append_new(results, object);
      if (i == 0)
        json_object_set_new(all, "vessel", json_string(r.vessel));
    } else {
      validate_print_table(stdout, &r);
      printf("\n");
    }
    validate_result_free(&r);
  }
  if (a->json) {
    json_object_set_new(all, "results", results);
    json_object_set_new(all, "imo_pass", json_boolean(overall));
    char *text = json_dumps(all, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(6));
    if (text != NULL)
      printf("%s\n", text);
    free(text);
  } else {
    json_decref(results);
    printf("IMO MSC.137(76) overall: %s\n", overall ? "meets the criteria" : "FAILS the criteria");
  }
  json_decref(all);
  return 0;
}

int main(int argc, char **argv)
{
  /* Subcommands with their own options. */
  if (argc > 1 && strcmp(argv[1], "seakeeping") == 0)
    return shipsim_validate_seakeeping(argc - 1, argv + 1);
  arguments a;
  memset(&a, 0, sizeof a);
  int status = parse(argc, argv, &a);
  if (status != 0)
    return status;
  if (strcmp(a.command, "imo") == 0) {
    if (a.csv != NULL || a.plot != NULL) {
      fprintf(stderr, "shipsim-validate: --csv and --plot take one manoeuvre, not 'imo'\n");
      return 2;
    }
    return run_imo_set(&a);
  }
  const command *c = NULL;
  for (size_t i = 0; i < COMMAND_COUNT; i++)
    if (strcmp(commands[i].name, a.command) == 0)
      c = &commands[i];
  if (c == NULL) {
    fprintf(stderr, "shipsim-validate: unknown manoeuvre '%s' (see --help)\n", a.command);
    return 2;
  }
  validate_result r;
  status = run_one(c->run, &a.options, &r);
  if (status == 0)
    status = print_result(&a, &r);
  validate_error error = {0};
  if (status == 0 && a.csv != NULL && validate_write_csv(&r, a.csv, &error) != 0) {
    fprintf(stderr, "shipsim-validate: %s\n", error.message);
    status = error.status;
  }
  if (status == 0 && a.plot != NULL && validate_plot(&r, a.plot, &error) != 0) {
    fprintf(stderr, "shipsim-validate: %s\n", error.message);
    status = error.status;
  }
  validate_result_free(&r);
  return status;
}
