/*
 * helm_app.h — what the three ways of running shipsim-helm share: the options, the link,
 * the world as the server publishes it, this console's orders, and the steps of giving
 * an order: ask for the groups it needs if they are free, send it, wait for the answer.
 */
#ifndef SHIPSIM_HELM_APP_H
#define SHIPSIM_HELM_APP_H

#include "client_options.h"
#include "helm.h"
#include "helm_link.h"

#define HELM_MAX_ONE_SHOT 4
#define HELM_LINE_QUIT 100   /* helm_app_line: the line was "quit" */

typedef struct helm_options {
  shipsim_common_options common;
  double wait_s;              /* for the server */
  double answer_s;            /* for each answer */
  bool line_mode;             /* --stdin */
  helm_action orders[HELM_MAX_ONE_SHOT];   /* one-shot orders, in the order given */
  unsigned order_count;
} helm_options;

typedef struct helm_app {
  helm_options options;
  volatile int *stop;
  helm_link *link;
  helm_world world;
  helm_orders orders;
  char taken[HELM_MAX_GROUPS][32];   /* groups this process asked for and got */
  unsigned taken_count;
  unsigned resync;                   /* world.resync when the orders were last re-taken */
  char line[256];
} helm_app;

/* Mirror what is in force for every group this station does not hold (bumpless); and,
 * for the groups it holds too, when world.resync says the orders in force changed behind
 * its back (a refusal, a reset, a scenario load, a timeline order). */
void helm_app_mirror(helm_app *app);

/* Before leaving: if this station holds steering with a non-follow-up tiller held to
 * port or starboard, let go of it (tiller 0, the rudder stops where it is) and wait for
 * the answer. Returns 1 with the answer in text if it sent that, 0 if nothing was held. */
int helm_app_let_go(helm_app *app, char *text, size_t size);

/* Poll until a VesselState of the vessel has arrived (up to the --wait time). */
bool helm_app_wait_state(helm_app *app);

/* Ask for each of the groups this station does not hold. Returns 0, or 1 with the
 * refusal in text. */
int helm_app_take(helm_app *app, char groups[][32], unsigned count, char *text, size_t size);

/* Give back a group (or, with "", every group this process took). */
int helm_app_release(helm_app *app, const char *group, char *text, size_t size);
void helm_app_release_all(helm_app *app);

/* Take what the command needs, send it, wait for the answer; text: "ok #N code: ..." or
 * "refused #N code field: ...". Returns 0 (applied) or 1. */
int helm_app_command(helm_app *app, const helm_command *command, char *text, size_t size);

/* One line of the protocol: 0 done, 1 refused or not answered, 2 not understood,
 * HELM_LINE_QUIT for quit. text: the answer line ("" for a blank line). */
int helm_app_line(helm_app *app, const char *line, char *text, size_t size);

/* "status t=... hdg=... ..." */
void helm_app_status_line(const helm_app *app, char *text, size_t size);

/* The ncurses console (helm_screen.c). Returns the exit status. */
int helm_screen_run(helm_app *app);

#endif
