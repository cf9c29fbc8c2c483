/*
 * dp_sim.c — the DP console in a closed loop with the core physics (dp_sim.h).
 *
 * Per tick, as the session does it (server/core/session.c), for one vessel:
 *   the environment sampled at t (wind mean + NORSOK gust, current, the sea);
 *   the seakeeping pass (shipsim_seakeeping_update): the wave-frequency motion superposed
 *   on the integrated low-frequency state, and the loads on it — Blendermann wind loads
 *   (the vessel file's `wind:` block), mean and slowly varying wave drift — set on the
 *   vessel for the tick;
 *   the sensors measure the total motion and the wind of this instant;
 *   every control period the console steps on the thrusters' feedback and its orders are
 *   set; the vessel integrates the tick.
 * Only the transport differs from the station over DDS.
 */
#include "dp_sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "shipsim/environment.h"
#include "shipsim/scalar_math.h"
#include "shipsim/seakeeping.h"
#include "shipsim/sensor_random.h"
#include "shipsim/sensors.h"

#define TICK_NS 20000000LL
#define CONTROL_TICKS 5
#define SEA_COMPONENTS 100

struct shipsim_dp_sim {
  shipsim_dp_sim_options options;
  shipsim_vessel *vessel;
  shipsim_environment *environment;
  shipsim_seakeeping *seakeeping;
  shipsim_vessel_motion motion;
  shipsim_sensor_suite *sensors;
  shipsim_dp_console console;
  shipsim_dp_orders orders;
  int64_t time_ns;
  uint64_t tick;
  bool engaged;
};

shipsim_dp_sim *shipsim_dp_sim_create(const shipsim_dp_sim_options *o, char *error,
                                      unsigned error_size)
{
  shipsim_dp_sim *s = calloc(1, sizeof *s);
  if (s == NULL) {
    snprintf(error, error_size, "out of memory");
    return NULL;
  }
  s->options = *o;
  shipsim_diagnostic diag;
  shipsim_diagnostic_clear(&diag);
  shipsim_environment_config env = {
      .wind_speed = o->weather.wind_speed,
      .wind_direction_deg = o->weather.direction / SHIPSIM_DEG,
      .gust_spectrum = o->weather.gusts && o->weather.wind_speed > 0.0 ? SHIPSIM_GUST_NORSOK
                                                                       : SHIPSIM_GUST_NONE,
      .current_speed = o->weather.current_speed,
      .current_direction_deg = fmod(o->weather.direction / SHIPSIM_DEG + 180.0, 360.0)};
  if (o->weather.hs > 0.0) {
    env.sea[0] = (shipsim_sea_system_config){
        .spectrum = SHIPSIM_SPECTRUM_JONSWAP, .hs = o->weather.hs,
        .tp = o->weather.tp > 0.0 ? o->weather.tp : 8.0, .gamma = 3.3,
        .direction_deg = o->weather.direction / SHIPSIM_DEG, .components = SEA_COMPONENTS};
    env.sea_count = 1;
  }
  s->environment = shipsim_environment_create(&env, o->seed, &diag);
  if (s->environment == NULL)
    goto fail;
  s->vessel = shipsim_vessel_create(o->vessel, NULL, &diag);
  if (s->vessel == NULL)
    goto fail;
  const double eta[6] = {0, 0, 0, 0, 0, shipsim_wrap_2pi(o->heading)};
  const double nu[6] = {0};
  shipsim_vessel_set_state(s->vessel, 0.0, eta, nu, NULL);
  shipsim_vessel_set_environment(s->vessel, s->environment);
  double mass[36];
  shipsim_vessel_mass_matrix(s->vessel, mass);
  s->seakeeping = shipsim_seakeeping_create(o->vessel, mass, &diag);
  if (s->seakeeping == NULL)
    goto fail;
  s->sensors = shipsim_sensor_suite_create(o->vessel->sensors, o->vessel, o->seed, 0);
  if (s->sensors == NULL) {
    snprintf(diag.message, sizeof diag.message, "out of memory");
    goto fail;
  }
  shipsim_dp_model model;
  if (shipsim_dp_model_from_vessel(o->vessel, &model) != SHIPSIM_OK) {
    snprintf(diag.message, sizeof diag.message, "vessel '%s' has no thrusters", o->vessel->name);
    goto fail;
  }
  shipsim_dp_controller_gains gains;
  if (o->gains != NULL)
    gains = *o->gains;
  else
    shipsim_dp_controller_gains_default(&gains);
  if (!o->wind_feedforward)
    gains.wind_feedforward = 0.0;
  shipsim_dp_console_init(&s->console, &model, NULL, &gains, o->reference, NULL);
  return s;

fail:
  snprintf(error, error_size, "%s%s%s", diag.field, diag.field[0] != '\0' ? ": " : "",
           diag.message);
  shipsim_dp_sim_destroy(&s);
  return NULL;
}

