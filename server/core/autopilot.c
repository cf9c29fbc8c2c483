/*
 * autopilot.c — heading autopilot with a rate-of-turn limit (shipsim/autopilot.h).
 *
 * Plant model for the design: Nomoto's first-order steering equation (Nomoto et al. 1957;
 * Fossen 2021, sec. 7.2)
 *     T r' + r = K delta,   K = K' U / L,   T = T' L / U
 * with non-dimensional K' = T' = 1 (merchant hulls lie around 1; the linearised S-175 of
 * config/vessels/s175_linear.yaml has K' 0.93, T' 0.8 at 7 m/s), U the speed through the water (at least
 * MIN_SPEED) and L the length between perpendiculars. The model only sets the gains; the
 * integral takes up what it gets wrong.
 *
 * Planner (each tick, heading error e_psi = wrap(psi_d - psi) in (-pi, pi]):
 *     r_target = sign(e_psi) min(0.85 r_lim, sqrt(2 a |e_psi|), |e_psi| / T)
 *     r_p     <- r_p + clamp(r_target - r_p, -a dt, +a dt),      a = r_lim / (2 T)
 * r_p never exceeds 0.85 r_lim (the margin keeps the ship's response, which lags r_p,
 * inside the limit: the Son & Nomoto S-175 overshoots a ramped rate order by about 10 %), accelerates and decelerates at a, and the sqrt term brings it to
 * zero as the heading is reached (the stopping distance of a turn at r is r^2 / 2a); the
 * linear term makes the approach smooth at the end.
 *
 * Rate-of-turn loop (steady-state feedforward from the Nomoto model, PI feedback):
 *     delta = r_p / K + k_p (r_p - r) + I,   I' = k_i (r_p - r)
 *     k_p = 2 / K   (closes the loop at a third of T),   k_i = k_p / T
 * (The feedforward leaves out the T r_p' / K term of the inverse model on purpose: it
 * would kick the rudder order by several degrees the tick a turn begins; the feedback
 * makes up the lag within the margin.)
 * delta is clamped to +-rudder_limit; the integral stops while the rudder is at the limit
 * in the direction it would push it (anti-windup) and never exceeds the limit itself.
 */
#include "shipsim/autopilot.h"

#include <math.h>

#include "shipsim/scalar_math.h"

#define GRAVITY 9.81
#define NOMOTO_K 1.0          /* K', non-dimensional */
#define NOMOTO_T 1.0          /* T', non-dimensional */
#define MIN_SPEED 1.0         /* m/s: below it the gains are those of 1 m/s */
#define ROT_MARGIN 0.85       /* the planner turns at most at this fraction of the limit */
#define DEFAULT_ROT_FACTOR 0.04

static double max_rudder_angle(const shipsim_vessel_config *c)
{
  double limit = 0.0;
  for (unsigned r = 0; r < c->rudder_count; r++)
    if (r == 0 || c->rudders[r].max_angle_deg * SHIPSIM_DEG < limit)
      limit = c->rudders[r].max_angle_deg * SHIPSIM_DEG;
  return limit;
}

void shipsim_autopilot_defaults(const shipsim_vessel_config *config, double *rot_limit,
                                double *rudder_limit)
{
  double length = config->particulars.length > 0.0 ? config->particulars.length : 100.0;
  if (rot_limit != NULL)
    *rot_limit = DEFAULT_ROT_FACTOR * sqrt(GRAVITY / length);
  if (rudder_limit != NULL)
    *rudder_limit = max_rudder_angle(config);
}

int shipsim_autopilot_check(const shipsim_vessel_config *config,
                            const shipsim_autopilot_settings *o, shipsim_refusal *why)
{
  const double max_angle = max_rudder_angle(config);
  if (config->rudder_count == 0)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "steering_mode",
                          "this vessel has no rudder for an autopilot to steer with");
  if (!isfinite(o->heading))
    return shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, "heading_order",
                          "heading_order is not a finite number");
  if (fabs(o->heading) > 2.0 * SHIPSIM_PI)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "heading_order",
                          "heading_order %.4g deg is outside -360 .. 360 deg",
                          o->heading / SHIPSIM_DEG);
  if (!isfinite(o->rot_limit))
    return shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, "rot_limit",
                          "rot_limit is not a finite number");
  if (o->rot_limit < 0.0 || o->rot_limit > SHIPSIM_AUTOPILOT_MAX_ROT_LIMIT)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "rot_limit",
                          "rot_limit %.4g deg/s is outside 0 (default) .. %.4g deg/s",
                          o->rot_limit / SHIPSIM_DEG,
                          SHIPSIM_AUTOPILOT_MAX_ROT_LIMIT / SHIPSIM_DEG);
  if (!isfinite(o->rudder_limit))
    return shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, "rudder_limit",
                          "rudder_limit is not a finite number");
  if (o->rudder_limit < 0.0 || o->rudder_limit > max_angle + 1e-12)
    return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "rudder_limit",
                          "rudder_limit %.4g deg is outside 0 (default) .. %.4g deg",
                          o->rudder_limit / SHIPSIM_DEG, max_angle / SHIPSIM_DEG);
  return SHIPSIM_OK;
}

