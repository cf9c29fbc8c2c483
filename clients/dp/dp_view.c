/*
 * dp_view.c — the DP console's operator view (ncurses; dp_view.h). No DDS: it draws the
 * console's state and turns keys into line-protocol commands.
 *
 *   +-- position deviation (north up) ---+  mode, setpoint, estimate, deviation
 *   |          . . . alarm circle        |  heading deviation bar (+-alarm limit)
 *   |        .  . warning circle         |  wind (apparent), tau demand / achieved
 *   |          +  (the vessel)           |  thrusters: demand | actual bars, azimuths
 *   +------------------------------------+  alarms, last reply, key help
 */
#include "dp_view.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define PLOT_ROWS 21
#define PLOT_COLS 43
#define BAR 20

static bool open_;
static char prompt[128];
static bool prompting;

int shipsim_dp_view_open(void)
{
  if (initscr() == NULL)
    return -1;
  cbreak();
  noecho();
  nodelay(stdscr, TRUE);
  keypad(stdscr, TRUE);
  curs_set(0);
  open_ = true;
  return 0;
}

void shipsim_dp_view_close(void)
{
  if (open_)
    endwin();
  open_ = false;
}

static void circle(int top, int left, double radius, double scale, char ch)
{
  for (int k = 0; k < 72; k++) {
    const double a = 2.0 * SHIPSIM_PI * k / 72.0;
    const int row = top + PLOT_ROWS / 2 - (int)lround(radius * cos(a) / scale);
    const int col = left + PLOT_COLS / 2 + (int)lround(2.0 * radius * sin(a) / scale);
    if (row > top && row < top + PLOT_ROWS - 1 && col > left && col < left + PLOT_COLS - 1)
      mvaddch(row, col, (chtype)ch);
  }
}

static void bar(int row, int col, double fraction, char ch)
{
  const int n = (int)lround(fmin(1.0, fabs(fraction)) * BAR);
  mvaddch(row, col + BAR, '|');
  for (int i = 0; i < n; i++)
    mvaddch(row, fraction >= 0.0 ? col + BAR + 1 + i : col + BAR - 1 - i, (chtype)ch);
}

void shipsim_dp_view_draw(const shipsim_dp_console *c, const shipsim_dp_view_info *info)
{
  erase();
  const shipsim_dp_settings *s = &c->settings;
  mvprintw(0, 0, "shipsim-dp  %s  vessel %s  station %s  t = %.1f s%s", info->clock,
           info->vessel_id, info->station_id, c->time, info->lockstep ? "  (lockstep)" : "");
  /* deviation plot: the estimate relative to the reference, north up */
  const int top = 2, left = 0;
  const double scale = s->position_alarm * 1.25 / (PLOT_ROWS / 2);
  for (int col = left; col < left + PLOT_COLS; col++) {
    mvaddch(top, col, '-');
    mvaddch(top + PLOT_ROWS - 1, col, '-');
  }
  for (int row = top; row < top + PLOT_ROWS; row++) {
    mvaddch(row, left, '|');
    mvaddch(row, left + PLOT_COLS - 1, '|');
  }
  mvprintw(top, left + 2, " deviation, N up, %.1f m/row ", scale);
  circle(top, left, s->position_alarm, scale, '*');
  circle(top, left, s->position_warning, scale, '.');
  mvaddch(top + PLOT_ROWS / 2, left + PLOT_COLS / 2, '+');
  const double dn = c->observer.eta[0] - c->reference.position[0];
  const double de = c->observer.eta[1] - c->reference.position[1];
  int vr = top + PLOT_ROWS / 2 - (int)lround(dn / scale);
  int vc = left + PLOT_COLS / 2 + (int)lround(2.0 * de / scale);
  vr = vr < top + 1 ? top + 1 : (vr > top + PLOT_ROWS - 2 ? top + PLOT_ROWS - 2 : vr);
  vc = vc < left + 1 ? left + 1 : (vc > left + PLOT_COLS - 2 ? left + PLOT_COLS - 2 : vc);
  mvaddch(vr, vc, 'O');
  mvprintw(top + PLOT_ROWS, left, "warning %.1f m (.)  alarm %.1f m (*)", s->position_warning,
           s->position_alarm);

  /* the right-hand column */
  const int x = PLOT_COLS + 2;
  double distance, heading;
  shipsim_dp_console_deviation(c, &distance, &heading);
  int r = 2;
  mvprintw(r++, x, "MODE  %-14s authority: %s", shipsim_dp_mode_name(c->mode), info->authority);
  mvprintw(r++, x, "setpoint  N %8.2f  E %8.2f  hdg %6.1f", c->reference.target[0],
           c->reference.target[1], fmod(c->reference.target[2] / SHIPSIM_DEG + 360.0, 360.0));
  mvprintw(r++, x, "estimate  N %8.2f  E %8.2f  hdg %6.1f", c->observer.eta[0],
           c->observer.eta[1], fmod(c->observer.eta[2] / SHIPSIM_DEG + 360.0, 360.0));
  mvprintw(r++, x, "deviation %.2f m   heading %+.2f deg", distance, heading / SHIPSIM_DEG);
  mvprintw(r, x, "hdg dev ");
  bar(r++, x + 8, heading / s->heading_alarm, '#');
  mvprintw(r++, x, "wind %.1f m/s from %.0f deg off the bow%s", c->wind_speed,
           c->wind_direction / SHIPSIM_DEG,
           c->alarm_active[SHIPSIM_DP_ALARM_WIND_LOST] ? " (LOST)" : "");
  mvprintw(r++, x, "tau demand  %8.0f kN %8.0f kN %9.0f kNm", c->tau[0] / 1e3, c->tau[1] / 1e3,
           c->tau[2] / 1e3);
  mvprintw(r++, x, "tau given   %8.0f kN %8.0f kN %9.0f kNm%s", c->allocation.achieved[0] / 1e3,
           c->allocation.achieved[1] / 1e3, c->allocation.achieved[2] / 1e3,
           c->allocation.capacity_saturated ? "  SATURATED"
           : c->allocation.saturated        ? "  (azimuths turning)"
                                            : "");
  r++;
  mvprintw(r++, x, "thrusters       demand (=) / actual (#)        azimuth");
  for (unsigned j = 0; j < c->model.thruster_count; j++) {
    const shipsim_dp_thruster *t = &c->model.thrusters[j];
    const double demand = c->allocation.thrust[j] / t->max_thrust;
    const double actual = shipsim_dp_rpm_to_thrust(t, c->feedback_rpm[j]) / t->max_thrust;
    mvprintw(r, x, "%u %-12.12s", j, t->name);
    bar(r, x + 15, demand, '=');
    if (t->kind == SHIPSIM_DP_AZIMUTH)
      mvprintw(r, x + 15 + 2 * BAR + 3, "%6.1f / %6.1f", c->allocation.azimuth[j] / SHIPSIM_DEG,
               c->feedback_azimuth[j] / SHIPSIM_DEG);
    r++;
    mvprintw(r, x, "  %s", c->feedback_failed[j] ? "FAILED" : (t->available ? "" : "off"));
    bar(r, x + 15, actual, '#');
    r++;
  }
  r++;
  mvprintw(r++, x, "alarms:");
  for (unsigned a = 0; a < SHIPSIM_DP_ALARM_COUNT && r < LINES - 4; a++)
    if (c->alarm_active[a])
      mvprintw(r++, x + 2, "%s", shipsim_dp_alarm_name((shipsim_dp_alarm)a));
  mvprintw(LINES - 3, 0, "%s", info->last_reply);
  mvprintw(LINES - 2, 0, "s standby  j joystick  h auto-heading  p auto-position  "
                         "arrows/,. joystick  0 centre  : command  Q quit");
  if (prompting)
    mvprintw(LINES - 1, 0, ":%s", prompt);
  refresh();
}

