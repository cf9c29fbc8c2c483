/*
 * sensor_models.c — what each kind of sensor measures (shipsim/sensors.h).
 *
 * r is the sensor's position in the body frame, R = R(Theta) (zyx, Fossen 2021 eq. 2.18),
 * nu1 = [u v w], omega = [p q r]. Noise w ~ N(0, 1) from the sensor's own generator.
 *
 * GNSS (antenna):   p = eta[0:3] + R r;   v = R (nu1 + omega x r)
 *   north/east = p_n,e + b + sigma w;  b_k+1 = e^(-h/T) b_k + sigma_b sqrt(1 - e^(-2h/T)) w
 *   (first-order Gauss-Markov bias, Brown & Hwang, "Introduction to Random Signals and
 *   Applied Kalman Filtering", 4th ed. 2012, sec. 2.9; the slowly wandering error of a
 *   DGNSS fix), SOG = |v_ne| + sigma_v w, COG = atan2(v_e, v_n); lat/lon from the noisy
 *   north/east (shipsim/geodesy.h).
 * Gyro:  heading = psi + b + sigma w (wrapped [0, 2 pi)),
 *        ROT = psi' = (sin phi q + cos phi r) / cos theta + sigma_r w (Fossen eq. 2.29).
 * MRU:   roll, pitch = phi, theta + sigma w; rates p, q (+ sigma w);
 *        heave = down of the MRU point = d + (R r)_z - r_z (positive down), heave rate
 *        = (R (nu1 + omega x r))_z; specific force
 *        f = nu1' + omega x nu1 + omega' x r + omega x (omega x r) - R^T [0 0 g]
 *        (what a strapdown accelerometer at r senses; Fossen sec. 14.4).
 * Wind (anemometer): true wind velocity (towards) w_ne = -U [cos beta, sin beta];
 *        sensor velocity v from above; apparent air velocity a = w_ne - v_ne;
 *        apparent speed |a| + sigma w, apparent direction (from, off the bow)
 *        = atan2(-a_e, -a_n) - psi + sigma_d w; the instrument's true wind is computed
 *        back from its own noisy apparent reading and the motion (as MWV "T" sentences
 *        are), so its noise is the apparent noise carried through.
 * The wind speed is the environment's 10 m value; no height profile is applied.
 */
#include <math.h>
#include <string.h>

#include "sensors_internal.h"
#include "shipsim/geodesy.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "shipsim/vector3.h"

#define GNSS_SATELLITES 12u
#define GNSS_HDOP 0.8
#define GNSS_DIFFERENTIAL_AGE_S 2.0

/* Velocity of point r over ground, NED. */
static void point_velocity(const double R[9], const double nu[6], const double r[3],
                           double out[3])
{
  double w[3], body[3];
  shipsim_cross3(nu + 3, r, w);
  for (int i = 0; i < 3; i++)
    body[i] = nu[i] + w[i];
  shipsim_mat3_vec(R, body, out);
}

static double gauss(sensor_state *s)
{
  return shipsim_sensor_rng_gaussian(&s->rng);
}

/* Advance the Gauss-Markov bias to time t. */
static void update_bias(sensor_state *s, int64_t t, unsigned channels)
{
  const shipsim_sensor_config *c = s->config;
  if (!s->started) {
    for (unsigned k = 0; k < channels; k++)
      s->bias[k] = c->bias * gauss(s);
    s->bias_time_ns = t;
    return;
  }
  double h = (double)(t - s->bias_time_ns) * 1e-9;
  s->bias_time_ns = t;
  if (!(c->bias > 0.0) || !(c->bias_time_s > 0.0) || h <= 0.0)
    return;
  double a = exp(-h / c->bias_time_s);
  for (unsigned k = 0; k < channels; k++)
    s->bias[k] = a * s->bias[k] + c->bias * sqrt(1.0 - a * a) * gauss(s);
}

static void measure_gnss(sensor_state *s, const shipsim_sensor_truth *t, const double R[9],
                         shipsim_gnss_reading *g, shipsim_sensor_quality *quality)
{
  const shipsim_sensor_config *c = s->config;
  double offset[3], v[3];
  shipsim_mat3_vec(R, c->position, offset);
  point_velocity(R, t->nu, c->position, v);
  update_bias(s, t->time_ns, 2);
  g->north = t->eta[0] + offset[0] + s->bias[0] + c->noise * gauss(s);
  g->east = t->eta[1] + offset[1] + s->bias[1] + c->noise * gauss(s);
  shipsim_geodesy_from_ned(t->origin_latitude, t->origin_longitude, g->north, g->east,
                           &g->latitude, &g->longitude);
  double sog = hypot(v[0], v[1]) + c->rate_noise * gauss(s);
  g->speed_over_ground = sog < 0.0 ? -sog : sog;
  g->course_over_ground = shipsim_wrap_2pi(atan2(v[1], v[0]));
  g->hdop = GNSS_HDOP;
  g->satellites = GNSS_SATELLITES;
  *quality = c->nominal_quality;
  g->age_of_differential = c->nominal_quality == SHIPSIM_QUALITY_DIFFERENTIAL ||
                                   c->nominal_quality == SHIPSIM_QUALITY_RTK
                               ? GNSS_DIFFERENTIAL_AGE_S
                               : 0.0;
}

