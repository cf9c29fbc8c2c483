/*
 * shipsim-helm — the helm console of a trainee (docs/helm.md). Three ways to run it:
 *
 *   one-shot     shipsim-helm --rudder-deg 10 [--telegraph 3 ...]: asks for the groups
 *                the order needs if they are free, sends the order, waits for the
 *                server's answer, gives the groups back (the order stays in force),
 *                prints the answer, exits 0 (applied) or 1 (refused / no answer).
 *   line         shipsim-helm --stdin (or stdin is not a terminal): one order per line
 *                on standard input, one answer per line on standard output; the groups
 *                an order needs are asked for when free and kept until the end.
 *   console      on a terminal: the ncurses console (helm_screen.c).
 *
 * Exit status: 0 success, 1 a refusal, no answer or no server, 2 bad usage (or, in line
 * mode, a line that was not understood).
 */
#include <math.h>
#include <poll.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "client_dds.h"
#include "client_options.h"
#include "helm.h"
#include "helm_app.h"
#include "helm_link.h"

static const char *program = "shipsim-helm";

static void usage(void)
{
  printf("usage: shipsim-helm [options]\n"
         "The helm console: on a terminal an interactive console; with an order option a\n"
         "one-shot command; with --stdin (or stdin not a terminal) the line protocol.\n\n"
         "One-shot orders (may be combined; one command, applied whole or not at all):\n"
         "  --rudder-deg DEG          follow-up rudder order (+ starboard)\n"
         "  --tiller port|stbd|hold   non-follow-up tiller\n"
         "  --heading-deg DEG         autopilot to this heading, with\n"
         "  --rot-limit-deg-min R     its rate-of-turn limit (deg/min; default the vessel's)\n"
         "  --rudder-limit-deg L      its rudder limit (deg; default the vessel's)\n"
         "  --mode fu|nfu|ap          switch mode bumplessly (ap: hold the present heading)\n"
         "  --telegraph STEP          telegraph step, every propulsor with a telegraph, or\n"
         "  --propulsor P             only propulsor P (also for --rpm)\n"
         "  --rpm RPM                 shaft speed, rev/min\n\n"
         "Other options:\n"
         "  --stdin                   read the line protocol from standard input\n"
         "  --wait S                  wait up to S s for the server (default 10)\n"
         "  --answer-timeout S        wait up to S s for each answer (default 5)\n"
         "%s\nLine protocol (and the console's ':' prompt):\n%s",
         shipsim_common_options_help(), helm_protocol_help);
}

static void add_order(helm_options *o, const char *line)
{
  if (o->order_count == HELM_MAX_ONE_SHOT) {
    fprintf(stderr, "%s: too many orders\n", program);
    exit(SHIPSIM_EXIT_USAGE);
  }
  helm_action *a = &o->orders[o->order_count];
  char error[200];
  if (helm_parse_line(line, a, error, sizeof error) != 1) {
    fprintf(stderr, "%s: %s\n", program, error);
    exit(SHIPSIM_EXIT_USAGE);
  }
  o->order_count++;
}