/* A joystick nudge as a command line. */
static int nudge(const shipsim_dp_console *c, int axis, double step, char *line, size_t size)
{
  double j[3] = {c->joystick[0], c->joystick[1], c->joystick[2]};
  j[axis] = fmax(-1.0, fmin(1.0, j[axis] + step));
  snprintf(line, size, "joystick %.2f %.2f %.2f", j[0], j[1], j[2]);
  return 1;
}

int shipsim_dp_view_key(const shipsim_dp_console *c, char *line, size_t size)
{
  int ch = getch();
  if (ch == ERR)
    return 0;
  if (prompting) {
    size_t n = strlen(prompt);
    if (ch == '\n' || ch == KEY_ENTER) {
      prompting = false;
      snprintf(line, size, "%s", prompt);
      prompt[0] = '\0';
      return 1;
    }
    if (ch == 27) {
      prompting = false;
      prompt[0] = '\0';
    } else if ((ch == KEY_BACKSPACE || ch == 127 || ch == 8) && n > 0) {
      prompt[n - 1] = '\0';
    } else if (ch >= 32 && ch < 127 && n + 1 < sizeof prompt) {
      prompt[n] = (char)ch;
      prompt[n + 1] = '\0';
    }
    return 0;
  }
  switch (ch) {
  case 'Q': return -1;
  case ':': prompting = true; return 0;
  case 's': snprintf(line, size, "mode standby"); return 1;
  case 'j': snprintf(line, size, "mode joystick"); return 1;
  case 'h': snprintf(line, size, "mode auto-heading"); return 1;
  case 'p': snprintf(line, size, "mode auto-position"); return 1;
  case '0': snprintf(line, size, "joystick 0 0 0"); return 1;
  case 'c': snprintf(line, size, "control"); return 1;
  case KEY_UP: return nudge(c, 0, 0.05, line, size);
  case KEY_DOWN: return nudge(c, 0, -0.05, line, size);
  case KEY_RIGHT: return nudge(c, 1, 0.05, line, size);
  case KEY_LEFT: return nudge(c, 1, -0.05, line, size);
  case '.': return nudge(c, 2, 0.05, line, size);
  case ',': return nudge(c, 2, -0.05, line, size);
  default: return 0;
  }
}
