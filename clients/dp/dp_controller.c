/*
 * dp_controller.c — nonlinear MIMO PID with anti-windup and wind feed-forward
 * (shipsim/dp_controller.h).
 *
 * Fossen 2021, sec. 12.2.5 (DP control, eqs. 12.135-12.137: the nonlinear PID in the body
 * frame with the integral of the earth-fixed error):
 *   eta~ = eta_hat - eta_d (heading wrapped),  nu~ = nu_hat - R(psi)^T eta_d'
 *   tau  = -R^T Kp eta~ - Kd nu~ - R^T Ki z  +  M R^T eta_d'' + D R^T eta_d'  -  w tau_wind
 *   z'   = eta~
 * R = R(psi_hat) about z. The integral is earth-fixed because what it cancels (current,
 * mean wave drift, wind the feed-forward misses) is fixed in the earth frame; rotating
 * the vessel then rotates the integral action with it. Gains by pole placement on the
 * decoupled M x'' + Kd x' + Kp x = 0 per DOF: Kp = M omega^2, Kd = 2 zeta omega M,
 * Ki = integral_ratio omega Kp (the MSS DP demo: omega = 0.1 diag(1, 1, 3), zeta = 1, ratio
 * 0.1; the defaults are tuned from it by shipsim-dp tune).
 * Feed-forward: the reference model's acceleration and velocity through the model, and
 * the wind load estimated from the wind sensor (shipsim_dp_wind_load), so a gust is
 * countered before the vessel moves (Fossen 2021, sec. 12.2.6).
 * Anti-windup: conditional integration (the integral stops growing in a DOF whose demand
 * the allocation could not give, in a DOF the operator holds, and while the reference
 * moves: the feed-forward carries a move, and an integral that grows on the tracking lag
 * of a 10 m move overshoots it and takes minutes to unwind), and a clamp |Ki z| <=
 * integral_limit times that DOF's thrust capacity.
 */
#include "shipsim/dp_controller.h"

#include <math.h>
#include <string.h>

#include "shipsim/dp_allocation.h"
#include "shipsim/scalar_math.h"

#define MOVING_SPEED 0.01            /* m/s of the reference */
#define MOVING_RATE (0.01 * SHIPSIM_PI / 180.0)  /* rad/s */


/* The defaults are the genetic algorithm's choice for the OSV (`shipsim-dp tune --seed 1`,
 * rounded); the MSS DP demo's hand tuning it started from is omega = 0.1 diag(1, 1, 3),
 * zeta = 1, integral ratio 0.1 with a 30 s setpoint filter (dp_tune.c). */
void shipsim_dp_controller_gains_default(shipsim_dp_controller_gains *g)
{
  g->omega[0] = g->omega[1] = 0.19;
  g->omega[2] = 0.50;
  g->zeta[0] = g->zeta[1] = g->zeta[2] = 0.83;
  g->integral_ratio = 0.15;
  g->integral_limit = 0.5;
  g->wind_feedforward = 1.0;
}

void shipsim_dp_controller_retune(shipsim_dp_controller *c)
{
  const double m[3] = {c->mass[0], c->mass[4], c->mass[8]};
  for (int i = 0; i < 3; i++) {
    const double w = c->gains.omega[i];
    c->kp[i] = m[i] * w * w;
    c->kd[i] = 2.0 * c->gains.zeta[i] * w * m[i];
    c->ki[i] = c->gains.integral_ratio * w * c->kp[i];
  }
}

void shipsim_dp_controller_init(shipsim_dp_controller *c, const shipsim_dp_model *model,
                                const shipsim_dp_controller_gains *gains)
{
  memset(c, 0, sizeof *c);
  if (gains != NULL)
    c->gains = *gains;
  else
    shipsim_dp_controller_gains_default(&c->gains);
  memcpy(c->mass, model->mass, sizeof c->mass);
  memcpy(c->damping, model->damping, sizeof c->damping);
  shipsim_dp_capacity(model, c->capacity);
  shipsim_dp_controller_retune(c);
}

