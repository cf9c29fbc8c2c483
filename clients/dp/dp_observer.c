/*
 * dp_observer.c — nonlinear passive observer with wave filtering (shipsim/dp_observer.h).
 *
 * Fossen & Strand, "Passive nonlinear observer design for ships using Lyapunov methods:
 * full-scale experiments with a supply vessel", Automatica 35(1), 1999; Fossen 2021,
 * sec. 13.4, eqs. 13.109-13.113:
 *
 *   xi_hat'  = A_w xi_hat + K1 y~                        wave-frequency motion
 *   eta_hat' = R(psi) nu_hat + K2 y~                     low-frequency pose (NED)
 *   b_hat'   = -T_b^-1 b_hat + K3 y~                     earth-fixed bias
 *   M nu_hat'= -D nu_hat + R(psi)^T b_hat + tau + R(psi)^T K4 y~
 *   y_hat    = eta_hat + C_w xi_hat,   y~ = y - y_hat (heading wrapped)
 *
 * with, per DOF i, the wave model A_w = [0 I; -Omega^2 -2 Lambda Omega], C_w = [0 I], and
 * the gains (Fossen 2021 eqs. 13.117-13.119)
 *   K1 = [diag(-2 (zeta_n - lambda) omega_c / omega_0); diag(2 omega_0 (zeta_n - lambda))]
 *   K2 = diag(omega_c),   omega_c = cutoff_ratio omega_0 > omega_0
 *   K4 = M diag(k4),      K3 = k3_ratio K4   (k4 = 0.1, 0.1, 0.01; k3_ratio = 0.01)
 *   T_b = 10000 s
 * chosen so that 1/T_b << K3/K4 < omega_0 < omega_c: the loop from y to eta_hat then has
 * a notch at the wave peak and rolls off above omega_c, so wave-frequency motion does not
 * reach the low-frequency estimate the controller uses. psi is the measured heading when
 * it is valid, else the estimate. A channel without a valid measurement has y~ = 0: its
 * estimate dead-reckons on the model (thrust, bias, velocity) until a fix returns.
 * MSS ExPassiveObs uses K3 = 0.1 K4 and T_b = 1000 s; with a DGNSS's 0.15 m of white noise
 * that makes the bias estimate jitter by several kN per second, and with 1/T_b only ten
 * times below K3/K4 it settles 10 % short (the velocity injection carries the rest, and is
 * gone when the GNSS is): dead reckoning then froze a bias several kN wrong and drifted
 * 6 m in a minute in Hs 2.5 m. K3 = 0.01 K4 and T_b = 10 000 s halve that.
 */
#include "shipsim/dp_observer.h"

#include <math.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define MAX_SUBSTEP 0.02


static void invert3(const double m[9], double out[9])
{
  const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5], g = m[6],
               h = m[7], i = m[8];
  const double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  const double s = det != 0.0 ? 1.0 / det : 0.0;
  out[0] = (e * i - f * h) * s;
  out[1] = (c * h - b * i) * s;
  out[2] = (b * f - c * e) * s;
  out[3] = (f * g - d * i) * s;
  out[4] = (a * i - c * g) * s;
  out[5] = (c * d - a * f) * s;
  out[6] = (d * h - e * g) * s;
  out[7] = (b * g - a * h) * s;
  out[8] = (a * e - b * d) * s;
}

void shipsim_dp_observer_gains_default(shipsim_dp_observer_gains *g)
{
  g->wave_frequency = 2.0 * SHIPSIM_PI / 8.0;
  g->wave_damping = 0.1;
  g->notch_damping = 1.0;
  g->cutoff_ratio = 1.2;
  g->bias_time = 10000.0;
  g->k4[0] = 0.1;
  g->k4[1] = 0.1;
  g->k4[2] = 0.01;
  g->k3_ratio = 0.01;
}

void shipsim_dp_observer_init(shipsim_dp_observer *obs, const shipsim_dp_model *model,
                              const shipsim_dp_observer_gains *gains)
{
  memset(obs, 0, sizeof *obs);
  if (gains != NULL)
    obs->gains = *gains;
  else
    shipsim_dp_observer_gains_default(&obs->gains);
  memcpy(obs->mass, model->mass, sizeof obs->mass);
  memcpy(obs->damping, model->damping, sizeof obs->damping);
  invert3(obs->mass, obs->mass_inverse);
}

void shipsim_dp_observer_set(shipsim_dp_observer *obs, const double y[3])
{
  memset(obs->xi, 0, sizeof obs->xi);
  memset(obs->nu, 0, sizeof obs->nu);
  memset(obs->bias, 0, sizeof obs->bias);
  memcpy(obs->eta, y, sizeof obs->eta);
  obs->eta[2] = shipsim_wrap_pi(obs->eta[2]);
  obs->initialised = true;
}