static void measure_gyro(sensor_state *s, const shipsim_sensor_truth *t,
                         shipsim_gyro_reading *g)
{
  const shipsim_sensor_config *c = s->config;
  const double *eta = t->eta, *nu = t->nu;
  update_bias(s, t->time_ns, 1);
  g->heading = shipsim_wrap_2pi(eta[5] + s->bias[0] + c->noise * gauss(s));
  g->rate_of_turn = (sin(eta[3]) * nu[4] + cos(eta[3]) * nu[5]) / cos(eta[4]) +
                    c->rate_noise * gauss(s);
}

static void measure_mru(sensor_state *s, const shipsim_sensor_truth *t, const double R[9],
                        shipsim_mru_reading *m)
{
  const shipsim_sensor_config *c = s->config;
  const double *r = c->position, *nu = t->nu, *nu_dot = t->nu_dot;
  double offset[3], v[3];
  shipsim_mat3_vec(R, r, offset);
  point_velocity(R, nu, r, v);
  m->roll = t->eta[3] + c->noise * gauss(s);
  m->pitch = t->eta[4] + c->noise * gauss(s);
  m->heave = t->eta[2] + offset[2] - r[2] + c->rate_noise * gauss(s);
  m->roll_rate = nu[3] + c->noise * gauss(s);
  m->pitch_rate = nu[4] + c->noise * gauss(s);
  m->heave_rate = v[2];
  double a1[3], a2[3], a3[3], wr[3], gravity_body[3];
  const double gravity[3] = {0.0, 0.0, SHIPSIM_GRAVITY};
  shipsim_cross3(nu + 3, nu, a1);
  shipsim_cross3(nu_dot + 3, r, a2);
  shipsim_cross3(nu + 3, r, wr);
  shipsim_cross3(nu + 3, wr, a3);
  shipsim_mat3_transposed_vec(R, gravity, gravity_body);
  for (int i = 0; i < 3; i++)
    m->acceleration[i] = nu_dot[i] + a1[i] + a2[i] + a3[i] - gravity_body[i];
}

static void measure_wind(sensor_state *s, const shipsim_sensor_truth *t, const double R[9],
                         shipsim_wind_reading *w)
{
  const shipsim_sensor_config *c = s->config;
  double v[3];
  point_velocity(R, t->nu, c->position, v);
  const double wind_n = -t->wind_speed * cos(t->wind_direction);
  const double wind_e = -t->wind_speed * sin(t->wind_direction);
  const double a_n = wind_n - v[0], a_e = wind_e - v[1];
  double speed = hypot(a_n, a_e) + c->noise * gauss(s);
  if (speed < 0.0)
    speed = 0.0;
  const double psi = t->eta[5];
  const double from_ned = atan2(-a_e, -a_n) + c->rate_noise * gauss(s);
  w->apparent_speed = speed;
  w->apparent_direction = shipsim_wrap_2pi(from_ned - psi);
  /* back to the true wind from the noisy apparent reading and the sensor's motion */
  const double an = -speed * cos(from_ned), ae = -speed * sin(from_ned);
  const double tn = an + v[0], te = ae + v[1];
  w->true_speed = hypot(tn, te);
  w->true_direction = shipsim_wrap_2pi(atan2(-te, -tn));
}

void shipsim__sensor_measure(sensor_state *s, const shipsim_sensor_truth *truth,
                             shipsim_sensor_sample *out)
{
  double R[9];
  shipsim_rotation_zyx(truth->eta[3], truth->eta[4], truth->eta[5], R);
  memset(out, 0, sizeof *out);
  out->kind = s->kind;
  out->index = s->index;
  out->id = s->config->id;
  out->time_ns = truth->time_ns;
  out->quality = SHIPSIM_QUALITY_NORMAL;
  out->fault = SHIPSIM_SENSOR_FAULT_NONE;
  switch (s->kind) {
  case SHIPSIM_SENSOR_GNSS:
    measure_gnss(s, truth, R, &out->value.gnss, &out->quality);
    break;
  case SHIPSIM_SENSOR_GYRO:
    measure_gyro(s, truth, &out->value.gyro);
    break;
  case SHIPSIM_SENSOR_MRU:
    measure_mru(s, truth, R, &out->value.mru);
    break;
  case SHIPSIM_SENSOR_WIND:
  case SHIPSIM_SENSOR_KIND_COUNT:
    measure_wind(s, truth, R, &out->value.wind);
    break;
  }
  s->started = true;
}