void shipsim_dp_sim_destroy(shipsim_dp_sim **sim)
{
  if (sim == NULL || *sim == NULL)
    return;
  shipsim_dp_sim *s = *sim;
  shipsim_vessel_destroy(&s->vessel);
  shipsim_seakeeping_destroy(&s->seakeeping);
  shipsim_environment_destroy(&s->environment);
  shipsim_sensor_suite_destroy(&s->sensors);
  free(s);
  *sim = NULL;
}

static void feed_sensors(shipsim_dp_sim *s, const shipsim_environment_sample *env)
{
  const shipsim_vessel_motion *m = &s->motion;
  shipsim_sensor_truth truth = {
      .time_ns = s->time_ns, .eta = m->eta, .nu = m->nu, .nu_dot = m->nu_dot,
      .wind_speed = env->wind_speed, .wind_direction = env->wind_direction,
      .origin_latitude = 60.0 * SHIPSIM_DEG, .origin_longitude = 5.0 * SHIPSIM_DEG};
  shipsim_sensor_suite_step(s->sensors, &truth);
  shipsim_sensor_sample sample;
  while (shipsim_sensor_suite_take(s->sensors, &sample))
    shipsim_dp_console_sample(&s->console, &sample);
}

static void control(shipsim_dp_sim *s, const shipsim_vessel_state *st)
{
  const double t = (double)s->time_ns * 1e-9;
  double rpm[SHIPSIM_DP_MAX_THRUSTERS], az[SHIPSIM_DP_MAX_THRUSTERS];
  bool failed[SHIPSIM_DP_MAX_THRUSTERS];
  const unsigned n = st->actuators.propulsor_count;
  for (unsigned j = 0; j < n && j < SHIPSIM_DP_MAX_THRUSTERS; j++) {
    rpm[j] = st->actuators.propulsors[j].rpm;
    az[j] = st->actuators.propulsors[j].azimuth;
    failed[j] = st->actuators.propulsors[j].failed;
  }
  shipsim_dp_console_feedback(&s->console, n, rpm, az, failed);
  shipsim_dp_console_step(&s->console, t, (double)(CONTROL_TICKS * TICK_NS) * 1e-9, &s->orders);
  if (!s->engaged && !s->options.manual && s->console.observer.initialised) {
    char why[128];
    shipsim_dp_console_set_mode(&s->console, SHIPSIM_DP_AUTO_POSITION, why, sizeof why);
    s->console.reference.target[0] = s->console.reference.position[0] = 0.0;
    s->console.reference.target[1] = s->console.reference.position[1] = 0.0;
    s->console.reference.target[2] = s->console.reference.position[2] =
        remainder(s->options.heading, 2.0 * SHIPSIM_PI);
    s->engaged = true;
  }
  if (!s->orders.command)
    return;
  for (unsigned j = 0; j < s->orders.count; j++) {
    const shipsim_propulsor_config *p = &s->options.vessel->propulsors[j];
    double azimuth = s->orders.azimuth[j];
    if (p->kind != SHIPSIM_PROPULSOR_AZIMUTH && p->kind != SHIPSIM_PROPULSOR_POD)
      azimuth = 0.0;
    shipsim_vessel_set_propulsor_order(s->vessel, j, s->orders.rpm[j], 0.0, azimuth);
  }
}

