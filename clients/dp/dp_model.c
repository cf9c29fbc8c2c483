/*
 * dp_model.c — the DP console's 3-DOF model of its vessel (shipsim/dp_model.h).
 *
 *   M = (M_RB + M_A)[i, j], D = D_linear[i, j] for i, j in (surge, sway, yaw) = (0, 1, 5)
 *   (Fossen 2021, sec. 7.3: the DP / low-speed model M nu' + D nu = tau, rows and columns
 *   of the 6-DOF matrices; shipsim/rigid_body.h gives M_RB about the body origin).
 *   Thrust law T = K n|n|, K = rho D^4 K_T0 / 60^2 (bollard pull of shipsim/propulsion.h).
 *   Wind: the vessel file's Blendermann (1994) block when it has one (shipsim/wind.h: the
 *   same coefficients the server's wind loads use — a DP system is set up with its
 *   vessel's wind coefficients); otherwise (Fossen 2021, sec. 10.1, the simple coefficient
 *   shapes for ships without wind-tunnel data): C_X = -c_x cos g, C_Y = -c_y sin g,
 *   C_N = -c_n sin 2g; c_x 0.7, c_y 0.8, c_n 0.1 (a supply vessel's superstructure sits
 *   forward: a wind on the starboard bow turns her to port); rho_air 1.225 kg/m^3.
 *   Areas: frontal B x 0.12 L, lateral L x 0.09 L (83 m OSV: 180 m^2 and 620 m^2).
 *   Forbidden zones: +-15 deg about the thrust direction whose jet points at another
 *   azimuth (thruster-thruster interaction, Fossen 2021 sec. 11.2.3; DNV-RP-E307 sec. 3
 *   advises barred zones for such pairs); lifted while the azimuth it protects is out.
 */
#include "shipsim/dp_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "shipsim/sensors.h"
#include "shipsim/wind.h"

#define RHO_AIR 1.225
#define ZONE_HALF_WIDTH (15.0 * SHIPSIM_DEG)
#define ZONE_DISTANCE 40.0

static const unsigned dof[3] = {0, 1, 5};

void shipsim_dp_model_estimate(double mass, double length, double beam, shipsim_dp_model *out)
{
  memset(out->mass, 0, sizeof out->mass);
  memset(out->damping, 0, sizeof out->damping);
  const double iz = mass * (0.25 * length) * (0.25 * length);
  out->mass[0] = 1.05 * mass;
  out->mass[4] = 1.5 * mass;
  out->mass[8] = 1.4 * iz;
  out->damping[0] = out->mass[0] / 100.0;
  out->damping[4] = out->mass[4] / 100.0;
  out->damping[8] = out->mass[8] / 10.0;
  out->length = length;
  out->beam = beam;
  out->wind_frontal_area = beam * 0.12 * length;
  out->wind_lateral_area = length * 0.09 * length;
  out->wind_cx = 0.7;
  out->wind_cy = 0.8;
  out->wind_cn = 0.1;
}

static bool inside(const shipsim_dp_zone *z, double a)
{
  const double width = shipsim_wrap_2pi(z->to - z->from);
  return shipsim_wrap_2pi(a - z->from) < width;
}

bool shipsim_dp_in_zone(const shipsim_dp_thruster *t, double a)
{
  for (unsigned z = 0; z < t->zone_count; z++)
    if (inside(&t->zones[z], a))
      return true;
  return false;
}

bool shipsim_dp_in_active_zone(const shipsim_dp_model *m, unsigned i, double a)
{
  const shipsim_dp_thruster *t = &m->thrusters[i];
  for (unsigned z = 0; z < t->zone_count; z++) {
    const int other = t->zones[z].protects;
    const bool in_force = other < 0 || (unsigned)other >= m->thruster_count ||
                          m->thrusters[other].available;
    if (in_force && inside(&t->zones[z], a))
      return true;
  }
  return false;
}

void shipsim_dp_model_add_zones(shipsim_dp_model *m)
{
  for (unsigned i = 0; i < m->thruster_count; i++) {
    shipsim_dp_thruster *t = &m->thrusters[i];
    if (t->kind != SHIPSIM_DP_AZIMUTH)
      continue;
    t->zone_count = 0;
    for (unsigned j = 0; j < m->thruster_count && t->zone_count < SHIPSIM_DP_MAX_ZONES; j++) {
      const shipsim_dp_thruster *o = &m->thrusters[j];
      if (j == i || o->kind != SHIPSIM_DP_AZIMUTH || hypot(o->x - t->x, o->y - t->y) > ZONE_DISTANCE)
        continue;
      /* the jet goes opposite to the thrust: thrust pointing away from the other one */
      double thrust_dir = atan2(o->y - t->y, o->x - t->x) + SHIPSIM_PI;
      t->zones[t->zone_count].from = shipsim_wrap_2pi(thrust_dir - ZONE_HALF_WIDTH);
      t->zones[t->zone_count].to = shipsim_wrap_2pi(thrust_dir + ZONE_HALF_WIDTH);
      t->zones[t->zone_count].protects = (int)j;
      t->zone_count++;
    }
  }
}

