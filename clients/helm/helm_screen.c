/*
 * helm_screen.c — the interactive helm console (ncurses; docs/helm.md has the keys).
 *
 * One loop, about 50 times a second: keys, then everything the server has published
 * (helm_link_poll), then the screen five times a second. Orders are sent without waiting
 * for their answer (the answers show in the log), so the console never stalls; an order
 * is sent only for groups this station holds — 'c' asks for them. While a group is not
 * held the console mirrors what is in force, so taking over is bumpless.
 *
 * Non-follow-up "while held": a terminal tells key presses, not releases, so the tiller
 * is held from the first press for NFU_FIRST_HOLD_S (longer than the terminal's
 * auto-repeat delay) and, while the key repeats, until NFU_REPEAT_HOLD_S after the last
 * repeat; space stops it at once.
 */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "client_dds.h"
#include "helm_app.h"
#include "shipsim/scalar_math.h"

#define MPS2KN (3600.0 / 1852.0)
#define NFU_FIRST_HOLD_S 0.6
#define NFU_REPEAT_HOLD_S 0.15
#define DRAW_PERIOD_S 0.2

enum { COLOUR_ALARM = 1, COLOUR_OK, COLOUR_WARN, COLOUR_TITLE };

typedef struct screen {
  helm_app *app;
  char message[200];
  double tiller_release;     /* wall s at which a held NFU tiller is let go */
  bool prompt;               /* ':' typed: reading a protocol line */
  char typed[120];
  size_t typed_length;
} screen;

static void say(screen *s, const char *text)
{
  snprintf(s->message, sizeof s->message, "%s", text);
}

/* Send a command if this station holds what it needs; otherwise say what to do. */
static void order(screen *s, const helm_action *a)
{
  helm_app *app = s->app;
  helm_orders next = app->orders;
  helm_command command;
  char error[200];
  if (helm_orders_apply(&next, a, &app->world.vessel, &app->world.state, &command, error,
                        sizeof error) < 0) {
    say(s, error);
    return;
  }
  char groups[HELM_MAX_GROUPS][32];
  unsigned n = helm_command_groups(&command, groups);
  for (unsigned k = 0; k < n; k++) {
    if (!helm_holds(&app->world, helm_link_station(app->link), groups[k])) {
      snprintf(error, sizeof error, "you do not have control of %.31s: press c to ask for it",
               groups[k]);
      say(s, error);
      return;
    }
  }
  app->orders = next;
  if (helm_link_send(app->link, &command) == 0)
    say(s, "the order could not be written");
  else
    s->message[0] = '\0';
}

static void take(screen *s)
{
  char groups[HELM_MAX_GROUPS][32];
  unsigned n = helm_default_groups(&s->app->world.vessel, groups);
  for (unsigned k = 0; k < n; k++)
    if (!helm_holds(&s->app->world, helm_link_station(s->app->link), groups[k]))
      helm_link_control(s->app->link, HELM_CONTROL_REQUEST, groups[k]);
  say(s, "asked for control (the answer shows below)");
}

static void release(screen *s)
{
  helm_link_control(s->app->link, HELM_CONTROL_RELEASE, "all");
  say(s, "gave control back; the orders in force stay");
}

static helm_action action(helm_action_kind kind, double value, int step)
{
  helm_action a;
  memset(&a, 0, sizeof a);
  a.kind = kind;
  a.value = value;
  a.step = step;
  a.propulsor = -1;
  return a;
}

static void tiller(screen *s, int direction, double now)
{
  const bool repeat = s->app->orders.mode == HELM_NON_FOLLOW_UP &&
                      s->app->orders.tiller == direction && s->tiller_release > now;
  if (!repeat) {
    helm_action a = action(HELM_TILLER, 0.0, direction);
    order(s, &a);
    s->tiller_release = now + NFU_FIRST_HOLD_S;
  } else if (s->tiller_release < now + NFU_REPEAT_HOLD_S) {
    s->tiller_release = now + NFU_REPEAT_HOLD_S;
  }
}

