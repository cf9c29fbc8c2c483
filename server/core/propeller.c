/*
 * propeller.c — open-water thrust and torque of a propeller in all four quadrants
 * (shipsim_propeller_open_water). SI units, n in rev/s, body-frame axis of the propulsor.
 *
 *   J = V_A / (n D),  beta = atan2(V_A, 0.7 pi n D),  V_r^2 = V_A^2 + (0.7 pi n D)^2
 *
 * The published first-quadrant curve:   T = rho n^2 D^4 K_T(J),  Q = rho n^2 D^5 K_Q(J),
 *   K_T(J) = kt0 + kt1 J + kt2 J^2   (K_Q likewise, where the vessel gives one).
 *
 * With a four-quadrant series (four_quadrant.c) the published curve holds where it was
 * measured, beta in [0, beta_0] with beta_0 the advance angle at which K_T(J) falls to
 * zero, and the B-series characteristic elsewhere, scaled by s = K_T(0) / K_T,series(0)
 * so that both give the same bollard pull. The two are blended with a raised cosine over
 * RAMP (10 deg) of beta on either side, so thrust and torque are continuous in n and V_A:
 *   C*(beta) = w(beta) C*_published(beta) + (1 - w(beta)) s C*_series(beta)
 *   C*_published(beta) = 8 K(J) / (pi (J^2 + (0.7 pi)^2)),  J = 0.7 pi tan(beta)
 *   T = C_T* (pi/8) rho V_r^2 D^2,   Q = C_Q* (pi/8) rho V_r^2 D^3
 * (the two forms agree: C*_published (pi/8) rho V_r^2 D^2 = rho n^2 D^4 K_T(J)).
 * Torque: the published K_Q blended the same way (scaled by K_Q(0) / K_Q,series(0)), or,
 * without a published K_Q, the series torque scaled by s everywhere.
 *
 * Without a series the published curve is continued through zero as one expression, the
 * foundation's behaviour (adequate for thrusters that never see a crash stop):
 *   T = rho D^4 (kt0 n|n| + kt1 |n| V_A / D + kt2 V_A |V_A| / D^2),  Q likewise with kq;
 * with no kq either, Q from actuator-disc momentum theory, P = |T| (|V_A| + u_i) / 0.7,
 * u_i = (-|V_A| + sqrt(V_A^2 + 2|T| / (rho A))) / 2, 0.7 a typical ratio of ideal to real
 * efficiency, Q = P / (2 pi |n|) sign(n).
 *
 * Controllable pitch: thrust and torque scale with pitch_ratio / max_pitch_ratio — a
 * linear pitch law and an idealisation (a real CPP at zero pitch still absorbs some
 * torque, which is not modelled).
 */
#include "shipsim/propulsion.h"

#include <math.h>

#include "shipsim/scalar_math.h"

#define RAMP (10.0 * SHIPSIM_PI / 180.0) /* width of the blend, rad of beta */
#define LARGEST_J 1.6                    /* beta_0 when K_T(J) has no root up to here */
#define IDEAL_TO_REAL_EFFICIENCY 0.7
#define TIP_FACTOR (0.7 * SHIPSIM_PI)    /* V_tangential at 0.7 R = 0.7 pi n D */

static double polynomial(const double c[3], double x)
{
  return c[0] + x * (c[1] + x * c[2]);
}

/* The smallest J > 0 where K_T(J) = 0, or LARGEST_J. */
static double zero_thrust_advance(const double kt[3])
{
  double root = LARGEST_J;
  if (kt[2] == 0.0) {
    if (kt[1] < 0.0)
      root = -kt[0] / kt[1];
  } else {
    const double disc = kt[1] * kt[1] - 4.0 * kt[2] * kt[0];
    if (disc >= 0.0) {
      const double q = sqrt(disc);
      const double r1 = (-kt[1] - q) / (2.0 * kt[2]), r2 = (-kt[1] + q) / (2.0 * kt[2]);
      const double lo = fmin(r1, r2), hi = fmax(r1, r2);
      root = lo > 0.0 ? lo : (hi > 0.0 ? hi : LARGEST_J);
    }
  }
  return root > 0.0 && root < LARGEST_J ? root : LARGEST_J;
}