int shipsim_dp_model_from_vessel(const shipsim_vessel_config *v, shipsim_dp_model *out)
{
  memset(out, 0, sizeof *out);
  const shipsim_particulars *p = &v->particulars;
  shipsim_dp_model_estimate(p->mass, p->length, p->beam, out);
  if (v->fossen != NULL) {
    double m_rb[36];
    shipsim_rigid_body_mass(p, m_rb);
    for (unsigned i = 0; i < 3; i++) {
      for (unsigned j = 0; j < 3; j++) {
        out->mass[3 * i + j] = m_rb[6 * dof[i] + dof[j]] + v->fossen->added_mass[dof[i]][dof[j]];
        out->damping[3 * i + j] = v->fossen->linear_damping[dof[i]][dof[j]];
      }
    }
  }
  if (v->wind != NULL) {
    out->has_blendermann = true;
    out->blendermann = *v->wind;
  }
  shipsim_sensors_config sensors;
  if (v->sensors != NULL)
    sensors = *v->sensors;
  else
    shipsim_sensors_config_defaults(&sensors, v);
  if (sensors.count[SHIPSIM_SENSOR_GNSS] > 0)
    memcpy(out->gnss_antenna, sensors.sensors[SHIPSIM_SENSOR_GNSS][0].position,
           sizeof out->gnss_antenna);

  if (v->propulsor_count == 0)
    return SHIPSIM_E_INVALID;
  for (unsigned k = 0; k < v->propulsor_count && k < SHIPSIM_DP_MAX_THRUSTERS; k++) {
    const shipsim_propulsor_config *c = &v->propulsors[k];
    shipsim_dp_thruster *t = &out->thrusters[k];
    snprintf(t->name, sizeof t->name, "%s", c->name != NULL ? c->name : "thruster");
    t->x = c->position[0];
    t->y = c->position[1];
    const double d2 = c->diameter * c->diameter;
    t->thrust_coefficient = p->water_density * d2 * d2 * c->kt[0] / 3600.0;
    t->max_rpm = c->max_rpm;
    t->min_rpm = c->min_rpm;
    t->max_thrust = shipsim_dp_rpm_to_thrust(t, c->max_rpm);
    t->available = true;
    switch (c->kind) {
    case SHIPSIM_PROPULSOR_TUNNEL:
      t->kind = SHIPSIM_DP_TUNNEL;
      t->min_thrust = shipsim_dp_rpm_to_thrust(t, c->min_rpm);
      break;
    case SHIPSIM_PROPULSOR_AZIMUTH:
    case SHIPSIM_PROPULSOR_POD:
      t->kind = SHIPSIM_DP_AZIMUTH;
      t->min_thrust = 0.0; /* the DP turns an azimuth rather than reversing it */
      t->min_azimuth = c->min_azimuth_deg * SHIPSIM_DEG;
      t->max_azimuth = c->max_azimuth_deg * SHIPSIM_DEG;
      t->max_azimuth_rate = c->max_azimuth_rate_deg_s * SHIPSIM_DEG;
      break;
    case SHIPSIM_PROPULSOR_SHAFT:
      t->kind = SHIPSIM_DP_FIXED;
      t->min_thrust = shipsim_dp_rpm_to_thrust(t, c->min_rpm);
      break;
    }
    out->thruster_count = k + 1;
  }
  shipsim_dp_model_add_zones(out);
  return SHIPSIM_OK;
}

double shipsim_dp_rpm_to_thrust(const shipsim_dp_thruster *t, double rpm)
{
  return t->thrust_coefficient * rpm * fabs(rpm);
}

double shipsim_dp_thrust_to_rpm(const shipsim_dp_thruster *t, double thrust)
{
  if (!(t->thrust_coefficient > 0.0))
    return 0.0;
  double rpm = copysign(sqrt(fabs(thrust) / t->thrust_coefficient), thrust);
  return rpm < t->min_rpm ? t->min_rpm : (rpm > t->max_rpm ? t->max_rpm : rpm);
}

void shipsim_dp_wind_load(const shipsim_dp_model *m, double speed, double direction,
                          double tau[3])
{
  if (m->has_blendermann) {
    const shipsim_wind_config *w = &m->blendermann;
    double c[4];
    shipsim_wind_coefficients(w, -direction, c);
    const double qb = 0.5 * SHIPSIM_AIR_DENSITY * speed * speed;
    tau[0] = qb * w->frontal_area * c[0];
    tau[1] = qb * w->lateral_area * c[1];
    tau[2] = qb * w->lateral_area * w->length_overall * c[3];
    return;
  }
  const double q = 0.5 * RHO_AIR * speed * speed;
  tau[0] = -m->wind_cx * cos(direction) * q * m->wind_frontal_area;
  tau[1] = -m->wind_cy * sin(direction) * q * m->wind_lateral_area;
  tau[2] = -m->wind_cn * sin(2.0 * direction) * q * m->wind_lateral_area * m->length;
}
