/* helm_app.c — giving orders: control first, then the order, then the answer (helm_app.h). */
#include "helm_app.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "client_dds.h"
#include "shipsim/scalar_math.h"

#define MPS2KN (3600.0 / 1852.0)

void helm_app_mirror(helm_app *app)
{
  const char *me = helm_link_station(app->link);
  const bool resync = app->world.resync != app->resync;
  app->resync = app->world.resync;
  if (resync || !helm_holds(&app->world, me, "steering"))
    helm_orders_mirror_steering(&app->orders, &app->world.state);
  for (unsigned p = 0; p < app->world.state.propulsor_count; p++) {
    char group[32];
    snprintf(group, sizeof group, "propulsor:%u", p);
    if (resync || !helm_holds(&app->world, me, group) || !app->orders.engine_known[p])
      helm_orders_mirror_engine(&app->orders, p, &app->world.vessel, &app->world.state);
  }
}

bool helm_app_wait_state(helm_app *app)
{
  const double end = shipsim_client_now() + app->options.wait_s;
  while (!app->world.state.known && shipsim_client_now() < end && !*app->stop) {
    helm_link_poll(app->link, &app->world);
    shipsim_client_sleep(0.01);
  }
  return app->world.state.known;
}

static void answer_text(uint64_t id, const shipsim_client_answer *a, char *text, size_t size)
{
  if (!a->answered)
    snprintf(text, size, "refused #%llu no_answer: %s", (unsigned long long)id, a->text);
  else if (a->applied)
    snprintf(text, size, "ok #%llu %s: %s", (unsigned long long)id, a->code, a->text);
  else
    snprintf(text, size, "refused #%llu %s %s: %s", (unsigned long long)id, a->code,
             a->field[0] != '\0' ? a->field : "-", a->text);
}

static bool was_taken(const helm_app *app, const char *group)
{
  for (unsigned k = 0; k < app->taken_count; k++)
    if (strcmp(app->taken[k], group) == 0)
      return true;
  return false;
}

int helm_app_take(helm_app *app, char groups[][32], unsigned count, char *text, size_t size)
{
  const char *me = helm_link_station(app->link);
  text[0] = '\0';
  for (unsigned k = 0; k < count; k++) {
    if (helm_holds(&app->world, me, groups[k]) || was_taken(app, groups[k]))
      continue;
    uint64_t id = helm_link_control(app->link, HELM_CONTROL_REQUEST, groups[k]);
    shipsim_client_answer a;
    helm_link_wait_answer(app->link, &app->world, id, app->options.answer_s, &a);
    answer_text(id, &a, text, size);
    if (!a.answered || !a.applied)
      return 1;
    if (app->taken_count < HELM_MAX_GROUPS)
      snprintf(app->taken[app->taken_count++], sizeof app->taken[0], "%s", groups[k]);
  }
  return 0;
}

int helm_app_release(helm_app *app, const char *group, char *text, size_t size)
{
  uint64_t id = helm_link_control(app->link, HELM_CONTROL_RELEASE, group[0] != '\0' ? group : "all");
  shipsim_client_answer a;
  helm_link_wait_answer(app->link, &app->world, id, app->options.answer_s, &a);
  answer_text(id, &a, text, size);
  for (unsigned k = 0; k < app->taken_count;) {
    if (group[0] == '\0' || strcmp(app->taken[k], group) == 0 ||
        (strcmp(group, "all") == 0) ||
        (strcmp(group, "propulsors") == 0 && strncmp(app->taken[k], "propulsor:", 10) == 0)) {
      memmove(app->taken[k], app->taken[k + 1], sizeof app->taken[0] * (app->taken_count - k - 1));
      app->taken_count--;
    } else {
      k++;
    }
  }
  return a.answered && a.applied ? 0 : 1;
}

void helm_app_release_all(helm_app *app)
{
  char text[300];
  for (unsigned k = app->taken_count; k-- > 0;) {
    char group[32];
    snprintf(group, sizeof group, "%s", app->taken[k]);
    helm_app_release(app, group, text, sizeof text);
  }
  app->taken_count = 0;
}

int helm_app_command(helm_app *app, const helm_command *command, char *text, size_t size)
{
  char groups[HELM_MAX_GROUPS][32];
  unsigned n = helm_command_groups(command, groups);
  if (helm_app_take(app, groups, n, text, size) != 0)
    return 1;
  uint64_t id = helm_link_send(app->link, command);
  if (id == 0) {
    snprintf(text, size, "error: the command could not be written");
    return 1;
  }
  shipsim_client_answer a;
  helm_link_wait_answer(app->link, &app->world, id, app->options.answer_s, &a);
  answer_text(id, &a, text, size);
  return a.answered && a.applied ? 0 : 1;
}

