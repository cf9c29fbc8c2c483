/*
 * wave_check.c — sea systems the wave models can serve (shipsim_sea_system_check).
 *
 * Ranges (the first problem found is reported):
 *   spectrum      one of the shipsim_wave_spectrum values; NONE is accepted as it is
 *   hs            irregular: 0 < Hs <= 20 m; regular: 0 < H <= 30 m
 *   tp            regular 1..30 s; irregular 2..30 s; Pierson-Moskowitz may give 0
 *                 (fully developed sea, Tp from Hs)
 *   gamma         JONSWAP: 0 (= 3.3) or 1..7 (DNV-RP-C205's range); others: must be 0
 *   direction_deg finite
 *   spreading_s   0 (long-crested) or 0 < s <= 100; regular waves are long-crested
 *   components    regular: 0 or 1; irregular: 0 (= 200) or 8..1000
 *   steepness     regular: H/lambda <= tanh(k h)/7 (Miche 1944; deep water 1/7);
 *                 irregular: S_p = 2 pi Hs / (g Tp^2) <= 1/15 for Tp <= 8 s, 1/25 for
 *                 Tp >= 15 s, linear in Tp between (DNV-RP-C205 Sec. 3.5.5, limiting
 *                 average steepness)
 *   depth         depth-limited breaking, H_b = 0.78 h (McCowan 1894): regular H <= 0.78 h;
 *                 irregular: the most probable largest wave of 3 hours, 1.86 Hs (Rayleigh,
 *                 about 1000 waves), <= 0.78 h, i.e. Hs <= 0.42 h
 * These are the limits of linear (Airy) wave theory; steeper or breaking seas would need a
 * model the simulator does not have, so they are refused rather than served wrongly.
 */
#include <math.h>

#include "check_common.h"
#include "shipsim/rigid_body.h"
#include "shipsim/waves.h"

#define PI 3.14159265358979323846
#define MCCOWAN 0.78
#define RAYLEIGH_3H_MAX 1.86

/* The helper of check_common.h: a sea system's refusals are range errors, and its field
 * names stand alone (no base). */
#define refuse(diag, ...) shipsim__refuse(SHIPSIM_E_RANGE, diag, "", __VA_ARGS__)

static double steepness_limit(double tp)
{
  if (tp <= 8.0)
    return 1.0 / 15.0;
  if (tp >= 15.0)
    return 1.0 / 25.0;
  return 1.0 / 15.0 + (tp - 8.0) / 7.0 * (1.0 / 25.0 - 1.0 / 15.0);
}

static int check_ranges(const shipsim_sea_system_config *s, bool regular,
                        shipsim_diagnostic *diag)
{
  const double max_h = regular ? 30.0 : 20.0;
  if (!isfinite(s->hs) || !(s->hs > 0.0) || s->hs > max_h)
    return refuse(diag, "hs", "%s must be > 0 and at most %g m, got %g",
                  regular ? "the wave height" : "Hs", max_h, s->hs);
  const bool fully_developed = s->spectrum == SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ && s->tp == 0.0;
  const double min_tp = regular ? 1.0 : 2.0;
  if (!fully_developed && (!isfinite(s->tp) || s->tp < min_tp || s->tp > 30.0))
    return refuse(diag, "tp", "the period must be from %g to 30 s%s, got %g", min_tp,
                  s->spectrum == SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ
                      ? " (or 0 for a fully developed sea)" : "", s->tp);
  if (s->spectrum == SHIPSIM_SPECTRUM_JONSWAP) {
    if (!isfinite(s->gamma) || (s->gamma != 0.0 && (s->gamma < 1.0 || s->gamma > 7.0)))
      return refuse(diag, "gamma", "JONSWAP gamma must be from 1 to 7 (leave it out for 3.3), "
                    "got %g", s->gamma);
  } else if (s->gamma != 0.0) {
    return refuse(diag, "gamma", "gamma applies to the jonswap spectrum only (this system is "
                  "%s)", shipsim_wave_spectrum_name(s->spectrum));
  }
  if (!isfinite(s->direction_deg))
    return refuse(diag, "direction_deg", "must be a finite angle, got %g", s->direction_deg);
  if (!isfinite(s->spreading_s) || s->spreading_s < 0.0 || s->spreading_s > 100.0)
    return refuse(diag, "spreading_s", "must be 0 (long-crested) or up to 100, got %g",
                  s->spreading_s);
  if (regular && s->spreading_s != 0.0)
    return refuse(diag, "spreading_s", "a regular wave is long-crested: spreading_s must be "
                  "0, got %g", s->spreading_s);
  if (regular && s->components > 1)
    return refuse(diag, "components", "a regular wave is one component, got %u",
                  s->components);
  if (!regular && s->components != 0 &&
      (s->components < 8 || s->components > SHIPSIM_MAX_WAVE_COMPONENTS))
    return refuse(diag, "components", "must be from 8 to %d (leave it out for %d), got %u",
                  SHIPSIM_MAX_WAVE_COMPONENTS, SHIPSIM_DEFAULT_WAVE_COMPONENTS, s->components);
  return SHIPSIM_OK;
}