/* Left / right by mode: rudder, tiller or set heading. */
static void sideways(screen *s, int direction, bool coarse, double now)
{
  switch (s->app->orders.mode) {
  case HELM_FOLLOW_UP: {
    helm_action a = action(HELM_RUDDER_BY, direction * (coarse ? 5.0 : 1.0) * SHIPSIM_DEG, 0);
    order(s, &a);
    return;
  }
  case HELM_NON_FOLLOW_UP:
    tiller(s, direction, now);
    return;
  case HELM_AUTOPILOT: {
    helm_action a = action(HELM_HEADING_BY, direction * (coarse ? 10.0 : 1.0) * SHIPSIM_DEG, 0);
    order(s, &a);
    return;
  }
  }
}

static void prompt_key(screen *s, int key)
{
  if (key == '\n' || key == KEY_ENTER) {
    s->typed[s->typed_length] = '\0';
    helm_action a;
    char error[200];
    int parsed = helm_parse_line(s->typed, &a, error, sizeof error);
    s->prompt = false;
    s->typed_length = 0;
    if (parsed < 0) {
      say(s, error);
    } else if (parsed > 0) {
      if (a.kind == HELM_TAKE && a.group[0] != '\0')
        helm_link_control(s->app->link, HELM_CONTROL_REQUEST, a.group);
      else if (a.kind == HELM_TAKE)
        take(s);
      else if (a.kind == HELM_RELEASE)
        helm_link_control(s->app->link, HELM_CONTROL_RELEASE,
                          a.group[0] != '\0' ? a.group : "all");
      else if (a.kind == HELM_QUIT)
        *s->app->stop = 1;
      else if (a.kind != HELM_STATUS && a.kind != HELM_WAIT)
        order(s, &a);
    }
  } else if (key == 27) {
    s->prompt = false;
    s->typed_length = 0;
  } else if ((key == KEY_BACKSPACE || key == 127 || key == 8) && s->typed_length > 0) {
    s->typed_length--;
  } else if (key >= 32 && key < 127 && s->typed_length + 1 < sizeof s->typed) {
    s->typed[s->typed_length++] = (char)key;
  }
}

static void key(screen *s, int k, double now)
{
  if (s->prompt) {
    prompt_key(s, k);
    return;
  }
  helm_action a;
  switch (k) {
  case KEY_LEFT: sideways(s, -1, false, now); break;
  case KEY_RIGHT: sideways(s, 1, false, now); break;
  case KEY_SLEFT:
  case '[': sideways(s, -1, true, now); break;
  case KEY_SRIGHT:
  case ']': sideways(s, 1, true, now); break;
  case '0':
    a = action(HELM_RUDDER, 0.0, 0);
    order(s, &a);
    break;
  case ' ':
    if (s->app->orders.mode == HELM_NON_FOLLOW_UP) {
      a = action(HELM_TILLER, 0.0, 0);
      order(s, &a);
      s->tiller_release = 0.0;
    }
    break;
  case KEY_UP:
  case KEY_DOWN:
    a = action(HELM_TELEGRAPH_BY, 0.0, k == KEY_UP ? 1 : -1);
    order(s, &a);
    break;
  case 'f':
  case 'n':
  case 'a':
    a = action(HELM_MODE, 0.0, 0);
    a.mode = k == 'f' ? HELM_FOLLOW_UP : k == 'n' ? HELM_NON_FOLLOW_UP : HELM_AUTOPILOT;
    order(s, &a);
    break;
  case '+':
  case '-':
    a = action(HELM_ROT_LIMIT_BY, (k == '+' ? 5.0 : -5.0) * SHIPSIM_DEG / 60.0, 0);
    order(s, &a);
    break;
  case '>':
  case '<':
    a = action(HELM_RUDDER_LIMIT_BY, (k == '>' ? 5.0 : -5.0) * SHIPSIM_DEG, 0);
    order(s, &a);
    break;
  case 'c': take(s); break;
  case 'x': release(s); break;
  case ':':
    s->prompt = true;
    s->typed_length = 0;
    break;
  case 'q': *s->app->stop = 1; break;
  default: break;
  }
}

