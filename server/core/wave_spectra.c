/*
 * wave_spectra.c — wave spectra, cos-2s spreading, dispersion and encounter frequency
 * (equations and sources in shipsim/waves.h; Torsethaugen in wave_torsethaugen.c).
 *
 * Units: omega rad/s, S(omega) m^2 s, k rad/m, depth m, angles rad.
 */
#include <math.h>

#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "shipsim/waves.h"
#include "waves_internal.h"

#define PHILLIPS_ALPHA 0.0081   /* Pierson & Moskowitz (1964) */

const char *shipsim_wave_spectrum_name(shipsim_wave_spectrum spectrum)
{
  switch (spectrum) {
  case SHIPSIM_SPECTRUM_REGULAR: return "regular";
  case SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ: return "pm";
  case SHIPSIM_SPECTRUM_ITTC: return "ittc";
  case SHIPSIM_SPECTRUM_JONSWAP: return "jonswap";
  case SHIPSIM_SPECTRUM_TORSETHAUGEN: return "torsethaugen";
  case SHIPSIM_SPECTRUM_NONE: break;
  }
  return "none";
}

double shipsim_wave_peak_frequency(const shipsim_sea_system_config *sea)
{
  if (sea->tp > 0.0)
    return 2.0 * SHIPSIM_PI / sea->tp;
  if (sea->spectrum != SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ || !(sea->hs > 0.0))
    return 0.0;
  /* Fully developed: (5/16) Hs^2 wp^4 = alpha g^2. */
  const double g = SHIPSIM_GRAVITY;
  return pow(16.0 * PHILLIPS_ALPHA * g * g / (5.0 * sea->hs * sea->hs), 0.25);
}

/* S_PM(omega) of DNV-RP-C205 eq. 3.5.5.1 (also the ITTC two-parameter form). */
static double pierson_moskowitz(double hs, double wp, double omega)
{
  const double ratio4 = pow(wp / omega, 4.0);
  return 5.0 / 16.0 * hs * hs * pow(wp, 4.0) * pow(omega, -5.0) * exp(-1.25 * ratio4);
}

double shipsim_wave_spectrum_density(const shipsim_sea_system_config *sea, double omega)
{
  if (!(omega > 0.0) || !(sea->hs > 0.0))
    return 0.0;
  const double wp = shipsim_wave_peak_frequency(sea);
  switch (sea->spectrum) {
  case SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ:
    return wp > 0.0 ? pierson_moskowitz(sea->hs, wp, omega) : 0.0;
  case SHIPSIM_SPECTRUM_ITTC: {
    /* A w^-5 exp(-B w^-4) with A = 487 Hs^2/T0^4, B = 1949/T0^4 (T0 = Tp). */
    const double t4 = pow(sea->tp, 4.0);
    return 487.0 * sea->hs * sea->hs / t4 * pow(omega, -5.0) * exp(-1949.0 / t4 * pow(omega, -4.0));
  }
  case SHIPSIM_SPECTRUM_JONSWAP: {
    const double gamma = sea->gamma > 0.0 ? sea->gamma : SHIPSIM_DEFAULT_JONSWAP_GAMMA;
    const double sigma = omega <= wp ? 0.07 : 0.09;
    const double x = (omega - wp) / (sigma * wp);
    return (1.0 - 0.287 * log(gamma)) * pierson_moskowitz(sea->hs, wp, omega) *
           pow(gamma, exp(-0.5 * x * x));
  }
  case SHIPSIM_SPECTRUM_TORSETHAUGEN:
    return shipsim__torsethaugen(sea->hs, sea->tp, omega);
  case SHIPSIM_SPECTRUM_NONE:
  case SHIPSIM_SPECTRUM_REGULAR:
    break;
  }
  return 0.0;
}

double shipsim_wave_spreading(double s, double theta)
{
  if (!(s > 0.0))
    return 0.0;
  theta = remainder(theta, 2.0 * SHIPSIM_PI);
  /* Gamma(s+1) / Gamma(s+1/2) through lgamma: no overflow for large s. */
  const double norm = exp(lgamma(s + 1.0) - lgamma(s + 0.5)) / (2.0 * sqrt(SHIPSIM_PI));
  const double c = cos(0.5 * theta);
  return norm * pow(c * c, s);
}

double shipsim_wave_number(double omega, double depth)
{
  const double g = SHIPSIM_GRAVITY;
  const double deep = omega * omega / g;
  if (!(depth > 0.0) || deep * depth > 20.0)
    return deep;
  /* Newton on f(k) = g k tanh(k h) - omega^2 from k0 = deep / sqrt(tanh(deep h)). */
  double k = deep / sqrt(tanh(deep * depth));
  for (int i = 0; i < 50; i++) {
    const double t = tanh(k * depth);
    const double f = g * k * t - omega * omega;
    const double df = g * t + g * k * depth * (1.0 - t * t);
    const double step = f / df;
    k -= step;
    if (fabs(step) <= 1e-14 * k)
      break;
  }
  return k;
}

double shipsim_encounter_frequency(double omega, double wavenumber, double v_north,
                                   double v_east, double direction)
{
  return omega - wavenumber * (v_north * cos(direction) + v_east * sin(direction));
}
