/*
 * actuators.c — orders to actuals with the actuators' rate limits (shipsim/actuators.h).
 *
 * Each tick every actual moves towards its order by at most rate * dt:
 *   rudder      steering-gear rate max_rate_deg_s, angle within +-max_angle_deg
 *   shaft rpm   max_rpm_rate (rev/min per s), within [min_rpm, max_rpm]; with a
 *               shaft_time_constant T the shaft first follows the exact first-order lag
 *               n_c + (n - n_c) exp(-dt / T) and the rate limit then bounds that step;
 *               with max_power the engine's torque limit Q_max = max_power / (2 pi
 *               max_rpm / 60) (a constant-torque engine or motor below rated speed):
 *               while the propeller absorbs torque, Q d > 0 (Q and V_A of the last
 *               evaluation, state->torque and state->advance_speed; d the sense of
 *               rotation), |rpm| is kept at or below the speed n* at which it would
 *               absorb Q_max with the same V_A. The four-quadrant form Q = C_Q*(beta)
 *               (V_A^2 + (0.7 pi n D)^2) pi/8 rho D^3 with C_Q* held fixed gives
 *                 (0.7 pi n* D)^2 = (Q_max / (Q d)) (V_A^2 + (0.7 pi n D)^2) - V_A^2
 *               (n* = 0 when that is negative: the locked propeller alone would
 *               overload the engine). The shaft moves no faster than the rate limit.
 *               An overloaded engine slows; a diesel cannot drive a windmilling
 *               propeller astern until the ship has slowed. Applying the ceiling also
 *               below the limit makes the shaft settle on it instead of chattering by
 *               one rate step about it; keeping V_A in it makes the ceiling right near
 *               n = 0 (crash stop), where Q does not scale with n^2, and so
 *               independent of the tick.
 *   pitch       full pitch range in PITCH_RANGE_TIME_S
 *   azimuth     max_azimuth_rate_deg_s; the short way round when the thruster can turn
 *               through 360 deg, otherwise within [min_azimuth_deg, max_azimuth_deg]
 * This is exact for a rate-limited actuator (no overshoot, no chatter), which is what
 * the IMO steering-gear requirement describes. Failed actuators stay where they are.
 */
#include "shipsim/actuators.h"

#include <math.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define PITCH_RANGE_TIME_S 20.0

/* The rpm target within the engine's torque limit (see the top of the file). */
static double torque_limited(const shipsim_propulsor_config *p, const shipsim_propulsor_state *s,
                             double target)
{
  const double max_torque = p->max_power / (2.0 * SHIPSIM_PI * p->max_rpm / 60.0);
  const double sense = s->rpm != 0.0 ? (s->rpm > 0.0 ? 1.0 : -1.0) : (target > 0.0 ? 1.0 : -1.0);
  const double load = s->torque * sense;
  if (!(load > 0.0))
    return target;
  const double tip = 0.7 * SHIPSIM_PI * p->diameter / 60.0;   /* m/s per rev/min */
  const double v_a = s->advance_speed, v_r = tip * s->rpm;
  const double square = max_torque / load * (v_a * v_a + v_r * v_r) - v_a * v_a;
  const double allowed = square > 0.0 ? sqrt(square) / tip : 0.0;
  return sense * target > allowed ? sense * allowed : target;
}

static bool full_circle(const shipsim_propulsor_config *p)
{
  return p->max_azimuth_deg - p->min_azimuth_deg >= 360.0 - 1e-9;
}

void shipsim_actuators_init(const shipsim_vessel_config *config, shipsim_actuator_state *state)
{
  memset(state, 0, sizeof *state);
  state->rudder_count = config->rudder_count;
  state->propulsor_count = config->propulsor_count;
  /* Everything at rest: rudders amidships, shafts stopped, pitch zero (a fixed-pitch
   * propeller reports pitch ratio 0: not applicable), azimuths forward. */
}

void shipsim_actuators_step(const shipsim_vessel_config *config, shipsim_actuator_state *state,
                            double dt)
{
  for (unsigned i = 0; i < state->rudder_count; i++) {
    const shipsim_rudder_config *r = &config->rudders[i];
    shipsim_rudder_state *s = &state->rudders[i];
    if (s->failed)
      continue;
    double limit = r->max_angle_deg * SHIPSIM_DEG;
    s->order = shipsim_clamp(s->order, -limit, limit);
    const double step = r->max_rate_deg_s * SHIPSIM_DEG * dt;
    s->angle = shipsim_clamp(shipsim_approach(s->angle, s->order, step), -limit, limit);
  }
  for (unsigned i = 0; i < state->propulsor_count; i++) {
    const shipsim_propulsor_config *p = &config->propulsors[i];
    shipsim_propulsor_state *s = &state->propulsors[i];
    if (s->failed)
      continue;
    s->rpm_order = shipsim_clamp(s->rpm_order, p->min_rpm, p->max_rpm);
    double target = s->rpm_order;
    if (p->shaft_time_constant > 0.0)
      target = s->rpm_order + (s->rpm - s->rpm_order) * exp(-dt / p->shaft_time_constant);
    if (p->max_power > 0.0)
      target = torque_limited(p, s, target);
    s->rpm = shipsim_approach(s->rpm, target, p->max_rpm_rate * dt);
    if (p->controllable_pitch) {
      double range = p->max_pitch_ratio - p->min_pitch_ratio;
      s->pitch_ratio_order =
          shipsim_clamp(s->pitch_ratio_order, p->min_pitch_ratio, p->max_pitch_ratio);
      s->pitch_ratio = shipsim_approach(s->pitch_ratio, s->pitch_ratio_order,
                                range / PITCH_RANGE_TIME_S * dt);
    }
    if (p->kind == SHIPSIM_PROPULSOR_AZIMUTH || p->kind == SHIPSIM_PROPULSOR_POD) {
      double max_step = p->max_azimuth_rate_deg_s * SHIPSIM_DEG * dt;
      if (full_circle(p)) {
        double diff = shipsim_wrap_pi(s->azimuth_order - s->azimuth);
        s->azimuth = shipsim_wrap_pi(s->azimuth + shipsim_clamp(diff, -max_step, max_step));
      } else {
        double lo = p->min_azimuth_deg * SHIPSIM_DEG, hi = p->max_azimuth_deg * SHIPSIM_DEG;
        s->azimuth_order = shipsim_clamp(s->azimuth_order, lo, hi);
        s->azimuth =
            shipsim_clamp(shipsim_approach(s->azimuth, s->azimuth_order, max_step), lo, hi);
      }
    }
  }
}

int shipsim_telegraph_lookup(const shipsim_vessel_config *config, unsigned index, int step,
                             double *rpm, double *pitch_ratio)
{
  if (index >= config->propulsor_count)
    return SHIPSIM_E_NOT_FOUND;
  const shipsim_propulsor_config *p = &config->propulsors[index];
  for (unsigned i = 0; i < p->telegraph_count; i++) {
    if (p->telegraph[i].step == step) {
      *rpm = p->telegraph[i].rpm;
      *pitch_ratio = p->controllable_pitch ? p->telegraph[i].pitch_ratio : 0.0;
      return SHIPSIM_OK;
    }
  }
  return SHIPSIM_E_NOT_FOUND;
}