static int check_breaking(const shipsim_sea_system_config *s, bool regular, double depth,
                          shipsim_diagnostic *diag)
{
  const double g = SHIPSIM_GRAVITY;
  const double wp = shipsim_wave_peak_frequency(s);
  const double tp = 2.0 * PI / wp;
  if (regular) {
    const double k = shipsim_wave_number(wp, depth);
    const double steepness = s->hs * k / (2.0 * PI);
    const double limit = (depth > 0.0 ? tanh(k * depth) : 1.0) / 7.0;
    if (steepness > limit)
      return refuse(diag, "hs", "a %g m wave of %g s is breaking: H/lambda %.3f is above the "
                    "Miche limit %.3f of linear wave theory", s->hs, tp, steepness, limit);
    if (depth > 0.0 && s->hs > MCCOWAN * depth)
      return refuse(diag, "hs", "a %g m wave breaks in %g m of water (depth-limited breaking "
                    "at H = 0.78 h)", s->hs, depth);
    return SHIPSIM_OK;
  }
  const double steepness = 2.0 * PI * s->hs / (g * tp * tp);
  const double limit = steepness_limit(tp);
  if (steepness > limit)
    return refuse(diag, "hs", "Hs %g m with Tp %.3g s is steeper (2 pi Hs / g Tp^2 = 1/%.1f) "
                  "than a sea can be (limit 1/%.1f, DNV-RP-C205): raise tp or lower hs", s->hs,
                  tp, 1.0 / steepness, 1.0 / limit);
  if (depth > 0.0 && RAYLEIGH_3H_MAX * s->hs > MCCOWAN * depth)
    return refuse(diag, "hs", "Hs %g m breaks in %g m of water: the largest waves (1.86 Hs) "
                  "exceed the breaking height 0.78 h; at most Hs %.2g m here", s->hs, depth,
                  MCCOWAN * depth / RAYLEIGH_3H_MAX);
  return SHIPSIM_OK;
}

int shipsim_sea_system_check(const shipsim_sea_system_config *sea, double depth,
                             shipsim_diagnostic *diag)
{
  switch (sea->spectrum) {
  case SHIPSIM_SPECTRUM_NONE:
    return SHIPSIM_OK;
  case SHIPSIM_SPECTRUM_REGULAR:
  case SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ:
  case SHIPSIM_SPECTRUM_ITTC:
  case SHIPSIM_SPECTRUM_JONSWAP:
  case SHIPSIM_SPECTRUM_TORSETHAUGEN:
    break;
  default:
    return refuse(diag, "spectrum", "unknown spectrum %d", (int)sea->spectrum);
  }
  const bool regular = sea->spectrum == SHIPSIM_SPECTRUM_REGULAR;
  int rc = check_ranges(sea, regular, diag);
  if (rc == SHIPSIM_OK)
    rc = check_breaking(sea, regular, depth, diag);
  if (rc == SHIPSIM_OK && !regular &&
      !(shipsim_wave_spectrum_density(sea, shipsim_wave_peak_frequency(sea)) > 0.0))
    rc = refuse(diag, "tp", "the %s spectrum has no energy for Hs %g m, Tp %g s (outside the "
                "model's range)", shipsim_wave_spectrum_name(sea->spectrum), sea->hs, sea->tp);
  return rc;
}
