/*
 * validate_plot.c — plots with gnuplot (Debian gnuplot-nox), run as a child process that
 * reads a generated script on its standard input (popen); the data travel inline as
 * gnuplot datablocks, so nothing is written but the PNG.
 *   every manoeuvre   the track of the midship point in ship lengths: transfer (across
 *                     the approach course, + starboard) against advance (along it)
 *   zigzag            heading change and helm angle against time below the track
 *   spiral            the steady yaw rate r' = r L / U against the rudder angle
 *   stopping          instead of the track: distance run and surge speed against time,
 *                     below them total thrust and shaft rpm (a CPP keeps its rpm and
 *                     reverses its pitch, so its thrust shows the reversal)
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>

#include "validate.h"
#include "shipsim/scalar_math.h"

#define PLOT_POINTS 4000   /* at most this many points per curve */

static void write_data(FILE *g, const validate_result *r)
{
  const size_t step = r->series.count > PLOT_POINTS ? r->series.count / PLOT_POINTS : 1;
  fprintf(g, "$track << EOD\n");
  for (size_t i = 0; i < r->series.count; i += step) {
    const validate_sample *x = &r->series.samples[i];
    double along, across;
    validate_track(r, x, &along, &across);
    fprintf(g, "%.4f %.4f %.2f %.3f %.3f %.4f %.3f %.3f\n", across / r->length,
            along / r->length, x->time, validate_heading_change(r, x) / SHIPSIM_DEG,
            x->helm / SHIPSIM_DEG, x->u, x->rpm, x->thrust / 1000.0);
  }
  fprintf(g, "EOD\n");
  fprintf(g, "$spiral << EOD\n");
  for (unsigned i = 0; i < r->spiral_count; i++)
    fprintf(g, "%.3f %.5f %u\n", r->spiral_rudder_deg[i], r->spiral_yaw_rate[i], i);
  fprintf(g, "EOD\n");
}

/* Stopping: distance run and surge speed, below them thrust and shaft rpm. */
static void plot_stopping(FILE *g, const validate_result *r)
{
  fprintf(g, "set grid\nset xlabel 'time (s)'\nset ylabel 'head reach / L'\n"
             "set y2label 'surge speed (m/s)'\nset y2tics\nset ytics nomirror\n"
             "plot $track using 3:2 with lines lw 2 title 'distance along the approach course', "
             "$track using 3:6 axes x1y2 with lines lw 1 title 'u'\n"
             "set ylabel 'thrust, all main propulsors (kN)'\nset y2label 'shaft (rpm)'\n"
             "set zeroaxis\n");
  /* A controllable-pitch shaft keeps its rpm: give gnuplot a range around it. */
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < r->series.count; i++) {
    lo = fmin(lo, r->series.samples[i].rpm);
    hi = fmax(hi, r->series.samples[i].rpm);
  }
  if (hi - lo < 1.0)
    fprintf(g, "set y2range [%g:%g]\n", floor(lo) - 10.0, ceil(hi) + 10.0);
  fprintf(g, "plot $track using 3:8 with lines lw 2 title 'thrust', "
             "$track using 3:7 axes x1y2 with lines lw 1 title 'rpm'\n");
}

int validate_plot(const validate_result *r, const char *path, validate_error *error)
{
  if (r->series.count < 2) {
    validate_fail(error, 1, "nothing to plot");
    return -1;
  }
  if (strchr(path, '\'') != NULL || strchr(path, '\n') != NULL) {
    validate_fail(error, 2, "--plot: the file name must not contain quotes or newlines");
    return -1;
  }
  FILE *g = popen("gnuplot", "w");
  if (g == NULL) {
    validate_fail(error, 1, "cannot run gnuplot (Debian package gnuplot-nox)");
    return -1;
  }
  const bool stopping = strcmp(r->manoeuvre, "stopping") == 0;
  const bool time_plot = strcmp(r->manoeuvre, "zigzag") == 0 ||
                         strcmp(r->manoeuvre, "spiral") == 0 || stopping;
  char title[256];
  if (strcmp(r->manoeuvre, "spiral") == 0)
    snprintf(title, sizeof title, "%s spiral, %.1f kn, rudder +-25 deg", r->vessel,
             r->speed * 3600.0 / 1852.0);
  else if (strcmp(r->manoeuvre, "stopping") == 0)
    snprintf(title, sizeof title, "%s stopping, full astern from %.1f kn", r->vessel,
             r->speed * 3600.0 / 1852.0);
  else
    snprintf(title, sizeof title, "%s %s, %.1f kn, rudder %g deg %s", r->vessel, r->manoeuvre,
             r->speed * 3600.0 / 1852.0, isfinite(r->rudder_deg) ? r->rudder_deg : 0.0,
             r->side > 0 ? "starboard" : "port");
  fprintf(g, "set terminal pngcairo noenhanced size 800,%d font 'sans,9'\n",
          time_plot ? 800 : 700);
  fprintf(g, "set output '%s'\n", path);
  write_data(g, r);
  if (time_plot)
    fprintf(g, "set multiplot layout 2,1 title '%s'\n", title);
  else
    fprintf(g, "set title '%s'\n", title);
  if (stopping)
    plot_stopping(g, r);
  else if (strcmp(r->manoeuvre, "zigzag") == 0)
    fprintf(g, "set grid\nset xlabel 'advance / L'\nset ylabel 'transfer / L (starboard +)'\n"
               "plot $track using 2:1 with lines lw 2 title 'track'\n");
  else
    fprintf(g, "set grid\nset size ratio -1\nset xlabel 'transfer / L (starboard +)'\n"
               "set ylabel 'advance / L'\nplot $track using 1:2 with lines lw 2 title 'track'\n");
  if (strcmp(r->manoeuvre, "zigzag") == 0)
    fprintf(g, "set size noratio\nset xlabel 'time (s)'\nset ylabel 'deg'\n"
               "plot $track using 3:4 with lines lw 2 title 'heading change', "
               "$track using 3:5 with lines lw 1 title 'helm'\n");
  else if (time_plot && !stopping)
    fprintf(g, "set size noratio\nset xlabel 'rudder angle (deg, starboard +)'\n"
               "set ylabel \"r' = r L / U\"\nset zeroaxis\n"
               "plot $spiral using 1:2 with linespoints lw 2 pt 7 title 'steady yaw rate'\n");
  if (time_plot)
    fprintf(g, "unset multiplot\n");
  int status = pclose(g);
  if (status != 0) {
    validate_fail(error, 1, "gnuplot failed (status %d) writing %s", status, path);
    return -1;
  }
  return 0;
}