/* Weight of the published curve at advance angle beta. */
static double published_weight(double beta, double beta_0)
{
  if (beta >= 0.0 && beta <= beta_0)
    return 1.0;
  if (beta < 0.0 && beta > -RAMP)
    return 0.5 * (1.0 + cos(SHIPSIM_PI * beta / RAMP));
  if (beta > beta_0 && beta < beta_0 + RAMP)
    return 0.5 * (1.0 + cos(SHIPSIM_PI * (beta - beta_0) / RAMP));
  return 0.0;
}

static bool has_torque_curve(const shipsim_propulsor_config *c)
{
  return c->kq[0] != 0.0 || c->kq[1] != 0.0 || c->kq[2] != 0.0;
}

static void four_quadrant(const shipsim_propulsor_config *c, double rho, double n,
                          double va, double *thrust, double *torque)
{
  const double d = c->diameter;
  const double tangential = TIP_FACTOR * n * d;
  const double vr2 = va * va + tangential * tangential;
  *thrust = *torque = 0.0;
  if (!(vr2 > 0.0))
    return;
  const double beta = atan2(va, tangential);
  const double beta_0 = atan(zero_thrust_advance(c->kt) / TIP_FACTOR);
  const double w = published_weight(beta, beta_0);
  const bool torque_curve = has_torque_curve(c);
  const double bollard_factor = SHIPSIM_PI / 8.0 * TIP_FACTOR * TIP_FACTOR; /* K = C* this at J=0 */

  double ct = 0.0, cq = 0.0;
  if (w > 0.0) {
    const double j = TIP_FACTOR * tan(beta);
    const double to_star = 8.0 / (SHIPSIM_PI * (j * j + TIP_FACTOR * TIP_FACTOR));
    ct = w * to_star * polynomial(c->kt, j);
    if (torque_curve)
      cq = w * to_star * polynomial(c->kq, j);
  }
  if (w < 1.0 || !torque_curve) {
    double ct_s, cq_s, ct_0, cq_0;
    shipsim_four_quadrant_coefficients(c->four_quadrant, beta, &ct_s, &cq_s);
    shipsim_four_quadrant_coefficients(c->four_quadrant, 0.0, &ct_0, &cq_0);
    const double s_t = c->kt[0] / (ct_0 * bollard_factor);
    ct += (1.0 - w) * s_t * ct_s;
    if (torque_curve)
      cq += (1.0 - w) * c->kq[0] / (cq_0 * bollard_factor) * cq_s;
    else
      cq = s_t * cq_s;
  }
  *thrust = ct * SHIPSIM_PI / 8.0 * rho * vr2 * d * d;
  *torque = cq * SHIPSIM_PI / 8.0 * rho * vr2 * d * d * d;
}

static void continued_curve(const shipsim_propulsor_config *c, double rho, double n,
                            double va, double *thrust, double *torque)
{
  const double d = c->diameter;
  const double d4 = d * d * d * d;
  *thrust = rho * d4 * (c->kt[0] * n * fabs(n) + c->kt[1] * fabs(n) * va / d +
                        c->kt[2] * va * fabs(va) / (d * d));
  if (has_torque_curve(c)) {
    *torque = rho * d4 * d * (c->kq[0] * n * fabs(n) + c->kq[1] * fabs(n) * va / d +
                              c->kq[2] * va * fabs(va) / (d * d));
    return;
  }
  const double disc_area = SHIPSIM_PI * d * d / 4.0;
  const double ua = fabs(va), t = fabs(*thrust);
  const double induced = 0.5 * (-ua + sqrt(ua * ua + 2.0 * t / (rho * disc_area)));
  const double power = t * (ua + induced) / IDEAL_TO_REAL_EFFICIENCY;
  *torque = fabs(n) > 1e-9 ? copysign(power / (2.0 * SHIPSIM_PI * fabs(n)), n) : 0.0;
}

void shipsim_propeller_open_water(const shipsim_propulsor_config *config, double rho,
                                  double n, double advance_speed, double pitch_ratio,
                                  double *thrust, double *torque)
{
  if (config->four_quadrant != SHIPSIM_FOUR_QUADRANT_NONE)
    four_quadrant(config, rho, n, advance_speed, thrust, torque);
  else
    continued_curve(config, rho, n, advance_speed, thrust, torque);
  if (config->controllable_pitch && config->max_pitch_ratio > 0.0) {
    const double f = pitch_ratio / config->max_pitch_ratio;
    *thrust *= f;
    *torque *= f;
  }
}