static void parse(helm_options *o, int argc, char **argv, char *id, unsigned id_size)
{
  memset(o, 0, sizeof *o);
  shipsim_common_options_init(&o->common, "helm", id, id_size);
  o->wait_s = 10.0;
  o->answer_s = 5.0;
  const char *heading = NULL, *rot = NULL, *limit = NULL, *propulsor = NULL;
  const char *telegraph = NULL, *rpm = NULL;
  char line[128];
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage();
      exit(SHIPSIM_EXIT_OK);
    }
    if (shipsim_common_option(&o->common, program, argc, argv, &i))
      continue;
    if (strcmp(a, "--stdin") == 0) {
      o->line_mode = true;
    } else if (strcmp(a, "--wait") == 0) {
      o->wait_s = shipsim_parse_double(program, a, shipsim_option_value(program, argc, argv, &i),
                                       0.1, 3600.0);
    } else if (strcmp(a, "--answer-timeout") == 0) {
      o->answer_s = shipsim_parse_double(program, a,
                                         shipsim_option_value(program, argc, argv, &i), 0.1, 600);
    } else if (strcmp(a, "--rudder-deg") == 0) {
      const char *v = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_double(program, a, v, -1e6, 1e6);
      snprintf(line, sizeof line, "rudder %.30s", v);
      add_order(o, line);
    } else if (strcmp(a, "--tiller") == 0) {
      snprintf(line, sizeof line, "tiller %.20s", shipsim_option_value(program, argc, argv, &i));
      add_order(o, line);
    } else if (strcmp(a, "--mode") == 0) {
      snprintf(line, sizeof line, "mode %.20s", shipsim_option_value(program, argc, argv, &i));
      add_order(o, line);
    } else if (strcmp(a, "--heading-deg") == 0) {
      heading = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_double(program, a, heading, -1e6, 1e6);
    } else if (strcmp(a, "--rot-limit-deg-min") == 0) {
      rot = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_double(program, a, rot, -1e6, 1e6);
    } else if (strcmp(a, "--rudder-limit-deg") == 0) {
      limit = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_double(program, a, limit, -1e6, 1e6);
    } else if (strcmp(a, "--telegraph") == 0) {
      telegraph = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_long(program, a, telegraph, -1000, 1000);
    } else if (strcmp(a, "--rpm") == 0) {
      rpm = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_double(program, a, rpm, -1e6, 1e6);
    } else if (strcmp(a, "--propulsor") == 0) {
      propulsor = shipsim_option_value(program, argc, argv, &i);
      shipsim_parse_long(program, a, propulsor, 0, HELM_MAX_PROPULSORS - 1);
    } else {
      fprintf(stderr, "%s: unknown option '%s' (see --help)\n", program, a);
      exit(SHIPSIM_EXIT_USAGE);
    }
  }
  if ((rot != NULL || limit != NULL) && heading == NULL) {
    fprintf(stderr, "%s: --rot-limit-deg-min and --rudder-limit-deg go with --heading-deg\n",
            program);
    exit(SHIPSIM_EXIT_USAGE);
  }
  if (heading != NULL) {
    snprintf(line, sizeof line, "heading %.30s %.30s %.30s", heading, rot != NULL ? rot : "0",
             limit != NULL ? limit : "0");
    add_order(o, line);
  }
  if (telegraph != NULL && rpm != NULL) {
    fprintf(stderr, "%s: --telegraph and --rpm: order one or the other\n", program);
    exit(SHIPSIM_EXIT_USAGE);
  }
  if (propulsor != NULL && telegraph == NULL && rpm == NULL) {
    fprintf(stderr, "%s: --propulsor goes with --telegraph or --rpm\n", program);
    exit(SHIPSIM_EXIT_USAGE);
  }
  if (telegraph != NULL || rpm != NULL) {
    snprintf(line, sizeof line, "%s %.30s %.10s", telegraph != NULL ? "telegraph" : "rpm",
             telegraph != NULL ? telegraph : rpm, propulsor != NULL ? propulsor : "");
    add_order(o, line);
  }
  unsigned steering = 0;
  for (unsigned k = 0; k < o->order_count; k++)
    steering += o->orders[k].kind != HELM_TELEGRAPH && o->orders[k].kind != HELM_RPM;
  if (steering > 1) {
    fprintf(stderr, "%s: one steering order at a time (--rudder-deg, --tiller, --heading-deg, "
            "--mode)\n", program);
    exit(SHIPSIM_EXIT_USAGE);
  }
  if (o->order_count > 0 && o->line_mode) {
    fprintf(stderr, "%s: --stdin and one-shot orders do not go together\n", program);
    exit(SHIPSIM_EXIT_USAGE);
  }
}

/* ---- one-shot ------------------------------------------------------------------------- */

static int one_shot(helm_app *app)
{
  helm_command command, part;
  memset(&command, 0, sizeof command);
  char error[200];
  bool needs_state = false;
  for (unsigned k = 0; k < app->options.order_count; k++)
    needs_state |= app->options.orders[k].kind == HELM_MODE;
  if (needs_state && !helm_app_wait_state(app)) {
    fprintf(stderr, "%s: no VesselState of '%s' within %g s\n", program, app->world.vessel.id,
            app->options.wait_s);
    return SHIPSIM_EXIT_FAILURE;
  }
  helm_app_mirror(app);
  const helm_orders before = app->orders;
  for (unsigned k = 0; k < app->options.order_count; k++) {
    if (helm_orders_apply(&app->orders, &app->options.orders[k], &app->world.vessel,
                          &app->world.state, &part, error, sizeof error) < 0) {
      fprintf(stderr, "%s: %s\n", program, error);
      return SHIPSIM_EXIT_FAILURE;
    }
    if (part.steering) {
      helm_command engines = command;
      command = part;
      command.engine_count = engines.engine_count;
      memcpy(command.engines, engines.engines, sizeof command.engines);
    }
    for (unsigned e = 0; e < part.engine_count && command.engine_count < HELM_MAX_PROPULSORS; e++)
      command.engines[command.engine_count++] = part.engines[e];
  }
  char text[400];
  int status = helm_app_command(app, &command, text, sizeof text);
  printf("%s\n", text);
  if (status != 0)
    app->orders = before; /* refused: what is in force is what was */
  /* Nobody holds a tiller once this program has gone: let go of it before leaving. */
  if (helm_app_let_go(app, text, sizeof text))
    printf("let go of the tiller: %s\n", text);
  helm_app_release_all(app);
  return status;
}