shipsim_autopilot_settings shipsim_autopilot_resolve(const shipsim_vessel_config *config,
                                                     const shipsim_autopilot_settings *o)
{
  shipsim_autopilot_settings s = *o;
  double rot, rudder;
  shipsim_autopilot_defaults(config, &rot, &rudder);
  s.heading = shipsim_wrap_2pi(o->heading);
  if (!(s.rot_limit > 0.0))
    s.rot_limit = rot;
  if (!(s.rudder_limit > 0.0))
    s.rudder_limit = rudder;
  return s;
}

/* Nomoto gain K (1/s) and time constant T (s) at the speed through the water. */
static void nomoto(const shipsim_vessel_config *c, double speed, double *k, double *t)
{
  double length = c->particulars.length > 0.0 ? c->particulars.length : 100.0;
  double u = speed > MIN_SPEED ? speed : MIN_SPEED;
  *k = NOMOTO_K * u / length;
  *t = NOMOTO_T * length / u;
}

void shipsim_autopilot_engage(shipsim_autopilot *ap, const shipsim_vessel_config *config,
                              const shipsim_autopilot_settings *resolved,
                              const shipsim_autopilot_input *in)
{
  ap->settings = *resolved;
  if (ap->engaged)
    return;
  double k, t;
  nomoto(config, in->speed, &k, &t);
  const double limit = resolved->rudder_limit;
  ap->planned_rate = shipsim_clamp(in->rate_of_turn, -resolved->rot_limit, resolved->rot_limit);
  /* First output = feedforward at the present rate + feedback + integral = the order in
   * force: no jump on the rudder. */
  const double feedback = 2.0 / k * (ap->planned_rate - in->rate_of_turn);
  ap->output = shipsim_clamp(in->rudder_order, -limit, limit);
  ap->integral = shipsim_clamp(ap->output - ap->planned_rate / k - feedback, -limit, limit);
  ap->engaged = true;
}

void shipsim_autopilot_disengage(shipsim_autopilot *ap)
{
  ap->engaged = false;
  ap->planned_rate = 0.0;
  ap->integral = 0.0;
}

double shipsim_autopilot_step(shipsim_autopilot *ap, const shipsim_vessel_config *config,
                              const shipsim_autopilot_input *in, double dt)
{
  double k, t;
  nomoto(config, in->speed, &k, &t);
  const shipsim_autopilot_settings *s = &ap->settings;
  const double acceleration = s->rot_limit / (2.0 * t);

  /* planner */
  const double error = shipsim_wrap_pi(s->heading - in->heading);
  double target = fmin(ROT_MARGIN * s->rot_limit, sqrt(2.0 * acceleration * fabs(error)));
  target = fmin(target, fabs(error) / t);
  target = copysign(target, error);
  ap->planned_rate +=
      shipsim_clamp(target - ap->planned_rate, -acceleration * dt, acceleration * dt);

  /* rate-of-turn loop */
  const double kp = 2.0 / k, ki = kp / t;
  const double rate_error = ap->planned_rate - in->rate_of_turn;
  const double feedforward = ap->planned_rate / k;
  const double limit = s->rudder_limit;
  double delta = feedforward + kp * rate_error + ap->integral;
  const bool pushing_past_limit = (delta > limit && rate_error > 0.0) ||
                                  (delta < -limit && rate_error < 0.0);
  if (!pushing_past_limit) {
    ap->integral = shipsim_clamp(ap->integral + ki * rate_error * dt, -limit, limit);
    delta = feedforward + kp * rate_error + ap->integral;
  }
  ap->output = shipsim_clamp(delta, -limit, limit);
  return ap->output;
}
