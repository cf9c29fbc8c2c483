/*
 * propulsion.c — generic propeller, thruster and rudder loads (shipsim/propulsion.h).
 * Body frame (x forward, y starboard, z down), SI units, n = rpm / 60 rev/s.
 *
 * Propulsors: the water meets the propulsor at its position r with the hull's velocity
 * through the water v = nu_r,1 + nu_r,2 x r; the advance speed along the axis a(azimuth)
 * is V_A = (1 - w) v . a. Thrust and torque from the open-water characteristic
 * (propeller.c), except tunnel thrusters:
 *   T = rho D^4 (kt0 n|n| + kt1 |n| V_A / D) f(|u| / U_jet),  U_jet = sqrt(T_0 / (rho A)),
 *   T_0 = rho D^4 kt0 n^2 the bollard thrust, V_A the sway inflow through the tunnel,
 *   u the surge speed at the thruster, f the forward-speed loss curve below.
 * Force on the hull (1 - t) T a at r (tunnels: t = 0, the tunnel is the hull); power
 * |Q 2 pi n|.
 *
 * Tunnel thrusters lose effect when the ship moves: the jet is bent aft and the pressure
 * it induces on the hull changes. Model tests by KMW at HyA on a 60 000 tdw tanker with a
 * 1 500 hp bow thruster (International Shipbuilding Progress 14 (156), 1967,
 * doi:10.3233/ISP-1967-1415601) found the turning moment down to 50 % at 4 kn and back
 * to its zero-speed value at 15 kn. We apply that curve to the thrust, piecewise linear in
 * the ratio of ship speed to jet speed, which is what such curves collapse on (Beveridge,
 * "Design and performance of bow thrusters", Marine Technology 1972):
 *   f = 1 at 0, 0.5 at 0.32, 1 at 1.22 and above.
 * The knots were converted with an estimate for that thruster (1 100 kW, D about 2.0 m,
 * 130 kN: U_jet = 6.3 m/s) — an estimate of ours, not a published figure.
 *
 * Rudder (Fujii & Tsuda normal-force formula, as used by the MMG standard method,
 * Yasukawa & Yoshimura 2015, eqs. 45-46):
 *   F_N = 1/2 rho A_R U_R^2 f_alpha sin(alpha_R),  f_alpha = 6.13 Lambda / (Lambda + 2.25)
 *   alpha_R = delta + atan2(v_R, u_R), v_R = v + x_R r (sway of the water at the rudder)
 *   X_R = -F_N sin(delta),  Y_R = -F_N cos(delta)   (delta > 0: starboard helm)
 * Inflow u_R: the water speed at the rudder plus, behind a propeller giving thrust T > 0,
 * half the slipstream acceleration of an actuator disc of diameter D:
 *   u_inf = sqrt(u^2 + 8 T / (rho pi D^2)),  u_R = u + 0.5 (u_inf - u).
 * No hull flow-straightening is modelled here (the MMG model adds it).
 */
#include "shipsim/propulsion.h"

#include <math.h>
#include <string.h>

#include "shipsim/scalar_math.h"
#include "shipsim/vector3.h"

void shipsim_propulsor_axis(const shipsim_propulsor_config *config, double azimuth,
                            double axis[3])
{
  switch (config->kind) {
  case SHIPSIM_PROPULSOR_TUNNEL:
    axis[0] = 0.0;
    axis[1] = 1.0; /* positive rpm pushes to starboard */
    axis[2] = 0.0;
    return;
  case SHIPSIM_PROPULSOR_AZIMUTH:
  case SHIPSIM_PROPULSOR_POD:
    axis[0] = cos(azimuth);
    axis[1] = sin(azimuth);
    axis[2] = 0.0;
    return;
  case SHIPSIM_PROPULSOR_SHAFT:
  default:
    axis[0] = 1.0;
    axis[1] = 0.0;
    axis[2] = 0.0;
    return;
  }
}

/* Velocity of the water relative to a point r of the hull: -(nu1 + nu2 x r) ... returned
 * as the hull's velocity through the water at r, nu1 + nu2 x r. */
static void velocity_at(const double nu_r[6], const double r[3], double out[3])
{
  double w[3];
  shipsim_cross3(nu_r + 3, r, w);
  out[0] = nu_r[0] + w[0];
  out[1] = nu_r[1] + w[1];
  out[2] = nu_r[2] + w[2];
}

static void apply_force_at(const double r[3], const double f[3], double force[6])
{
  double m[3];
  shipsim_cross3(r, f, m);
  force[0] = f[0];
  force[1] = f[1];
  force[2] = f[2];
  force[3] = m[0];
  force[4] = m[1];
  force[5] = m[2];
}