int helm_app_let_go(helm_app *app, char *text, size_t size)
{
  const helm_orders *o = &app->orders;
  const helm_actuals *s = &app->world.state;
  const bool held = (o->mode == HELM_NON_FOLLOW_UP && o->tiller != 0) ||
                    (s->known && s->mode == HELM_NON_FOLLOW_UP && s->tiller != 0);
  const bool mine = helm_holds(&app->world, helm_link_station(app->link), "steering") ||
                    was_taken(app, "steering");
  if (!held || !mine)
    return 0;
  helm_action a;
  memset(&a, 0, sizeof a);
  a.kind = HELM_TILLER;
  a.step = 0;
  a.propulsor = -1;
  helm_orders next = app->orders;
  helm_command command;
  char error[200];
  if (helm_orders_apply(&next, &a, &app->world.vessel, s, &command, error, sizeof error) < 0)
    return 0;
  if (helm_app_command(app, &command, text, size) == 0)
    app->orders = next;
  return 1;
}

void helm_app_status_line(const helm_app *app, char *text, size_t size)
{
  const helm_world *w = &app->world;
  const helm_actuals *s = &w->state;
  static const char *const modes[] = {"fu", "nfu", "ap"};
  if (!s->known) {
    snprintf(text, size, "status no state yet");
    return;
  }
  int n = snprintf(text, size,
                   "status t=%.3f hdg=%.1f rot=%+.1f stw=%.2f sog=%.2f cog=%.1f rudder=%+.2f/%+.2f "
                   "mode=%s",
                   (double)s->sim_time_ns * 1e-9, s->heading / SHIPSIM_DEG,
                   s->rate_of_turn / SHIPSIM_DEG * 60.0, s->speed_through_water * MPS2KN,
                   s->speed_over_ground * MPS2KN, s->course_over_ground / SHIPSIM_DEG,
                   s->rudder_count > 0 ? s->rudder_order[0] / SHIPSIM_DEG : 0.0,
                   s->rudder_count > 0 ? s->rudder_angle[0] / SHIPSIM_DEG : 0.0,
                   (unsigned)s->mode < 3 ? modes[s->mode] : "?");
  if (s->mode == HELM_AUTOPILOT && n > 0 && (size_t)n < size)
    n += snprintf(text + n, size - (size_t)n, " set=%.1f rot_limit=%.1f",
                  s->heading_order / SHIPSIM_DEG, s->rot_limit / SHIPSIM_DEG * 60.0);
  for (unsigned p = 0; p < s->propulsor_count && n > 0 && (size_t)n < size; p++)
    n += snprintf(text + n, size - (size_t)n, " rpm%u=%.1f/%.1f", p, s->rpm_order[p], s->rpm[p]);
  if (n > 0 && (size_t)n < size)
    n += snprintf(text + n, size - (size_t)n, " control=");
  bool any = false;
  for (unsigned k = 0; k < w->group_count && n > 0 && (size_t)n < size; k++) {
    if (strcmp(w->holder[k], helm_link_station(app->link)) != 0)
      continue;
    n += snprintf(text + n, size - (size_t)n, "%s%s", any ? "," : "", w->group[k]);
    any = true;
  }
  if (!any && n > 0 && (size_t)n < size)
    n += snprintf(text + n, size - (size_t)n, "none");
  if (w->silent && n > 0 && (size_t)n < size)
    snprintf(text + n, size - (size_t)n, " SERVER-SILENT");
}

int helm_app_line(helm_app *app, const char *line, char *text, size_t size)
{
  helm_action a;
  char error[256];
  text[0] = '\0';
  int parsed = helm_parse_line(line, &a, error, sizeof error);
  if (parsed == 0)
    return 0;
  if (parsed < 0) {
    snprintf(text, size, "error: %s", error);
    return 2;
  }
  switch (a.kind) {
  case HELM_STATUS:
    helm_app_status_line(app, text, size);
    return 0;
  case HELM_QUIT: {
    char answer[300];
    if (helm_app_let_go(app, answer, sizeof answer))
      snprintf(text, size, "ok quit (let go of the tiller first: %s)", answer);
    else
      snprintf(text, size, "ok quit");
    return HELM_LINE_QUIT;
  }
  case HELM_WAIT: {
    const double end = shipsim_client_now() + a.value;
    while (shipsim_client_now() < end && !*app->stop) {
      helm_link_poll(app->link, &app->world);
      helm_app_mirror(app);
      shipsim_client_sleep(0.01);
    }
    snprintf(text, size, "ok waited %g s", a.value);
    return 0;
  }
  case HELM_TAKE: {
    char groups[HELM_MAX_GROUPS][32];
    unsigned n = 1;
    if (a.group[0] != '\0')
      snprintf(groups[0], sizeof groups[0], "%s", a.group);
    else
      n = helm_default_groups(&app->world.vessel, groups);
    if (helm_app_take(app, groups, n, text, size) != 0)
      return 1;
    if (text[0] == '\0')
      snprintf(text, size, "ok held already");
    return 0;
  }
  case HELM_RELEASE:
    return helm_app_release(app, a.group, text, size);
  default:
    break;
  }
  helm_app_mirror(app);
  helm_orders next = app->orders;
  helm_command command;
  if (helm_orders_apply(&next, &a, &app->world.vessel, &app->world.state, &command, error,
                        sizeof error) < 0) {
    snprintf(text, size, "error: %s", error);
    return 1;
  }
  /* The orders change only when the server has taken them: a refused (or unanswered)
   * order leaves them as they are in force, so it cannot stick and spoil the next. */
  const int rc = helm_app_command(app, &command, text, size);
  if (rc == 0)
    app->orders = next;
  return rc;
}
