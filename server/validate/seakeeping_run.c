/*
 * seakeeping_run.c — a vessel held on course in a sea, recorded (seakeeping_run.h).
 *
 * Carriage (body frame, per DOF j in surge, sway, yaw): F_j = F0_j + M_jj (w^2 e_j +
 * 2 w e_j'), w = 2 pi / 60 s in surge and 2 pi / 10 s in sway and yaw, with e the error of
 * along-track position, cross-track position and heading against the carriage (north = U t,
 * east = 0, heading 0) and F0 the force that
 * holds the vessel at (u = U, all else 0) in calm water: F0 = -M nu' of the free vessel
 * there (shipsim_vessel_derivative), which includes its calm-water resistance.
 */
#include "seakeeping_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/scalar_math.h"
#include "shipsim/session.h"
#include "shipsim/vector3.h"

#define WARM_UP 60.0
#define SURGE_PERIOD 60.0     /* s, the carriage's spring along the track */
#define COURSE_PERIOD 10.0    /* s, across the track and in heading: stiff, like a tank's
                                 guide, against the hull's own directional instability */

const char *const shipsim_seakeeping_record_names[SHIPSIM_RECORD_COUNT] = {
  "t_s", "wave_probe_m", "wave_at_vessel_m", "heave_m", "roll_rad", "pitch_rad",
  "accel_x_m_s2", "accel_y_m_s2", "accel_z_m_s2", "drift_x_n", "drift_y_n", "yaw_rad",
  "cross_track_m",
};

/* Kinematic acceleration of the body point r (body axes). */
static void point_acceleration(const double nu[6], const double nu_dot[6], const double r[3],
                               double a[3])
{
  double wxv[3], axr[3], wxr[3], wxwxr[3];
  shipsim_cross3(nu + 3, nu, wxv);
  shipsim_cross3(nu_dot + 3, r, axr);
  shipsim_cross3(nu + 3, r, wxr);
  shipsim_cross3(nu + 3, wxr, wxwxr);
  for (int i = 0; i < 3; i++)
    a[i] = nu_dot[i] + wxv[i] + axr[i] + wxwxr[i];
}

/* The calm-water force that holds the vessel at speed u on heading 0. */
static void holding_force(const shipsim_vessel *v, double u, double force[6])
{
  double y[12] = {0}, ydot[12];
  y[6] = u;
  shipsim_environment_sample calm;
  memset(&calm, 0, sizeof calm);
  double mass[36];
  shipsim_vessel_mass_matrix(v, mass);
  if (shipsim_vessel_derivative(v, 0.0, y, &calm, ydot) != 0) {
    memset(force, 0, 6 * sizeof force[0]);
    return;
  }
  for (int i = 0; i < 6; i++) {
    force[i] = 0.0;
    for (int j = 0; j < 6; j++)
      force[i] -= mass[6 * i + j] * ydot[6 + j];
  }
}

static void carriage(const shipsim_vessel *v, const double f0[6], const double mass[36],
                     double speed, double t, double force[6])
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  const double w = 2.0 * SHIPSIM_PI / SURGE_PERIOD, wc = 2.0 * SHIPSIM_PI / COURSE_PERIOD;
  const double c = cos(st.eta[5]), s = sin(st.eta[5]);
  /* Position errors of the carriage point (U t, 0) in body axes; rate errors likewise. */
  const double en = speed * t - st.eta[0], ee = -st.eta[1];
  const double ex = c * en + s * ee, ey = -s * en + c * ee;
  const double ev_x = speed * c - st.nu[0], ev_y = -speed * s - st.nu[1];
  const double epsi = -remainder(st.eta[5], 2.0 * SHIPSIM_PI), er = -st.nu[5];
  memset(force, 0, 6 * sizeof force[0]);
  force[0] = f0[0] + mass[0] * (w * w * ex + 2.0 * w * ev_x);
  force[1] = f0[1] + mass[7] * (wc * wc * ey + 2.0 * wc * ev_y);
  force[5] = f0[5] + mass[35] * (wc * wc * epsi + 2.0 * wc * er);
}

