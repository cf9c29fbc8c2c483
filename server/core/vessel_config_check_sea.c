/*
 * vessel_config_check_sea.c — the vessel's optional sea blocks (wind, roll, seakeeping) of
 * shipsim/vessel_config.h, checked after the rest of shipsim_vessel_config_check():
 *
 *   wind        type one of the Blendermann types; frontal_area and lateral_area > 0;
 *               frontal_area <= B L_oa / 2 and lateral_area <= L_oa^2 / 2 (a typing
 *               error, e.g. cm^2, is far out); length_overall >= 0.9 L_pp and <= 1.5 L_pp;
 *               lateral_centroid x within +-L_oa/2, height >= 0 and below H_m * 4 (H_m =
 *               A_L / L_oa, the mean height of the lateral area)
 *   roll        every number finite; cubic_damping >= 0; the GZ polynomial Delta GM phi +
 *               C3 phi^3 + C5 phi^5 positive up to 15 deg (a vessel that capsizes at a
 *               small heel is a typing error)
 *   seakeeping  0 <= roll_damping_ratio <= 1; a motion_rao file names a loaded table
 *               (motion_table) with >= 2 frequencies, ascending and > 0, >= 2 directions
 *               ascending from 0 to pi, finite values, |heave| of the longest waves from
 *               0.5 to 1.5 m/m (a table in other units or axes is far out)
 */
#include <math.h>

#include "check_common.h"
#include "shipsim/rigid_body.h"
#include "shipsim/wind.h"
#include "vessel_config_check_internal.h"

#define PI 3.14159265358979323846

/* The helpers of check_common.h: a vessel's refusals are configuration errors. */
#define refuse(...) shipsim__refuse(SHIPSIM_E_CONFIG, __VA_ARGS__)
#define check_finite(...) shipsim__check_finite(SHIPSIM_E_CONFIG, __VA_ARGS__)

static int check_wind(const shipsim_vessel_config *c, shipsim_diagnostic *diag)
{
  const shipsim_wind_config *w = c->wind;
  const double length = c->particulars.length, beam = c->particulars.beam;
  if (shipsim_wind_type_name(w->type) == NULL)
    return refuse(diag, "wind", "type", "unknown wind type %d", (int)w->type);
  const double numbers[5] = {w->frontal_area, w->lateral_area, w->lateral_centroid[0],
                             w->lateral_centroid[1], w->length_overall};
  static const char *const names[5] = {"frontal_area", "lateral_area", "lateral_centroid[0]",
                                       "lateral_centroid[1]", "length_overall"};
  int result;
  for (int i = 0; i < 5; i++)
    if ((result = check_finite(numbers[i], "wind", names[i], diag)) != SHIPSIM_OK)
      return result;
  if (w->length_overall < 0.9 * length || w->length_overall > 1.5 * length)
    return refuse(diag, "wind", "length_overall", "must be from 0.9 to 1.5 times the length "
                  "%g m, got %g m", length, w->length_overall);
  if (!(w->frontal_area > 0.0) || w->frontal_area > 0.5 * beam * w->length_overall)
    return refuse(diag, "wind", "frontal_area", "must be > 0 and at most B L_oa / 2 = %g m^2, "
                  "got %g", 0.5 * beam * w->length_overall, w->frontal_area);
  if (!(w->lateral_area > 0.0) || w->lateral_area > 0.5 * w->length_overall * w->length_overall)
    return refuse(diag, "wind", "lateral_area", "must be > 0 and at most L_oa^2 / 2 = %g m^2, "
                  "got %g", 0.5 * w->length_overall * w->length_overall, w->lateral_area);
  if (fabs(w->lateral_centroid[0]) > 0.5 * w->length_overall)
    return refuse(diag, "wind", "lateral_centroid[0]", "the centroid must lie within the "
                  "vessel, |x| <= %g m, got %g", 0.5 * w->length_overall, w->lateral_centroid[0]);
  const double mean_height = w->lateral_area / w->length_overall;
  if (w->lateral_centroid[1] < 0.0 || w->lateral_centroid[1] > 4.0 * mean_height)
    return refuse(diag, "wind", "lateral_centroid[1]", "the height of the centroid above the "
                  "waterline must be from 0 to 4 A_L / L_oa = %g m, got %g", 4.0 * mean_height,
                  w->lateral_centroid[1]);
  return SHIPSIM_OK;
}

