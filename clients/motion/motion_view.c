/* motion_view.c — the ncurses view of the legs (motion_view.h). */
#include "motion_view.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "shipsim/scalar_math.h"

#define BAR_WIDTH 36
/* A leg closer than this to a stop is shown in red (m). */
#define MARGIN_WARNING 0.02

enum { PAIR_GOOD = 1, PAIR_MOVING, PAIR_ALERT };

struct shipsim_motion_view {
  bool colour;
};

shipsim_motion_view *shipsim_motion_view_open(void)
{
  if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
    return NULL;
  shipsim_motion_view *v = calloc(1, sizeof *v);
  if (v == NULL || initscr() == NULL) {
    free(v);
    return NULL;
  }
  cbreak();
  noecho();
  nodelay(stdscr, TRUE);
  keypad(stdscr, TRUE);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(PAIR_GOOD, COLOR_GREEN, -1);
    init_pair(PAIR_MOVING, COLOR_YELLOW, -1);
    init_pair(PAIR_ALERT, COLOR_RED, -1);
    v->colour = true;
  }
  return v;
}

void shipsim_motion_view_close(shipsim_motion_view **view)
{
  if (view == NULL || *view == NULL)
    return;
  endwin();
  free(*view);
  *view = NULL;
}

int shipsim_motion_view_key(shipsim_motion_view *view)
{
  (void)view;
  int key = getch();
  return key == ERR ? -1 : key;
}

static int state_pair(shipsim_platform_state s)
{
  switch (s) {
  case SHIPSIM_PLATFORM_ENGAGED: return PAIR_GOOD;
  case SHIPSIM_PLATFORM_ENGAGING:
  case SHIPSIM_PLATFORM_DISENGAGING: return PAIR_MOVING;
  case SHIPSIM_PLATFORM_PARKING:
  case SHIPSIM_PLATFORM_FAULT: return PAIR_ALERT;
  case SHIPSIM_PLATFORM_PARKED: break;
  }
  return 0;
}

static void with_colour(const shipsim_motion_view *v, int pair, bool on)
{
  if (!v->colour || pair == 0)
    return;
  if (on)
    attron(COLOR_PAIR(pair) | A_BOLD);
  else
    attroff(COLOR_PAIR(pair) | A_BOLD);
}

static void flag_names(unsigned flags, char *text, size_t size)
{
  static const char *const names[] = {"stroke", "velocity", "acceleration", "pose-scaled",
                                      "STATE-LOST"};
  text[0] = '\0';
  for (unsigned bit = 0; bit < 5; bit++)
    if (flags & (1u << bit)) {
      size_t used = strlen(text);
      snprintf(text + used, size - used, "%s%s", used > 0 ? " " : "", names[bit]);
    }
  if (text[0] == '\0')
    snprintf(text, size, "none");
}

static void draw_leg(const shipsim_motion_view *v, const shipsim_stewart_geometry *g, int i,
                     const shipsim_motion_output *out)
{
  const double length = out->leg_length[i];
  const double margin = fmin(length - g->min_length, g->max_length - length);
  char bar[BAR_WIDTH + 1];
  memset(bar, '.', BAR_WIDTH);
  bar[BAR_WIDTH] = '\0';
  double where = (length - g->min_length) / (g->max_length - g->min_length);
  int at = (int)lround(where * (BAR_WIDTH - 1));
  at = at < 0 ? 0 : (at >= BAR_WIDTH ? BAR_WIDTH - 1 : at);
  bar[BAR_WIDTH / 2] = '|';
  bar[at] = '#';
  mvprintw(7 + i, 0, "  %d    %7.4f    %+7.3f     ", i, length, out->leg_velocity[i]);
  const bool close = margin < MARGIN_WARNING;
  with_colour(v, PAIR_ALERT, close);
  printw("%7.1f", margin * 1000.0);
  with_colour(v, PAIR_ALERT, false);
  printw("    [%s]", bar);
}

void shipsim_motion_view_draw(shipsim_motion_view *v, const shipsim_platform_config *config,
                              const shipsim_motion_output *out,
                              const shipsim_motion_view_info *info)
{
  const double deg = 1.0 / SHIPSIM_DEG;
  char flags[128];
  flag_names(out->limit_flags, flags, sizeof flags);
  erase();
  mvprintw(0, 0, "shipsim-motion  %s  %s  %.0f Hz (%.0f)   vessel %s   station %s", config->name,
           shipsim_platform_mode_name(out->mode), info->rate, info->achieved_rate,
           info->vessel_id[0] != '\0' ? info->vessel_id : "(waiting)", info->station_id);
  mvprintw(1, 0, "state ");
  with_colour(v, state_pair(out->state), true);
  printw("%-12s", shipsim_platform_state_name(out->state));
  with_colour(v, state_pair(out->state), false);
  printw("  blend %.2f   limits: %s", out->blend, flags);
  if (out->input_latency >= 0.0)
    mvprintw(2, 0, "input latency %6.1f ms   sim time %.2f s", out->input_latency * 1e3,
             (double)out->sim_time_ns * 1e-9);
  else
    mvprintw(2, 0, "no vessel state yet");
  if (info->udp)
    printw("   udp failures %llu", info->udp_failures);
  mvprintw(3, 0, "cue  f %+6.2f %+6.2f %+6.2f m/s^2   w %+6.2f %+6.2f %+6.2f deg/s",
           out->cue_specific_force[0], out->cue_specific_force[1], out->cue_specific_force[2],
           out->cue_angular_velocity[0] * deg, out->cue_angular_velocity[1] * deg,
           out->cue_angular_velocity[2] * deg);
  mvprintw(5, 0, " leg  length m   velocity m/s   margin mm    %-*s", BAR_WIDTH + 2,
           "min        stroke        max");
  for (int i = 0; i < SHIPSIM_STEWART_LEGS; i++)
    draw_leg(v, &config->geometry, i, out);
  const double *c = out->pose_command, *r = out->pose_reached;
  mvprintw(14, 0, "pose command  x %+6.3f y %+6.3f z %+6.3f m   roll %+6.2f pitch %+6.2f yaw %+6.2f deg",
           c[0], c[1], c[2], c[3] * deg, c[4] * deg, c[5] * deg);
  mvprintw(15, 0, "     reached  x %+6.3f y %+6.3f z %+6.3f m   roll %+6.2f pitch %+6.2f yaw %+6.2f deg",
           r[0], r[1], r[2], r[3] * deg, r[4] * deg, r[5] * deg);
  mvprintw(17, 0, "%s", info->message);
  mvprintw(19, 0, "keys: e engage   d disengage   q quit");
  refresh();
}