void shipsim_dp_observer_innovation(const shipsim_dp_observer *obs, const double y[3],
                                    double out[3])
{
  for (int i = 0; i < 3; i++)
    out[i] = y[i] - (obs->eta[i] + obs->xi[3 + i]);
  out[2] = shipsim_wrap_pi(out[2]);
}

/* State: xi[6], eta[3], b[3], nu[3] = 15 values. */
typedef struct derivative_input {
  const shipsim_dp_observer *obs;
  const double *y;
  const bool *valid;
  const double *tau;
} derivative_input;

static void derivative(const derivative_input *in, const double x[15], double dx[15])
{
  const shipsim_dp_observer_gains *g = &in->obs->gains;
  const double *xi = x, *eta = x + 6, *b = x + 9, *nu = x + 12;
  double innovation[3];
  for (int i = 0; i < 3; i++)
    innovation[i] = in->valid[i] ? in->y[i] - (eta[i] + xi[3 + i]) : 0.0;
  innovation[2] = in->valid[2] ? shipsim_wrap_pi(innovation[2]) : 0.0;
  const double psi = in->valid[2] ? in->y[2] : eta[2];
  const double c = cos(psi), s = sin(psi);
  const double w0 = g->wave_frequency, wc = g->cutoff_ratio * w0;
  const double dz = g->notch_damping - g->wave_damping;
  const double k1 = -2.0 * dz * wc / w0, k1b = 2.0 * w0 * dz;
  for (int i = 0; i < 3; i++) {
    dx[i] = xi[3 + i] + k1 * innovation[i];
    dx[3 + i] = -w0 * w0 * xi[i] - 2.0 * g->wave_damping * w0 * xi[3 + i] + k1b * innovation[i];
  }
  /* eta' = R nu + K2 y~ */
  dx[6] = c * nu[0] - s * nu[1] + wc * innovation[0];
  dx[7] = s * nu[0] + c * nu[1] + wc * innovation[1];
  dx[8] = nu[2] + wc * innovation[2];
  /* K4 y~ in NED, then R^T (K4 y~ + b) in the body frame */
  const double *m = in->obs->mass;
  const double k4[3] = {g->k4[0] * m[0] * innovation[0], g->k4[1] * m[4] * innovation[1],
                        g->k4[2] * m[8] * innovation[2]};
  for (int i = 0; i < 3; i++)
    dx[9 + i] = -b[i] / g->bias_time + g->k3_ratio * k4[i];
  const double ned_x = b[0] + k4[0], ned_y = b[1] + k4[1];
  const double body[3] = {c * ned_x + s * ned_y, -s * ned_x + c * ned_y, b[2] + k4[2]};
  double force[3];
  const double *d = in->obs->damping;
  for (int i = 0; i < 3; i++)
    force[i] = in->tau[i] + body[i] - (d[3 * i] * nu[0] + d[3 * i + 1] * nu[1] + d[3 * i + 2] * nu[2]);
  const double *mi = in->obs->mass_inverse;
  for (int i = 0; i < 3; i++)
    dx[12 + i] = mi[3 * i] * force[0] + mi[3 * i + 1] * force[1] + mi[3 * i + 2] * force[2];
}

void shipsim_dp_observer_step(shipsim_dp_observer *obs, double dt, const double y[3],
                              const bool valid[3], const double tau[3])
{
  if (!(dt > 0.0))
    return;
  int steps = (int)ceil(dt / MAX_SUBSTEP);
  const double h = dt / (double)steps;
  derivative_input in = {obs, y, valid, tau};
  double x[15], k1[15], k2[15], x1[15];
  memcpy(x, obs->xi, sizeof obs->xi);
  memcpy(x + 6, obs->eta, sizeof obs->eta);
  memcpy(x + 9, obs->bias, sizeof obs->bias);
  memcpy(x + 12, obs->nu, sizeof obs->nu);
  for (int k = 0; k < steps; k++) {
    derivative(&in, x, k1);
    for (int i = 0; i < 15; i++)
      x1[i] = x[i] + h * k1[i];
    derivative(&in, x1, k2);
    for (int i = 0; i < 15; i++)
      x[i] += 0.5 * h * (k1[i] + k2[i]);
  }
  memcpy(obs->xi, x, sizeof obs->xi);
  memcpy(obs->eta, x + 6, sizeof obs->eta);
  memcpy(obs->bias, x + 9, sizeof obs->bias);
  memcpy(obs->nu, x + 12, sizeof obs->nu);
  obs->eta[2] = shipsim_wrap_pi(obs->eta[2]);
}