/* ---- drawing ----------------------------------------------------------------------- */

static const char *mode_name(helm_mode m)
{
  return m == HELM_AUTOPILOT ? "AUTOPILOT" : m == HELM_NON_FOLLOW_UP ? "NON-FOLLOW-UP" : "FOLLOW-UP";
}

static void banner(const screen *s, int row)
{
  const helm_world *w = &s->app->world;
  const char *me = helm_link_station(s->app->link);
  move(row, 0);
  clrtoeol();
  if (w->silent) {
    attron(COLOR_PAIR(COLOUR_ALARM) | A_BOLD);
    printw(" SERVER SILENT: no vessel state for %d ms - your orders are kept ",
           500);
    attroff(COLOR_PAIR(COLOUR_ALARM) | A_BOLD);
  } else if (w->alarm_count > 0) {
    attron(COLOR_PAIR(COLOUR_ALARM) | A_BOLD);
    printw(" ALARM: %.*s ", COLS - 10, w->alarm[w->alarm_count - 1]);
    attroff(COLOR_PAIR(COLOUR_ALARM) | A_BOLD);
  }
  move(row + 1, 0);
  clrtoeol();
  printw(" CONTROL ");
  for (unsigned k = 0; k < w->group_count; k++) {
    const bool mine = strcmp(w->holder[k], me) == 0;
    int colour = mine ? COLOUR_OK : COLOUR_WARN;
    attron(COLOR_PAIR(colour) | (mine ? A_BOLD : 0));
    printw(" %s: %s ", w->group[k], mine ? "YOU" : w->holder[k][0] != '\0' ? w->holder[k] : "nobody");
    attroff(COLOR_PAIR(colour) | A_BOLD);
  }
  if (!helm_holds(w, me, "steering"))
    printw("  (c: ask for control)");
}