int shipsim_dp_sim_tick(shipsim_dp_sim *s)
{
  const double dt = (double)TICK_NS * 1e-9;
  const double t = (double)s->time_ns * 1e-9;
  shipsim_environment_settle(s->environment, t);
  shipsim_environment_sample env;
  shipsim_environment_sample_at(s->environment, t, &env);
  shipsim_vessel_motion *m = &s->motion;
  shipsim_vessel_get_state(s->vessel, &m->low_frequency);
  if (shipsim_seakeeping_update(s->seakeeping, s->environment, &env, t, &m->low_frequency,
                                &m->wave, &m->loads) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;
  shipsim_seakeeping_total(&m->low_frequency, &m->wave, m->eta, m->nu, m->nu_dot);
  shipsim_vessel_set_environment_force(s->vessel, m->loads.total);
  feed_sensors(s, &env);
  if (s->tick % CONTROL_TICKS == 0)
    control(s, &m->low_frequency);
  int rc = shipsim_vessel_step_sampled(s->vessel, dt, &env);
  if (rc != SHIPSIM_OK)
    return rc;
  s->time_ns += TICK_NS;
  s->tick++;
  return SHIPSIM_OK;
}

int shipsim_dp_sim_run_until(shipsim_dp_sim *s, double t)
{
  while ((double)s->time_ns * 1e-9 < t - 1e-9) {
    int rc = shipsim_dp_sim_tick(s);
    if (rc != SHIPSIM_OK)
      return rc;
  }
  return SHIPSIM_OK;
}

double shipsim_dp_sim_time(const shipsim_dp_sim *s)
{
  return (double)s->time_ns * 1e-9;
}

void shipsim_dp_sim_state(const shipsim_dp_sim *s, shipsim_vessel_state *out)
{
  shipsim_vessel_get_state(s->vessel, out);
}

void shipsim_dp_sim_total_pose(const shipsim_dp_sim *s, double eta[6])
{
  memcpy(eta, s->motion.eta, sizeof s->motion.eta);
}

shipsim_dp_console *shipsim_dp_sim_console(shipsim_dp_sim *s)
{
  return &s->console;
}

const shipsim_dp_orders *shipsim_dp_sim_orders(const shipsim_dp_sim *s)
{
  return &s->orders;
}

void shipsim_dp_sim_fail_thruster(shipsim_dp_sim *s, unsigned i)
{
  shipsim_vessel_state st;
  shipsim_vessel_get_state(s->vessel, &st);
  if (i >= st.actuators.propulsor_count)
    return;
  st.actuators.propulsors[i].failed = true;
  st.actuators.propulsors[i].rpm = 0.0;
  st.actuators.propulsors[i].rpm_order = 0.0;
  shipsim_vessel_set_state(s->vessel, st.time, NULL, NULL, &st.actuators);
}

int shipsim_dp_sim_sensor_fault(shipsim_dp_sim *s, shipsim_sensor_kind kind, unsigned index,
                                shipsim_sensor_fault fault, double value)
{
  return shipsim_sensor_suite_set_fault(s->sensors, kind, index, fault, value, s->time_ns);
}

static bool exists(const char *path)
{
  return access(path, R_OK) == 0;
}

int shipsim_dp_find_vessel(const char *name, char *path, unsigned size)
{
  const size_t length = strlen(name);
  if (strchr(name, '/') != NULL || (length > 5 && strcmp(name + length - 5, ".yaml") == 0)) {
    snprintf(path, size, "%s", name);
    return exists(path) ? SHIPSIM_OK : SHIPSIM_E_NOT_FOUND;
  }
  const char *vessel_dir = getenv("SHIPSIM_VESSEL_DIR");
  const char *config_dir = getenv("SHIPSIM_CONFIG_DIR");
  char dirs[4][1024];
  unsigned n = 0;
  if (vessel_dir != NULL)
    snprintf(dirs[n++], sizeof dirs[0], "%s", vessel_dir);
  if (config_dir != NULL)
    snprintf(dirs[n++], sizeof dirs[0], "%s/vessels", config_dir);
  snprintf(dirs[n++], sizeof dirs[0], "config/vessels");
  snprintf(dirs[n++], sizeof dirs[0], "%s/config/vessels", SHIPSIM_SOURCE_DIR);
  for (unsigned i = 0; i < n; i++) {
    snprintf(path, size, "%s/%s.yaml", dirs[i], name);
    if (exists(path))
      return SHIPSIM_OK;
  }
  return SHIPSIM_E_NOT_FOUND;
}
