/*
 * validate_turning.c — turning circle and initial turning (IMO MSC.137(76), with the
 * definitions of the explanatory notes MSC/Circ.1053 and ITTC 7.5-04-02-01).
 *
 * Turning circle: from steady straight running the helm is put to `rudder_deg` (35 deg
 * by default, or the gear's maximum if that is less) on `side` at time 0 (the execute)
 * and held. Measured at the midship point, in the frame of the approach course:
 *   advance            distance along the approach course when the heading has changed
 *                      by 90 deg
 *   transfer           distance across it (towards the turn) at 90 deg
 *   tactical diameter  distance across at 180 deg
 *   t90, t180          the times of those heading changes
 *   steady diameter    2 U / |r| once the turn is steady: the mean over the last full
 *                      circle of a turn run to 720 deg (or 3 000 L/U seconds at most)
 * Crossings are interpolated linearly between ticks.
 *
 * Initial turning: helm 10 deg (or `rudder_deg`); the distance run along the track from
 * the execute until the heading has changed by 10 deg, and the time it took.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "validate.h"
#include "shipsim/scalar_math.h"

#define TURN_MAX_LENGTHS 3000.0   /* give up after this many ship lengths of time */

/* Interpolate a quantity at the tick where the heading change passes `target`. */
typedef struct crossing {
  bool found;
  double time, along, across, path;
} crossing;

static void check_crossing(const validate_result *r, double target, double previous_change,
                           double change, double path_before, double path_now, crossing *c)
{
  if (c->found || change < target)
    return;
  const size_t n = r->series.count;
  const validate_sample *a = &r->series.samples[n - 2], *b = &r->series.samples[n - 1];
  const double f = change > previous_change ? (target - previous_change) / (change - previous_change)
                                            : 1.0;
  double along_a, across_a, along_b, across_b;
  validate_track(r, a, &along_a, &across_a);
  validate_track(r, b, &along_b, &across_b);
  c->found = true;
  c->time = a->time + f * (b->time - a->time);
  c->along = along_a + f * (along_b - along_a);
  c->across = across_a + f * (across_b - across_a);
  c->path = path_before + f * (path_now - path_before);
}

/* Where a turn has got to: heading change towards the turn and distance run, now and
 * one tick before. */
typedef struct turn_progress {
  double previous_change, change, previous_path, path;
} turn_progress;

/* One tick of a turn. Returns 0 or -1 (error filled). */
static int turn_tick(validate_ship *ship, validate_result *r, turn_progress *t,
                     validate_error *error)
{
  if (validate_ship_step(ship, r, error) != 0)
    return -1;
  const size_t n = r->series.count;
  const validate_sample *b = &r->series.samples[n - 1], *a = &r->series.samples[n - 2];
  t->previous_path = t->path;
  t->path += hypot(b->north - a->north, b->east - a->east);
  t->previous_change = t->change;
  t->change = r->side * validate_heading_change(r, b);
  return 0;
}

static void at_heading(const validate_result *r, double degrees, const turn_progress *t,
                       crossing *c)
{
  check_crossing(r, degrees * SHIPSIM_DEG, t->previous_change, t->change, t->previous_path,
                 t->path, c);
}

static double helm_angle(const validate_options *o, double standard, validate_ship *ship)
{
  double angle = isfinite(o->rudder_deg) ? o->rudder_deg : standard;
  const shipsim_vessel_config *c = validate_ship_config(ship);
  if (c->rudder_count > 0 && angle > c->rudders[0].max_angle_deg)
    angle = c->rudders[0].max_angle_deg;
  return angle;
}

int validate_turning(const validate_options *o, validate_result *r, validate_error *error)
{
  validate_ship *ship = validate_begin(o, "turning", r, error);
  if (ship == NULL)
    return -1;
  int result = -1;
  r->rudder_deg = helm_angle(o, 35.0, ship);
  validate_ship_helm(ship, r->side * r->rudder_deg * SHIPSIM_DEG);

  crossing at90 = {0}, at180 = {0};
  turn_progress turn = {0};
  const double limit_time = TURN_MAX_LENGTHS * r->length / r->speed;
  double t_360 = NAN;
  while (validate_last(r)->time < limit_time && turn.change < 720.0 * SHIPSIM_DEG) {
    if (turn_tick(ship, r, &turn, error) != 0)
      goto out;
    at_heading(r, 90.0, &turn, &at90);
    at_heading(r, 180.0, &turn, &at180);
    if (!isfinite(t_360) && turn.change >= 360.0 * SHIPSIM_DEG)
      t_360 = validate_last(r)->time;
  }
  if (at90.found) {
    r->advance_L = at90.along / r->length;
    r->transfer_L = r->side * at90.across / r->length;
    r->t90_s = at90.time;
  }
  if (at180.found) {
    r->tactical_diameter_L = r->side * at180.across / r->length;
    r->t180_s = at180.time;
  }
  /* Steady turn: the mean of U and |r| over the last circle (from 360 to 720 deg). */
  if (isfinite(t_360) && turn.change >= 720.0 * SHIPSIM_DEG) {
    double sum_speed = 0.0, sum_rate = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < r->series.count; i++) {
      const validate_sample *x = &r->series.samples[i];
      if (x->time < t_360)
        continue;
      sum_speed += hypot(x->u, x->v);
      sum_rate += fabs(x->r);
      count++;
    }
    if (count > 0 && sum_rate > 0.0) {
      r->steady_diameter_L = 2.0 * sum_speed / sum_rate / r->length;
      r->steady_speed_ratio = sum_speed / (double)count / r->speed;
    }
  }
  result = 0;
out:
  validate_finish(&ship, r);
  return result;
}

int validate_initial_turning(const validate_options *o, validate_result *r,
                             validate_error *error)
{
  validate_ship *ship = validate_begin(o, "initial-turning", r, error);
  if (ship == NULL)
    return -1;
  int result = -1;
  r->rudder_deg = helm_angle(o, 10.0, ship);
  validate_ship_helm(ship, r->side * r->rudder_deg * SHIPSIM_DEG);
  crossing at10 = {0};
  turn_progress turn = {0};
  const double limit_time = 50.0 * r->length / r->speed;
  while (!at10.found && validate_last(r)->time < limit_time) {
    if (turn_tick(ship, r, &turn, error) != 0)
      goto out;
    at_heading(r, 10.0, &turn, &at10);
  }
  if (at10.found) {
    r->initial_turning_L = at10.path / r->length;
    r->initial_turning_s = at10.time;
  }
  result = 0;
out:
  validate_finish(&ship, r);
  return result;
}
