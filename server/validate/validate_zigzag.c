/*
 * validate_zigzag.c — the zigzag (Kempf) manoeuvre delta/psi (IMO MSC.137(76); ITTC
 * 7.5-04-02-01): 10/10 and 20/20 are the standard ones.
 *
 * From steady straight running the helm goes to delta on `side` at time 0; when the
 * heading has changed by psi towards that side the helm is reversed to delta the other
 * way; when it has changed by psi the other way it is reversed again, and so on, four
 * reversals. The k-th overshoot angle is how far the heading goes on beyond +-psi after
 * the k-th reversal, before it turns back (the largest excursion between reversals k and
 * k + 1). Heading changes are measured from the approach heading.
 */
#include <math.h>
#include <stdio.h>

#include "validate.h"
#include "shipsim/scalar_math.h"

#define REVERSALS 4
#define ZIGZAG_MAX_LENGTHS 400.0

int validate_zigzag(const validate_options *o, validate_result *r, validate_error *error)
{
  validate_ship *ship = validate_begin(o, "zigzag", r, error);
  if (ship == NULL)
    return -1;
  int result = -1;
  r->rudder_deg = isfinite(o->rudder_deg) ? o->rudder_deg : 10.0;
  r->heading_deg = isfinite(o->heading_deg) ? o->heading_deg : r->rudder_deg;
  if (!(r->rudder_deg > 0.0) || !(r->heading_deg > 0.0)) {
    validate_fail(error, 2, "a zigzag needs rudder and heading angles > 0");
    goto out;
  }
  const double delta = r->rudder_deg * SHIPSIM_DEG, psi = r->heading_deg * SHIPSIM_DEG;
  int direction = r->side;              /* where the helm is now, +1 starboard */
  int reversals = 0;
  double extreme[REVERSALS + 1] = {0};  /* largest excursion after reversal k (k >= 1) */
  validate_ship_helm(ship, direction * delta);
  const double limit_time = ZIGZAG_MAX_LENGTHS * r->length / r->speed;
  while (validate_last(r)->time < limit_time) {
    if (validate_ship_step(ship, r, error) != 0)
      goto out;
    const double change = validate_heading_change(r, validate_last(r));
    if (reversals > 0) {
      /* after reversal k the heading still swings the old way, -direction */
      const double excursion = -direction * change;
      if (excursion > extreme[reversals])
        extreme[reversals] = excursion;
    }
    if (direction * change >= psi) {
      if (reversals == REVERSALS)
        break;
      direction = -direction;
      reversals++;
      extreme[reversals] = psi;
      validate_ship_helm(ship, direction * delta);
    }
  }
  if (reversals >= 2)
    r->overshoot1_deg = (extreme[1] - psi) / SHIPSIM_DEG;
  if (reversals >= 3)
    r->overshoot2_deg = (extreme[2] - psi) / SHIPSIM_DEG;
  if (reversals >= 4)
    r->overshoot3_deg = (extreme[3] - psi) / SHIPSIM_DEG;
  result = 0;
out:
  validate_finish(&ship, r);
  return result;
}