/* Forward-speed loss of a tunnel thruster: (speed ratio, factor), linear in between. */
static const double tunnel_curve[][2] = {{0.0, 1.0}, {0.32, 0.5}, {1.22, 1.0}};

double shipsim_tunnel_thrust_factor(double speed_ratio)
{
  const size_t points = sizeof tunnel_curve / sizeof tunnel_curve[0];
  const double x = fabs(speed_ratio);
  if (!(x < tunnel_curve[points - 1][0]))
    return 1.0; /* also for NaN: no loss rather than a poisoned force */
  for (size_t i = 1; i < points; i++) {
    if (x <= tunnel_curve[i][0]) {
      const double x0 = tunnel_curve[i - 1][0], y0 = tunnel_curve[i - 1][1];
      const double x1 = tunnel_curve[i][0], y1 = tunnel_curve[i][1];
      return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  }
  return 1.0;
}

static void tunnel_load(const shipsim_propulsor_config *config, double rho, double n,
                        double u_a, double surge, double *thrust, double *torque)
{
  const double d = config->diameter;
  const double d4 = d * d * d * d;
  const double bollard = rho * d4 * config->kt[0] * n * n;
  const double jet = sqrt(bollard / (rho * SHIPSIM_PI * d * d / 4.0));
  const double factor = jet > 1e-9 ? shipsim_tunnel_thrust_factor(surge / jet) : 1.0;
  shipsim_propulsor_config plain = *config;
  plain.kt[2] = 0.0;
  plain.four_quadrant = SHIPSIM_FOUR_QUADRANT_NONE;
  plain.controllable_pitch = false;
  shipsim_propeller_open_water(&plain, rho, n, u_a, 0.0, thrust, torque);
  *thrust *= factor;
}

void shipsim_propulsor_load_compute(const shipsim_propulsor_config *config,
                                    const shipsim_propulsor_state *state, double rho,
                                    const double nu_r[6], shipsim_propulsor_load *out)
{
  memset(out, 0, sizeof *out);
  if (state->failed)
    return;
  double axis[3], v[3];
  shipsim_propulsor_axis(config, state->azimuth, axis);
  velocity_at(nu_r, config->position, v);
  const double u_a = (1.0 - config->wake_fraction) * (v[0] * axis[0] + v[1] * axis[1]);
  const double n = state->rpm / 60.0;
  double thrust, torque;
  if (config->kind == SHIPSIM_PROPULSOR_TUNNEL)
    tunnel_load(config, rho, n, u_a, v[0], &thrust, &torque);
  else
    shipsim_propeller_open_water(config, rho, n, u_a, state->pitch_ratio, &thrust, &torque);
  out->thrust = thrust;
  out->torque = torque;
  out->power = fabs(torque * 2.0 * SHIPSIM_PI * n);
  out->advance_speed = u_a;

  const double effective = config->kind == SHIPSIM_PROPULSOR_TUNNEL
                               ? thrust
                               : (1.0 - config->thrust_deduction) * thrust;
  const double f[3] = {effective * axis[0], effective * axis[1], effective * axis[2]};
  apply_force_at(config->position, f, out->force);
}

void shipsim_rudder_force(const shipsim_rudder_config *config, double angle, double rho,
                          const double nu_r[6], double slipstream_thrust,
                          double propeller_diameter, double force[6])
{
  double v[3];
  velocity_at(nu_r, config->position, v);
  double u_r = v[0];
  if (slipstream_thrust > 0.0 && propeller_diameter > 0.0 && u_r > -0.5) {
    const double u = u_r > 0.0 ? u_r : 0.0;
    const double u_inf =
        sqrt(u * u + 8.0 * slipstream_thrust /
                         (rho * SHIPSIM_PI * propeller_diameter * propeller_diameter));
    u_r = u + 0.5 * (u_inf - u);
  }
  const double v_r = v[1];
  const double speed2 = u_r * u_r + v_r * v_r;
  const double lambda = config->aspect_ratio;
  const double f_alpha = 6.13 * lambda / (lambda + 2.25);
  /* Going astern the flow meets the rudder from behind: the angle of attack is measured
   * against the reversed flow, which atan2 gives directly. */
  const double alpha = angle + atan2(v_r, fabs(u_r) > 1e-9 ? u_r : 1e-9);
  const double normal = 0.5 * rho * config->area * speed2 * f_alpha * sin(alpha);
  const double f[3] = {-normal * sin(angle), -normal * cos(angle), 0.0};
  apply_force_at(config->position, f, force);
}