/* Everything but the integral term, in the body frame. */
static void terms(shipsim_dp_controller *c, const double eta[3], const double nu[3],
                  const shipsim_dp_reference *ref, const double wind[3], double error_ned[3],
                  double out[3])
{
  const double psi = eta[2];
  const double cs = cos(psi), sn = sin(psi);
  error_ned[0] = eta[0] - ref->position[0];
  error_ned[1] = eta[1] - ref->position[1];
  error_ned[2] = shipsim_wrap_pi(eta[2] - ref->position[2]);
  const double e_body[3] = {cs * error_ned[0] + sn * error_ned[1],
                            -sn * error_ned[0] + cs * error_ned[1], error_ned[2]};
  const double v_d[3] = {cs * ref->velocity[0] + sn * ref->velocity[1],
                         -sn * ref->velocity[0] + cs * ref->velocity[1], ref->velocity[2]};
  const double a_d[3] = {cs * ref->acceleration[0] + sn * ref->acceleration[1],
                         -sn * ref->acceleration[0] + cs * ref->acceleration[1],
                         ref->acceleration[2]};
  for (int i = 0; i < 3; i++) {
    c->tau_p[i] = -c->kp[i] * e_body[i];
    c->tau_d[i] = -c->kd[i] * (nu[i] - v_d[i]);
    double ff = -c->gains.wind_feedforward * wind[i];
    for (int j = 0; j < 3; j++)
      ff += c->mass[3 * i + j] * a_d[j] + c->damping[3 * i + j] * v_d[j];
    c->tau_ff[i] = ff;
    out[i] = c->tau_p[i] + c->tau_d[i] + c->tau_ff[i];
  }
}

/* Ki z rotated to the body frame. */
static void integral_term(const shipsim_dp_controller *c, double psi, double out[3])
{
  const double cs = cos(psi), sn = sin(psi);
  const double kz[3] = {c->ki[0] * c->integral[0], c->ki[1] * c->integral[1],
                        c->ki[2] * c->integral[2]};
  out[0] = -(cs * kz[0] + sn * kz[1]);
  out[1] = -(-sn * kz[0] + cs * kz[1]);
  out[2] = -kz[2];
}

static void clamp_integral(shipsim_dp_controller *c)
{
  for (int i = 0; i < 3; i++) {
    if (!(c->ki[i] > 0.0))
      continue;
    const double limit = c->gains.integral_limit * c->capacity[i] / c->ki[i];
    if (c->integral[i] > limit)
      c->integral[i] = limit;
    if (c->integral[i] < -limit)
      c->integral[i] = -limit;
  }
}

void shipsim_dp_controller_step(shipsim_dp_controller *c, const double eta[3],
                                const double nu[3], const shipsim_dp_reference *ref,
                                const double wind[3], const bool active[3],
                                const bool saturated[3], double dt, double tau[3])
{
  double error_ned[3], rest[3], integral[3];
  memcpy(c->wind, wind, sizeof c->wind);
  terms(c, eta, nu, ref, wind, error_ned, rest);
  /* the position integral is held whenever either horizontal DOF is held or saturated:
   * it is one earth-fixed vector */
  const bool moving_xy = hypot(ref->velocity[0], ref->velocity[1]) > MOVING_SPEED;
  const bool moving_yaw = fabs(ref->velocity[2]) > MOVING_RATE;
  const bool hold_xy = !active[0] || !active[1] || saturated[0] || saturated[1] || moving_xy;
  if (!hold_xy) {
    c->integral[0] += dt * error_ned[0];
    c->integral[1] += dt * error_ned[1];
  }
  if (active[2] && !saturated[2] && !moving_yaw)
    c->integral[2] += dt * error_ned[2];
  clamp_integral(c);
  integral_term(c, eta[2], integral);
  for (int i = 0; i < 3; i++) {
    c->tau_i[i] = integral[i];
    tau[i] = active[i] ? rest[i] + integral[i] : 0.0;
  }
  memcpy(c->last_tau, tau, sizeof c->last_tau);
}

void shipsim_dp_controller_preset(shipsim_dp_controller *c, const double eta[3],
                                  const double nu[3], const shipsim_dp_reference *ref,
                                  const double wind[3], const bool active[3],
                                  const double tau_now[3])
{
  double error_ned[3], rest[3], integral[3];
  terms(c, eta, nu, ref, wind, error_ned, rest);
  integral_term(c, eta[2], integral);
  /* wanted body-frame integral action: tau_now - rest, for the active DOFs */
  double want[3];
  for (int i = 0; i < 3; i++)
    want[i] = active[i] ? tau_now[i] - rest[i] : integral[i];
  const double cs = cos(eta[2]), sn = sin(eta[2]);
  /* body -> NED: kz = -R want */
  const double kz_n = -(cs * want[0] - sn * want[1]);
  const double kz_e = -(sn * want[0] + cs * want[1]);
  const double kz_r = -want[2];
  if (c->ki[0] > 0.0 && c->ki[1] > 0.0 && (active[0] || active[1])) {
    c->integral[0] = kz_n / c->ki[0];
    c->integral[1] = kz_e / c->ki[1];
  }
  if (active[2] && c->ki[2] > 0.0)
    c->integral[2] = kz_r / c->ki[2];
  clamp_integral(c);
}