static int check_roll(const shipsim_vessel_config *c, shipsim_diagnostic *diag)
{
  const shipsim_roll_config *r = c->roll;
  if (!isfinite(r->cubic_damping) || r->cubic_damping < 0.0)
    return refuse(diag, "roll", "cubic_damping", "must be a finite number >= 0, got %g",
                  r->cubic_damping);
  int result;
  if ((result = check_finite(r->restoring_cubic, "roll", "restoring_cubic", diag)) ||
      (result = check_finite(r->restoring_quintic, "roll", "restoring_quintic", diag)))
    return result;
  const double delta_gm = c->particulars.mass * SHIPSIM_GRAVITY * c->particulars.gm_transverse;
  for (int deg = 1; deg <= 15; deg++) {
    const double phi = deg * PI / 180.0, phi2 = phi * phi;
    const double moment = phi * (delta_gm + phi2 * (r->restoring_cubic + phi2 * r->restoring_quintic));
    if (!(moment > 0.0))
      return refuse(diag, "roll", r->restoring_cubic < 0.0 ? "restoring_cubic" : "restoring_quintic",
                    "the GZ curve Delta GM phi + C3 phi^3 + C5 phi^5 is not positive at %d deg: "
                    "the vessel would capsize at a small heel", deg);
  }
  return SHIPSIM_OK;
}

static int check_motion_rao(const shipsim_seakeeping_config *s, shipsim_diagnostic *diag)
{
  const shipsim_motion_rao *t = s->motion_table;
  if (s->motion_rao == NULL && t == NULL)
    return SHIPSIM_OK;
  if (t == NULL)
    return refuse(diag, "seakeeping", "motion_rao", "the table of %s was not loaded",
                  s->motion_rao);
  const unsigned nf = t->frequency_count, nd = t->direction_count;
  if (nf < 2 || nd < 2 || t->frequency == NULL || t->direction == NULL || t->re == NULL ||
      t->im == NULL)
    return refuse(diag, "seakeeping", "motion_rao", "the table needs at least 2 frequencies "
                  "and 2 directions, has %u and %u", nf, nd);
  for (unsigned f = 0; f < nf; f++)
    if (!isfinite(t->frequency[f]) || t->frequency[f] <= 0.0 ||
        (f > 0 && t->frequency[f] <= t->frequency[f - 1]))
      return refuse(diag, "seakeeping", "motion_rao", "frequency %u (%g rad/s) is not positive "
                    "and above the one before", f, t->frequency[f]);
  for (unsigned d = 0; d < nd; d++)
    if (!isfinite(t->direction[d]) || (d > 0 && t->direction[d] <= t->direction[d - 1]))
      return refuse(diag, "seakeeping", "motion_rao", "direction %u (%g rad) is not above the "
                    "one before", d, t->direction[d]);
  if (fabs(t->direction[0]) > 1e-6 || fabs(t->direction[nd - 1] - PI) > 1e-6)
    return refuse(diag, "seakeeping", "motion_rao", "the directions must run from 0 (following "
                  "seas) to 180 deg (head seas), run from %g to %g deg",
                  t->direction[0] * 180.0 / PI, t->direction[nd - 1] * 180.0 / PI);
  for (unsigned i = 0; i < nf * nd * 6; i++)
    if (!isfinite(t->re[i]) || !isfinite(t->im[i]))
      return refuse(diag, "seakeeping", "motion_rao", "value %u of the table is not finite", i);
  for (unsigned d = 0; d < nd; d++) {
    const double *re = &t->re[d * nf * 6], *im = &t->im[d * nf * 6];
    const double heave = hypot(re[2], im[2]);
    if (heave < 0.5 || heave > 1.5)
      return refuse(diag, "seakeeping", "motion_rao", "heave in the longest waves (%g rad/s) at "
                    "%g deg is %g m/m, not about 1: not a motion RAO in metres per metre",
                    t->frequency[0], t->direction[d] * 180.0 / PI, heave);
  }
  if (!isfinite(t->speed) || t->speed < 0.0 || !isfinite(t->reference[0]) ||
      !isfinite(t->reference[1]) || !isfinite(t->reference[2]))
    return refuse(diag, "seakeeping", "motion_rao", "speed or reference point not finite");
  return SHIPSIM_OK;
}

int shipsim__vessel_check_sea_blocks(const shipsim_vessel_config *c, shipsim_diagnostic *diag)
{
  int rc;
  if (c->wind != NULL && (rc = check_wind(c, diag)) != SHIPSIM_OK)
    return rc;
  if (c->roll != NULL && (rc = check_roll(c, diag)) != SHIPSIM_OK)
    return rc;
  if (c->seakeeping != NULL) {
    const double ratio = c->seakeeping->roll_damping_ratio;
    if (!isfinite(ratio) || ratio < 0.0 || ratio > 1.0)
      return refuse(diag, "seakeeping", "roll_damping_ratio", "must be from 0 to 1 (a fraction "
                    "of critical damping), got %g", ratio);
    if ((rc = check_motion_rao(c->seakeeping, diag)) != SHIPSIM_OK)
      return rc;
  }
  return SHIPSIM_OK;
}