/* ---- line protocol --------------------------------------------------------------------- */

/* Read a line from stdin into app->line while keeping the station alive (the buffer
 * holds what was read past it). 1 = a line, 0 = end of input. A line longer than the
 * buffer is cut. */
static int read_line(helm_app *app, char *buffer, size_t size, size_t *used)
{
  for (;;) {
    char *newline = memchr(buffer, '\n', *used);
    size_t length = newline != NULL ? (size_t)(newline - buffer) : *used;
    if (newline != NULL || *used + 1 >= size) {
      size_t keep = length < sizeof app->line - 1 ? length : sizeof app->line - 1;
      memcpy(app->line, buffer, keep);
      app->line[keep] = '\0';
      size_t consumed = newline != NULL ? length + 1 : *used;
      memmove(buffer, buffer + consumed, *used - consumed);
      *used -= consumed;
      return 1;
    }
    if (*app->stop)
      return 0;
    struct pollfd fd = {.fd = STDIN_FILENO, .events = POLLIN};
    int ready = poll(&fd, 1, 20);
    helm_link_poll(app->link, &app->world);
    helm_app_mirror(app);
    if (ready <= 0)
      continue;
    ssize_t n = read(STDIN_FILENO, buffer + *used, size - 1 - *used);
    if (n <= 0) { /* end of input: the last line may have no newline */
      if (*used == 0)
        return 0;
      buffer[(*used)++] = '\n';
      continue;
    }
    *used += (size_t)n;
  }
}

static int line_mode(helm_app *app)
{
  char buffer[sizeof app->line];
  size_t used = 0;
  int status = SHIPSIM_EXIT_OK;
  printf("ready %s %s\n", helm_link_station(app->link), app->world.vessel.id);
  fflush(stdout);
  while (read_line(app, buffer, sizeof buffer, &used) == 1) {
    char text[400];
    int rc = helm_app_line(app, app->line, text, sizeof text);
    if (text[0] != '\0')
      printf("%s\n", text);
    fflush(stdout);
    if (rc == HELM_LINE_QUIT)
      break;
    if (rc > status)
      status = rc;
  }
  char text[400]; /* the end of the input: nobody holds a tiller once this program has gone */
  helm_app_let_go(app, text, sizeof text);
  helm_app_release_all(app);
  return status;
}

int main(int argc, char **argv)
{
  helm_app app;
  char id[128];
  memset(&app, 0, sizeof app);
  parse(&app.options, argc, argv, id, sizeof id);
  const bool interactive = app.options.order_count == 0 && !app.options.line_mode &&
                           isatty(STDIN_FILENO) && isatty(STDOUT_FILENO);
  if (app.options.order_count == 0 && !interactive)
    app.options.line_mode = true;
  app.stop = shipsim_client_install_signals();
  dds_entity_t participant =
      shipsim_client_participant(app.options.common.domain, app.options.common.dds_config);
  if (participant < 0)
    return SHIPSIM_EXIT_FAILURE;
  int status = SHIPSIM_EXIT_FAILURE;
  app.link = helm_link_create(participant, app.options.common.station_id,
                              app.options.common.vessel_id);
  helm_orders_init(&app.orders);
  char error[256];
  if (app.link == NULL) {
    fprintf(stderr, "%s: cannot create the DDS entities\n", program);
  } else if (interactive) {
    status = helm_screen_run(&app);
  } else if (!helm_link_start(app.link, &app.world, app.options.wait_s, error, sizeof error)) {
    fprintf(stderr, "%s: %s on domain %d (is shipsim-server running with the same DDS "
            "profile?)\n", program, error, app.options.common.domain);
  } else {
    status = app.options.order_count > 0 ? one_shot(&app) : line_mode(&app);
  }
  helm_link_destroy(&app.link);
  dds_delete(participant);
  return status;
}
