/*
 * validate_spiral.c — Dieudonné's direct spiral test (ITTC 7.5-04-02-01): course
 * stability from the steady yaw rate against the rudder angle.
 *
 * From steady straight running the helm goes to 25 deg on `side` and is then stepped
 * down through 20, 15, 10, 5, 3, 1, 0, -1, -3, -5, -10, -15, -20, -25 deg and back up
 * the same ladder to +25. Each angle is held for HOLD_LENGTHS ship lengths of time
 * (10 L/U: the yaw rate of the ships shipped here settles well within that) and the
 * steady non-dimensional yaw rate r' = r L / U is the mean over the last 2 L/U.
 * A course-stable ship gives one curve through the origin; an unstable one a hysteresis
 * loop, whose width is the distance between the rudder angles where r' changes sign on
 * the way down and on the way up (linear interpolation). MSC.137(76) sets no criterion
 * for it: imo_pass stays null.
 */
#include <math.h>
#include <stdio.h>

#include "validate.h"
#include "shipsim/scalar_math.h"

#define HOLD_LENGTHS 10.0
#define MEAN_LENGTHS 2.0

static const double ladder[] = {25, 20, 15, 10, 5, 3, 1, 0, -1, -3, -5, -10, -15, -20, -25,
                                -20, -15, -10, -5, -3, -1, 0, 1, 3, 5, 10, 15, 20, 25};

/* The rudder angle where r' changes sign between points first..last (step +-1), or NAN. */
static double zero_crossing(const validate_result *r, unsigned first, unsigned last)
{
  for (unsigned i = first; i < last; i++) {
    const double a = r->spiral_yaw_rate[i], b = r->spiral_yaw_rate[i + 1];
    if ((a > 0.0 && b <= 0.0) || (a < 0.0 && b >= 0.0)) {
      const double f = a / (a - b);
      return r->spiral_rudder_deg[i] + f * (r->spiral_rudder_deg[i + 1] - r->spiral_rudder_deg[i]);
    }
  }
  return NAN;
}

int validate_spiral(const validate_options *o, validate_result *r, validate_error *error)
{
  validate_ship *ship = validate_begin(o, "spiral", r, error);
  if (ship == NULL)
    return -1;
  int result = -1;
  const unsigned steps = sizeof ladder / sizeof ladder[0];
  const double hold = HOLD_LENGTHS * r->length / r->speed;
  const double mean_from = hold - MEAN_LENGTHS * r->length / r->speed;
  for (unsigned k = 0; k < steps && k < VALIDATE_MAX_SPIRAL_POINTS; k++) {
    const double angle = r->side * ladder[k];
    validate_ship_helm(ship, angle * SHIPSIM_DEG);
    const double start = validate_last(r)->time;
    double sum = 0.0;
    unsigned count = 0;
    while (validate_last(r)->time - start < hold) {
      if (validate_ship_step(ship, r, error) != 0)
        goto out;
      const validate_sample *x = validate_last(r);
      if (x->time - start >= mean_from) {
        sum += x->r * r->length / fmax(hypot(x->u, x->v), 1e-6);
        count++;
      }
    }
    r->spiral_rudder_deg[k] = angle;
    r->spiral_yaw_rate[k] = count > 0 ? sum / count : (double)NAN;
    r->spiral_count = k + 1;
    if (o->progress != NULL)
      fprintf(o->progress, "spiral %2u/%u: rudder %+5.1f deg  r' = %+.4f\n", k + 1, steps,
              angle, r->spiral_yaw_rate[k]);
  }
  const unsigned middle = (steps - 1) / 2;
  const double down = zero_crossing(r, 0, middle), up = zero_crossing(r, middle, steps - 1);
  r->spiral_loop_width_deg = isfinite(down) && isfinite(up) ? fabs(up - down) : (double)NAN;
  result = 0;
out:
  validate_finish(&ship, r);
  return result;
}