int shipsim_seakeeping_run(const shipsim_seakeeping_case *c, shipsim_seakeeping_records *out,
                           char *error, size_t error_size)
{
  memset(out, 0, sizeof *out);
  shipsim_scenario scenario;
  shipsim_scenario_vessel vessel;
  memset(&scenario, 0, sizeof scenario);
  memset(&vessel, 0, sizeof vessel);
  vessel.id = "vessel";
  vessel.vessel = c->vessel->name;
  vessel.config = (shipsim_vessel_config *)c->vessel;
  vessel.initial.speed = c->speed;
  scenario.name = "seakeeping";
  scenario.seed = c->seed;
  scenario.own_vessel = "vessel";
  scenario.rates.tick_hz = c->tick_hz > 0.0 ? c->tick_hz : 50.0;
  scenario.rates.status_hz = 1.0;
  scenario.vessels = &vessel;
  scenario.vessel_count = 1;
  scenario.environment.sea_count = 1;
  scenario.environment.sea[0] = c->sea;
  scenario.environment.sea[0].direction_deg = fmod(c->wave_dir_deg + 360.0, 360.0);
  out->sea_direction_deg = scenario.environment.sea[0].direction_deg;

  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  if (shipsim_scenario_check(&scenario, &diag) != SHIPSIM_OK) {
    snprintf(error, error_size, "%s: %s", diag.field, diag.message);
    return 2;
  }
  shipsim_session *session = shipsim_session_create(&scenario, &diag);
  if (session == NULL) {
    snprintf(error, error_size, "%s: %s", diag.field, diag.message);
    return 2;
  }
  shipsim_vessel *v = (shipsim_vessel *)shipsim_session_vessel(session, 0);
  double mass[36], f0[6], force[6];
  shipsim_vessel_mass_matrix(v, mass);
  holding_force(v, c->speed, f0);

  const double tick = (double)shipsim_session_tick_ns(session) * 1e-9;
  const double record_dt = c->record_dt > 0.0 ? c->record_dt : 0.1;
  const long per_record = lround(record_dt / tick) > 0 ? lround(record_dt / tick) : 1;
  const long warm_up = lround(WARM_UP / tick);
  const long ticks = warm_up + lround(c->duration / tick);
  out->dt = (double)per_record * tick;
  const size_t capacity = (size_t)((ticks - warm_up) / per_record + 1);
  for (int k = 0; k < SHIPSIM_RECORD_COUNT; k++) {
    out->series[k] = calloc(capacity, sizeof(double));
    if (out->series[k] == NULL) {
      snprintf(error, error_size, "out of memory for %zu samples", capacity);
      shipsim_session_destroy(&session);
      shipsim_seakeeping_records_free(out);
      return 1;
    }
  }
  const shipsim_environment *environment = shipsim_session_environment(session);
  shipsim_event event;
  int result = 0;
  for (long i = 0; i < ticks; i++) {
    const double t = (double)i * tick;
    carriage(v, f0, mass, c->speed, t, force);
    shipsim_vessel_set_external_force(v, force);
    if (shipsim_session_step(session) != SHIPSIM_OK) {
      snprintf(error, error_size, "the integrator failed at %.2f s", t);
      result = 1;
      break;
    }
    while (shipsim_session_pop_event(session, &event)) {
    }
    if (i + 1 < warm_up || (i + 1 - warm_up) % per_record != 0 || out->count >= capacity)
      continue;
    shipsim_vessel_motion m;
    shipsim_session_vessel_motion(session, 0, &m);
    if (out->count == 0) {
      out->probe[0] = m.low_frequency.eta[0];
      out->probe[1] = m.low_frequency.eta[1];
    }
    const double now = (double)shipsim_session_time_ns(session) * 1e-9;
    double a[3];
    point_acceleration(m.nu, m.nu_dot, c->point, a);
    const double values[SHIPSIM_RECORD_COUNT] = {
      now,
      shipsim_environment_wave_elevation(environment, out->probe[0], out->probe[1], now),
      m.wave.elevation, m.eta[2], m.eta[3], m.eta[4], a[0], a[1], a[2],
      m.loads.drift[0], m.loads.drift[1], remainder(m.eta[5], 2.0 * SHIPSIM_PI),
      m.low_frequency.eta[1],
    };
    for (int k = 0; k < SHIPSIM_RECORD_COUNT; k++)
      out->series[k][out->count] = values[k];
    out->count++;
  }
  shipsim_session_destroy(&session);
  if (result != 0)
    shipsim_seakeeping_records_free(out);
  return result;
}

void shipsim_seakeeping_records_free(shipsim_seakeeping_records *r)
{
  for (int k = 0; k < SHIPSIM_RECORD_COUNT; k++) {
    free(r->series[k]);
    r->series[k] = NULL;
  }
  r->count = 0;
}