static void draw(const screen *s)
{
  const helm_app *app = s->app;
  const helm_world *w = &app->world;
  const helm_actuals *st = &w->state;
  const helm_orders *o = &app->orders;
  erase();
  attron(COLOR_PAIR(COLOUR_TITLE) | A_BOLD);
  mvprintw(0, 0, " shipsim-helm  %s  %s ", w->vessel.id, w->vessel.name);
  attroff(COLOR_PAIR(COLOUR_TITLE) | A_BOLD);
  const double t = (double)st->sim_time_ns * 1e-9;
  printw("  station %s   t %02d:%02d:%05.2f  %s", helm_link_station(app->link),
         (int)floor(t / 3600.0), (int)floor(fmod(t, 3600.0) / 60.0), fmod(t, 60.0), w->run_state);
  banner(s, 1);
  if (!st->known) {
    mvprintw(4, 2, "waiting for the state of '%s' ...", w->vessel.id);
  } else {
    mvprintw(4, 2, "HEADING  %05.1f deg        RATE OF TURN  %+6.1f deg/min",
             st->heading / SHIPSIM_DEG, st->rate_of_turn / SHIPSIM_DEG * 60.0);
    mvprintw(5, 2, "SPEED    %5.2f kn through water   %5.2f kn over ground   course %05.1f deg",
             st->speed_through_water * MPS2KN, st->speed_over_ground * MPS2KN,
             st->course_over_ground / SHIPSIM_DEG);
    for (unsigned r = 0; r < st->rudder_count; r++)
      mvprintw(7 + (int)r, 2, "RUDDER%u  order %+5.1f deg   actual %+5.1f deg%s", r,
               st->rudder_order[r] / SHIPSIM_DEG, st->rudder_angle[r] / SHIPSIM_DEG,
               st->rudder_failed[r] ? "   FAILED" : "");
    int row = 8 + (int)st->rudder_count;
    mvprintw(row++, 2, "STEERING %s", mode_name(st->mode));
    if (st->mode == HELM_AUTOPILOT)
      printw("   set %05.1f deg   ROT limit %.1f deg/min   rudder limit %.0f deg",
             st->heading_order / SHIPSIM_DEG, st->rot_limit / SHIPSIM_DEG * 60.0,
             st->rudder_limit / SHIPSIM_DEG);
    else if (st->mode == HELM_NON_FOLLOW_UP)
      printw("   tiller %s", st->tiller < 0 ? "PORT" : st->tiller > 0 ? "STARBOARD" : "hold");
    row++;
    for (unsigned p = 0; p < st->propulsor_count && p < w->vessel.propulsor_count; p++) {
      const helm_propulsor *hp = &w->vessel.propulsors[p];
      const char *step = hp->step_count > 0 ? helm_step_name(&w->vessel, p, o->telegraph[p]) : NULL;
      mvprintw(row++, 2, "%-12.12s %-18s order %6.1f rpm   actual %6.1f rpm%s", hp->name,
               step != NULL ? step : "", st->rpm_order[p], st->rpm[p],
               st->propulsor_failed[p] ? "   FAILED" : "");
    }
    row++;
    if (w->environment_known)
      mvprintw(row++, 2, "WIND     %4.1f m/s (%4.1f kn) from %03.0f deg     CURRENT %4.2f m/s "
               "(%3.1f kn) setting %03.0f deg",
               w->wind_speed, w->wind_speed * MPS2KN, w->wind_direction / SHIPSIM_DEG,
               w->current_speed, w->current_speed * MPS2KN, w->current_direction / SHIPSIM_DEG);
    row++;
    for (unsigned k = 0; k < w->log_count && row < LINES - 4; k++)
      mvprintw(row++, 2, "%.*s", COLS - 4, w->log[k]);
  }
  mvprintw(LINES - 3, 0, " %s", s->message);
  mvprintw(LINES - 2, 0, " <- -> rudder 1 deg (NFU: tiller, AP: heading)  [ ] 5 deg  0 midships  "
           "up/down telegraph  f/n/a mode");
  mvprintw(LINES - 1, 0, " +/- ROT limit  </> rudder limit  space stop tiller  c take control  "
           "x release  : command  q quit");
  if (s->prompt) {
    mvprintw(LINES - 3, 0, " : %.*s", (int)s->typed_length, s->typed);
    clrtoeol();
  }
  refresh();
}

int helm_screen_run(helm_app *app)
{
  screen s;
  memset(&s, 0, sizeof s);
  s.app = app;
  initscr();
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  timeout(20);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(COLOUR_ALARM, COLOR_WHITE, COLOR_RED);
    init_pair(COLOUR_OK, COLOR_BLACK, COLOR_GREEN);
    init_pair(COLOUR_WARN, COLOR_BLACK, COLOR_YELLOW);
    init_pair(COLOUR_TITLE, COLOR_WHITE, COLOR_BLUE);
  }
  say(&s, "waiting for the server ...");
  double next_draw = 0.0;
  bool started = false;
  char error[200];
  while (!*app->stop) {
    const double now = shipsim_client_now();
    int k = getch();
    if (k != ERR && (started || k == 'q'))
      key(&s, k, now);
    helm_link_poll(app->link, &app->world);
    if (!started && app->world.server_known && app->world.vessel.known) {
      started = helm_link_start(app->link, &app->world, 1.0, error, sizeof error);
      say(&s, started ? "" : error);
    }
    helm_app_mirror(app);
    if (app->orders.mode == HELM_NON_FOLLOW_UP && app->orders.tiller != 0 &&
        s.tiller_release > 0.0 && now > s.tiller_release) {
      helm_action a = action(HELM_TILLER, 0.0, 0);
      order(&s, &a);
      s.tiller_release = 0.0;
    }
    if (now >= next_draw) {
      draw(&s);
      next_draw = now + DRAW_PERIOD_S;
    }
  }
  endwin();
  /* Nobody holds a tiller once this console has gone: let go of it first. Leaving (the
   * link disposes the heartbeat) then gives back whatever this station holds. */
  if (started)
    helm_app_let_go(app, error, sizeof error);
  return 0;
}
