/*
 * wave_torsethaugen.c — the Torsethaugen two-peaked spectrum (wind sea + swell) from Hs and
 * Tp of the total sea.
 *
 * Source: K. Torsethaugen (1996), "Model for a doubly peaked wave spectrum", SINTEF report
 * STF22 A96204 for Norsk Hydro, with the parameter values and peak split of Fossen's MSS
 * torsetSpectrum.m (Kleiven/Sagatun/Fossen/Smogeli). Each peak j (w = wind sea, s = swell)
 * is a generalised JONSWAP in frequency f (Hz):
 *
 *   S_j(f) = G0 A_gamma (Tp_j Hs_j^2 / 16) (f Tp_j)^-n exp(-(n/m) (f Tp_j)^-m)
 *            gamma_j^exp(-(f Tp_j - 1)^2 / (2 sigma^2)),   sigma = 0.07 / 0.09 below / above
 *   G0 = m (n/m)^((n-1)/m) / Gamma((n-1)/m),   A_gamma = (1 + f1 ln(gamma)^f2) / gamma
 *
 * and S(omega) = (S_w(f) + S_s(f)) / (2 pi). The split between the peaks depends on where Tp
 * lies against T_f = 6.6 Hs^(1/3), the period of a fully developed sea for that Hs: below
 * it the wind sea dominates, above it the swell. Units: Hs m, Tp s, omega rad/s, S m^2 s.
 */
#include <math.h>

#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "waves_internal.h"

typedef struct peak {
  double hs, tp, gamma, n, m;
} peak;

/* G0: normalises the generalised PM shape f^-n exp(-(n/m) f^-m) to unit area. */
static double shape_norm(double n, double m)
{
  const double g = (n - 1.0) / m;
  return m * pow(n / m, g) / tgamma(g);
}

/* A_gamma: the normalisation of the peak enhancement (fit coefficients of the model). */
static double gamma_norm(double gamma, double n, double m)
{
  if (gamma <= 1.0)
    return 1.0;
  const double b1 = 2.0 * pow(m, 0.28) - 5.3;
  const double c1 = -1.45 * pow(m, 0.1) + 0.96;
  const double f1 = 4.1 * pow(n - b1, c1);
  const double a2 = 2.2 / pow(m, 3.3) + 0.57;
  const double b2 = -0.58 * pow(m, 0.37) + 0.53;
  const double c2 = -1.04 / pow(m, 1.9) + 0.94;
  const double f2 = a2 * pow(n, b2) + c2;
  return (1.0 + f1 * pow(log(gamma), f2)) / gamma;
}

static double peak_density(const peak *p, double f)
{
  if (!(p->hs > 0.0) || !(p->tp > 0.0))
    return 0.0;
  const double fn = f * p->tp;
  const double sigma = fn < 1.0 ? 0.07 : 0.09;
  const double enhancement = pow(p->gamma, exp(-(fn - 1.0) * (fn - 1.0) / (2.0 * sigma * sigma)));
  return shape_norm(p->n, p->m) * gamma_norm(p->gamma, p->n, p->m) * p->tp * p->hs * p->hs /
         16.0 * pow(fn, -p->n) * exp(-(p->n / p->m) * pow(fn, -p->m)) * enhancement;
}

/* Split (Hs, Tp) into the wind sea and swell peaks. */
static void split(double hs, double tp, peak *wind, peak *swell)
{
  const double g = SHIPSIM_GRAVITY;
  const double tf = 6.6 * cbrt(hs);
  const double steep_gamma = 35.0 * (1.0 + 3.5 * exp(-hs));   /* kg (1 + kg0 exp(-Hs/kg1)) */
  const double n = 0.5 * sqrt(hs) + 3.2;
  if (tp < tf) {
    /* Wind sea dominated. */
    const double tl = 2.0 * sqrt(hs);
    const double eps = (tf - tp) / (tf - tl);
    const double r = 0.3 * exp(-(eps / 0.5) * (eps / 0.5)) + 0.7;
    wind->hs = r * hs;
    swell->hs = sqrt(1.0 - r * r) * hs;
    wind->tp = tp;
    swell->tp = tf + 2.0;
    wind->gamma = steep_gamma * pow(2.0 * SHIPSIM_PI / g * wind->hs / (tp * tp), 0.857);
    swell->gamma = 1.0;
    wind->n = swell->n = n;
    wind->m = swell->m = 4.0;
  } else {
    /* Swell dominated. */
    const double eps = (tp - tf) / (25.0 - tf);
    const double r = 0.4 * exp(-(eps / 0.3) * (eps / 0.3)) + 0.6;
    swell->hs = r * hs;
    wind->hs = sqrt(1.0 - r * r) * hs;
    swell->tp = tp;
    swell->n = wind->n = n;
    swell->m = 4.0;
    wind->m = 4.0 * (1.0 - 0.7 * exp(-hs / 3.0));
    const double s4 = 0.08 * (1.0 - exp(-hs / 3.0));
    wind->tp = pow(shape_norm(wind->n, wind->m) * wind->hs * wind->hs /
                       (16.0 * s4 * pow(0.4, wind->n)),
                   1.0 / (wind->n - 1.0));
    wind->gamma = 1.0;
    swell->gamma =
        steep_gamma * pow(2.0 * SHIPSIM_PI / g * hs / (tf * tf), 0.857) * (1.0 + 6.0 * eps);
  }
}

double shipsim__torsethaugen(double hs, double tp, double omega)
{
  if (!(hs > 0.0) || !(tp > 0.0) || !(omega > 0.0))
    return 0.0;
  peak wind, swell;
  split(hs, tp, &wind, &swell);
  const double f = omega / (2.0 * SHIPSIM_PI);
  const double s = (peak_density(&wind, f) + peak_density(&swell, f)) / (2.0 * SHIPSIM_PI);
  return isfinite(s) && s > 0.0 ? s : 0.0;
}
