/*
 * validate_run.c — run one vessel on the core for a manoeuvre (validate.h).
 *
 * The vessel is a core shipsim_vessel integrated tick by tick in calm water, with no
 * session and no DDS. Orders go straight to the vessel: the actuators then move with
 * their own dynamics (steering gear rate, shaft rate), as in the server.
 *
 * Main propulsors are the shafts, azimuths and pods (tunnel thrusters stay stopped).
 * The helm acts on every rudder; a vessel without rudders steers with its azimuthing
 * main propulsors: a unit aft of midship turns its thrust to port for starboard helm
 * (azimuth = -helm), a unit forward of midship to starboard (azimuth = +helm).
 *
 * Approach: the orders that hold the approach speed U are found by bisection on the
 * throttle x in [0, 1] — every main propulsor at x of its max_rpm (fixed pitch), or at
 * x of its max_pitch_ratio at its full-ahead rpm (controllable pitch) — on the
 * surge acceleration du/dt of the core's right-hand side (shipsim_vessel_derivative) at
 * straight running, first with the hull at rest, then again once heave and pitch have
 * settled (the thrust trims the hull, and through the coupled mass matrix that changes
 * du/dt slightly); the ship then runs straight for 10 L/U (at least 60 s) before the
 * execute. du/dt at the execute is reported with the result.
 */
#include "validate.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "shipsim/config.h"
#include "shipsim/scalar_math.h"

#ifndef SHIPSIM_SOURCE_CONFIG_DIR
#define SHIPSIM_SOURCE_CONFIG_DIR "config"
#endif

#define BISECTION_STEPS 60
#define MAX_SEARCH_SPEED 30.0        /* m/s */
#define APPROACH_LENGTHS 10.0
#define APPROACH_MIN_S 60.0
#define SETTLE_LENGTHS 2.0

struct validate_ship {
  shipsim_vessel_config *config;
  shipsim_vessel *vessel;
  double tick;
  bool main[SHIPSIM_MAX_PROPULSORS];
  bool steer_by_azimuth;
  double rpm[SHIPSIM_MAX_PROPULSORS], pitch[SHIPSIM_MAX_PROPULSORS], helm;
  double time;
  double north0, east0, heading0;
  double heading, last_yaw;
};

void validate_options_init(validate_options *o)
{
  memset(o, 0, sizeof *o);
  o->vessel = "s175";
  o->speed_kn = NAN;
  o->rudder_deg = NAN;
  o->heading_deg = NAN;
  o->rudder_rate_dps = NAN;
  o->side = 1;
  o->tick = NAN;
}

double validate_approach_speed(const validate_options *o)
{
  return isfinite(o->speed_kn) ? o->speed_kn * 1852.0 / 3600.0 : (double)NAN;
}

void validate_result_init(validate_result *r)
{
  memset(r, 0, sizeof *r);
  double *nan_members[] = {
      &r->speed, &r->rpm, &r->pitch_ratio, &r->power, &r->approach_acceleration, &r->rudder_deg,
      &r->heading_deg, &r->advance_L, &r->transfer_L, &r->tactical_diameter_L,
      &r->steady_diameter_L, &r->t90_s, &r->t180_s, &r->steady_speed_ratio,
      &r->initial_turning_L, &r->initial_turning_s, &r->overshoot1_deg, &r->overshoot2_deg,
      &r->overshoot3_deg, &r->track_reach_L, &r->head_reach_L, &r->lateral_deviation_L,
      &r->stop_time_s, &r->spiral_loop_width_deg};
  for (size_t i = 0; i < sizeof nan_members / sizeof nan_members[0]; i++)
    *nan_members[i] = NAN;
  r->side = 1;
  r->imo_pass = -1;
}

void validate_result_free(validate_result *r)
{
  free(r->series.samples);
  r->series.samples = NULL;
  r->series.count = r->series.capacity = 0;
}

void validate_fail(validate_error *error, int status, const char *format, ...)
{
  if (error == NULL)
    return;
  va_list args;
  va_start(args, format);
  vsnprintf(error->message, sizeof error->message, format, args);
  va_end(args);
  error->status = status;
}

/* ---- finding and opening the vessel --------------------------------------------------- */

static bool is_file(const char *path)
{
  struct stat info;
  return stat(path, &info) == 0 && S_ISREG(info.st_mode);
}

static bool find_vessel(const char *name, char *path, size_t size)
{
  if (is_file(name)) {
    snprintf(path, size, "%s", name);
    return true;
  }
  const char *config_dir = getenv("SHIPSIM_CONFIG_DIR");
  const char *vessel_dir = getenv("SHIPSIM_VESSEL_DIR");
  const char *dirs[4][2] = {{vessel_dir, ""},
                            {config_dir, "/vessels"},
                            {"./config", "/vessels"},
                            {SHIPSIM_SOURCE_CONFIG_DIR, "/vessels"}};
  for (size_t i = 0; i < 4; i++) {
    if (dirs[i][0] == NULL || dirs[i][0][0] == '\0')
      continue;
    int n = snprintf(path, size, "%s%s/%s.yaml", dirs[i][0], dirs[i][1], name);
    if (n > 0 && (size_t)n < size && is_file(path))
      return true;
  }
  return false;
}

static bool is_main(const shipsim_propulsor_config *p)
{
  return p->kind != SHIPSIM_PROPULSOR_TUNNEL;
}

validate_ship *validate_ship_open(const validate_options *options, validate_error *error)
{
  char path[4096];
  if (options->vessel == NULL || !find_vessel(options->vessel, path, sizeof path)) {
    validate_fail(error, 2, "vessel '%s' not found (a name under config/vessels or a path "
                  "to a .yaml file)", options->vessel != NULL ? options->vessel : "");
    return NULL;
  }
  if (isfinite(options->tick) && !(options->tick > 0.0 && options->tick <= 5.0)) {
    validate_fail(error, 2, "--tick must be in (0, 5] s, got %g", options->tick);
    return NULL;
  }
  validate_ship *s = calloc(1, sizeof *s);
  if (s == NULL) {
    validate_fail(error, 1, "out of memory");
    return NULL;
  }
  shipsim_diagnostic diag;
  if (shipsim_config_load_vessel(path, &s->config, &diag) != SHIPSIM_OK) {
    char text[1024];
    shipsim_diagnostic_format(&diag, text, sizeof text);
    validate_fail(error, 2, "%s", text);
    free(s);
    return NULL;
  }
  const shipsim_vessel_config *c = s->config;
  for (unsigned k = 0; k < c->propulsor_count; k++)
    s->main[k] = is_main(&c->propulsors[k]);
  s->steer_by_azimuth = c->rudder_count == 0;
  if (isfinite(options->rudder_rate_dps)) {
    if (!(options->rudder_rate_dps > 0.0)) {
      validate_fail(error, 2, "--rudder-rate-dps must be > 0, got %g", options->rudder_rate_dps);
      validate_ship_close(&s);
      return NULL;
    }
    for (unsigned k = 0; k < c->rudder_count; k++)
      s->config->rudders[k].max_rate_deg_s = options->rudder_rate_dps;
    for (unsigned k = 0; s->steer_by_azimuth && k < c->propulsor_count; k++)
      if (c->propulsors[k].kind == SHIPSIM_PROPULSOR_AZIMUTH ||
          c->propulsors[k].kind == SHIPSIM_PROPULSOR_POD)
        s->config->propulsors[k].max_azimuth_rate_deg_s = options->rudder_rate_dps;
  }
  shipsim_integrator_options integrator = {.relative_tolerance = options->tolerance};
  s->vessel = shipsim_vessel_create(s->config, &integrator, &diag);
  if (s->vessel == NULL) {
    validate_fail(error, 2, "%s: %s", path, diag.message);
    validate_ship_close(&s);
    return NULL;
  }
  s->tick = options->tick;
  return s;
}

void validate_ship_close(validate_ship **ship)
{
  if (ship == NULL || *ship == NULL)
    return;
  shipsim_vessel_destroy(&(*ship)->vessel);
  shipsim_config_free_vessel(&(*ship)->config);
  free(*ship);
  *ship = NULL;
}

const shipsim_vessel_config *validate_ship_config(const validate_ship *ship)
{
  return ship->config;
}

const shipsim_vessel *validate_ship_vessel(const validate_ship *ship)
{
  return ship->vessel;
}

/* ---- orders --------------------------------------------------------------------------- */

static double steering_azimuth(const shipsim_propulsor_config *p, double helm)
{
  return p->position[0] < 0.0 ? -helm : helm;
}

static bool steers(const validate_ship *s, unsigned k)
{
  const shipsim_propulsor_kind kind = s->config->propulsors[k].kind;
  return s->steer_by_azimuth && s->main[k] &&
         (kind == SHIPSIM_PROPULSOR_AZIMUTH || kind == SHIPSIM_PROPULSOR_POD);
}

static void send_engine_orders(validate_ship *s)
{
  for (unsigned k = 0; k < s->config->propulsor_count; k++) {
    if (!s->main[k])
      continue;
    const double azimuth = steers(s, k) ? steering_azimuth(&s->config->propulsors[k], s->helm)
                                        : 0.0;
    shipsim_vessel_set_propulsor_order(s->vessel, k, s->rpm[k], s->pitch[k], azimuth);
  }
}

void validate_ship_helm(validate_ship *s, double angle)
{
  s->helm = angle;
  for (unsigned k = 0; k < s->config->rudder_count; k++)
    shipsim_vessel_set_rudder_order(s->vessel, k, angle);
  if (s->steer_by_azimuth)
    send_engine_orders(s);
}

/* The main propulsor whose telegraph names the steps: the first with one. */
static const shipsim_propulsor_config *telegraph_owner(const validate_ship *s, unsigned *index)
{
  for (unsigned k = 0; k < s->config->propulsor_count; k++)
    if (s->main[k] && s->config->propulsors[k].telegraph_count > 0) {
      *index = k;
      return &s->config->propulsors[k];
    }
  return NULL;
}

bool validate_ship_telegraph(validate_ship *s, int step)
{
  double rpm[SHIPSIM_MAX_PROPULSORS], pitch[SHIPSIM_MAX_PROPULSORS];
  for (unsigned k = 0; k < s->config->propulsor_count; k++) {
    if (!s->main[k])
      continue;
    if (shipsim_telegraph_lookup(s->config, k, step, &rpm[k], &pitch[k]) != SHIPSIM_OK)
      return false;
  }
  for (unsigned k = 0; k < s->config->propulsor_count; k++)
    if (s->main[k]) {
      s->rpm[k] = rpm[k];
      s->pitch[k] = pitch[k];
    }
  send_engine_orders(s);
  return true;
}

int validate_ship_full_astern_step(const validate_ship *s)
{
  unsigned index = 0;
  const shipsim_propulsor_config *p = telegraph_owner(s, &index);
  int step = 0;
  for (unsigned i = 0; p != NULL && i < p->telegraph_count; i++)
    if (p->telegraph[i].step < step)
      step = p->telegraph[i].step;
  return step;
}

/* Propulsor k's "full ahead" step: the one of that name, else its highest. */
static const shipsim_telegraph_step_config *full_ahead_step(const shipsim_propulsor_config *p)
{
  const shipsim_telegraph_step_config *best = NULL;
  for (unsigned i = 0; i < p->telegraph_count; i++) {
    const shipsim_telegraph_step_config *t = &p->telegraph[i];
    if (strcmp(t->name, "full ahead") == 0)
      return t;
    if (best == NULL || t->step > best->step)
      best = t;
  }
  return best != NULL && best->step > 0 ? best : NULL;
}

/* Orders of the main propulsors at throttle x (see the top of the file). */
static void throttle_orders(const validate_ship *s, double x, double rpm[], double pitch[])
{
  for (unsigned k = 0; k < s->config->propulsor_count; k++) {
    const shipsim_propulsor_config *p = &s->config->propulsors[k];
    rpm[k] = pitch[k] = 0.0;
    if (!s->main[k])
      continue;
    if (p->controllable_pitch) {
      const shipsim_telegraph_step_config *full = full_ahead_step(p);
      rpm[k] = full != NULL ? full->rpm : p->max_rpm;
      pitch[k] = x * p->max_pitch_ratio;
    } else {
      rpm[k] = x * p->max_rpm;
    }
  }
}

/* Orders of the main propulsors at their full-ahead steps; false if one has none. */
static bool full_ahead(const validate_ship *s, double rpm[], double pitch[])
{
  for (unsigned k = 0; k < s->config->propulsor_count; k++) {
    rpm[k] = pitch[k] = 0.0;
    if (!s->main[k])
      continue;
    const shipsim_propulsor_config *p = &s->config->propulsors[k];
    const shipsim_telegraph_step_config *full = full_ahead_step(p);
    if (full == NULL)
      return false;
    rpm[k] = full->rpm;
    pitch[k] = p->controllable_pitch ? full->pitch_ratio : 0.0;
  }
  return true;
}

/* ---- equilibrium ---------------------------------------------------------------------- */

/* The actuators at rest in the given orders (actuals = orders). */
static void steady_actuators(const validate_ship *s, const double rpm[], const double pitch[],
                             shipsim_actuator_state *a)
{
  shipsim_actuators_init(s->config, a);
  for (unsigned k = 0; k < s->config->propulsor_count; k++) {
    if (!s->main[k])
      continue;
    a->propulsors[k].rpm = a->propulsors[k].rpm_order = rpm[k];
    a->propulsors[k].pitch_ratio = a->propulsors[k].pitch_ratio_order = pitch[k];
  }
}

/* du/dt of the core at pose eta and velocity nu with the engines held at the orders. */
static double surge_acceleration(validate_ship *s, const double eta[6], const double nu[6],
                                 const double rpm[], const double pitch[])
{
  shipsim_actuator_state a;
  steady_actuators(s, rpm, pitch, &a);
  shipsim_vessel_set_state(s->vessel, 0.0, eta, nu, &a);
  double y[12], ydot[12];
  memcpy(y, eta, 6 * sizeof y[0]);
  memcpy(y + 6, nu, 6 * sizeof y[0]);
  const shipsim_environment_sample calm = {0};
  if (shipsim_vessel_derivative(s->vessel, 0.0, y, &calm, ydot) != 0)
    return NAN;
  return ydot[6];
}

static double throttle_acceleration(validate_ship *s, const double eta[6], const double nu[6],
                                    double x)
{
  double rpm[SHIPSIM_MAX_PROPULSORS], pitch[SHIPSIM_MAX_PROPULSORS];
  throttle_orders(s, x, rpm, pitch);
  return surge_acceleration(s, eta, nu, rpm, pitch);
}

/* Orders that give du/dt = 0 at `speed` in the state eta/nu (nu[0] replaced). */
static int solve_orders(validate_ship *s, const double eta[6], const double nu_in[6],
                        double speed, double rpm[], double pitch[], validate_error *error)
{
  double nu[6];
  memcpy(nu, nu_in, sizeof nu);
  nu[0] = speed;
  const double at_full = throttle_acceleration(s, eta, nu, 1.0);
  if (!(at_full > 0.0)) {
    validate_fail(error, 1, "the vessel cannot hold %.2f kn: at full rpm and pitch the surge "
                  "acceleration is still %.3g m/s^2", speed * 3600.0 / 1852.0, at_full);
    return -1;
  }
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < BISECTION_STEPS; i++) {
    const double mid = 0.5 * (lo + hi);
    if (throttle_acceleration(s, eta, nu, mid) > 0.0)
      hi = mid;
    else
      lo = mid;
  }
  throttle_orders(s, 0.5 * (lo + hi), rpm, pitch);
  return 0;
}

/* The speed at which the given orders give du/dt = 0. */
static int solve_speed(validate_ship *s, const double rpm[], const double pitch[],
                       double *speed, validate_error *error)
{
  const double eta[6] = {0};
  double lo = 0.01, hi = MAX_SEARCH_SPEED;
  double nu[6] = {lo, 0, 0, 0, 0, 0};
  if (!(surge_acceleration(s, eta, nu, rpm, pitch) > 0.0)) {
    validate_fail(error, 1, "at full ahead the vessel does not move ahead");
    return -1;
  }
  for (int i = 0; i < BISECTION_STEPS; i++) {
    nu[0] = 0.5 * (lo + hi);
    if (surge_acceleration(s, eta, nu, rpm, pitch) > 0.0)
      lo = nu[0];
    else
      hi = nu[0];
  }
  *speed = 0.5 * (lo + hi);
  return 0;
}

static void current_state(const validate_ship *s, shipsim_vessel_state *state)
{
  shipsim_vessel_get_state(s->vessel, state);
}

static int run_straight(validate_ship *s, double seconds, validate_error *error)
{
  const long ticks = lround(ceil(seconds / s->tick));
  for (long i = 0; i < ticks; i++)
    if (shipsim_vessel_step(s->vessel, s->tick, NULL) != SHIPSIM_OK) {
      validate_fail(error, 1, "the integrator failed during the approach");
      return -1;
    }
  return 0;
}

static void push(validate_result *result, const validate_sample *sample)
{
  validate_series *series = &result->series;
  if (series->count == series->capacity) {
    size_t grown = series->capacity == 0 ? 4096 : 2 * series->capacity;
    validate_sample *bigger = realloc(series->samples, grown * sizeof *bigger);
    if (bigger == NULL)
      return; /* keep what we have; the caller's indices stay valid */
    series->samples = bigger;
    series->capacity = grown;
  }
  series->samples[series->count++] = *sample;
}

/* Append the current state to the series; returns what was recorded. */
static validate_sample record(validate_ship *s, validate_result *result)
{
  shipsim_vessel_state st;
  current_state(s, &st);
  double d = st.eta[5] - s->last_yaw;
  d -= 2.0 * SHIPSIM_PI * floor((d + SHIPSIM_PI) / (2.0 * SHIPSIM_PI));
  s->heading += d;
  s->last_yaw = st.eta[5];
  validate_sample sample = {.time = s->time, .north = st.eta[0], .east = st.eta[1],
                            .heading = s->heading, .u = st.nu[0], .v = st.nu[1],
                            .r = st.nu[5], .roll = st.eta[3]};
  if (s->config->rudder_count > 0) {
    sample.helm = st.actuators.rudders[0].angle;
  } else {
    for (unsigned k = 0; k < s->config->propulsor_count; k++)
      if (steers(s, k)) {
        sample.helm = steering_azimuth(&s->config->propulsors[k],
                                       st.actuators.propulsors[k].azimuth);
        break;
      }
  }
  bool first = true;
  for (unsigned k = 0; k < s->config->propulsor_count; k++) {
    if (!s->main[k])
      continue;
    if (first)
      sample.rpm = st.actuators.propulsors[k].rpm;
    first = false;
    sample.thrust += st.actuators.propulsors[k].thrust;
    sample.power += st.actuators.propulsors[k].power;
  }
  push(result, &sample);
  return sample;
}

/* The first main propulsor's orders, for the report. */
static void report_orders(const validate_ship *s, const double rpm[], const double pitch[],
                          validate_result *result)
{
  for (unsigned k = 0; k < s->config->propulsor_count; k++)
    if (s->main[k]) {
      result->rpm = rpm[k];
      result->pitch_ratio = pitch[k];
      return;
    }
}

static void hold(validate_ship *s, const double rpm[], const double pitch[])
{
  memcpy(s->rpm, rpm, sizeof s->rpm);
  memcpy(s->pitch, pitch, sizeof s->pitch);
  s->helm = 0.0;
}

int validate_ship_approach(validate_ship *s, double speed, validate_result *result,
                           validate_error *error)
{
  const shipsim_vessel_config *c = s->config;
  const double length = c->particulars.length;
  double rpm[SHIPSIM_MAX_PROPULSORS], pitch[SHIPSIM_MAX_PROPULSORS];
  bool any_main = false;
  for (unsigned k = 0; k < c->propulsor_count; k++)
    any_main = any_main || s->main[k];
  if (!any_main) {
    validate_fail(error, 2, "vessel '%s' has no main propulsor (shaft, azimuth or pod)",
                  c->name);
    return -1;
  }
  snprintf(result->vessel, sizeof result->vessel, "%s", c->name);
  snprintf(result->model, sizeof result->model, "%s", c->model);
  result->length = length;
  const bool at_full_ahead = !isfinite(speed);
  if (at_full_ahead) {
    if (!full_ahead(s, rpm, pitch)) {
      validate_fail(error, 2, "vessel '%s' has no full-ahead telegraph step on every main "
                    "propulsor: give --speed-kn", c->name);
      return -1;
    }
    if (solve_speed(s, rpm, pitch, &speed, error) != 0)
      return -1;
  }
  if (!(speed > 0.0 && speed < MAX_SEARCH_SPEED)) {
    validate_fail(error, 2, "approach speed must be in (0, %g) m/s, got %g", MAX_SEARCH_SPEED,
                  speed);
    return -1;
  }
  if (!isfinite(s->tick))
    s->tick = VALIDATE_TICK_LENGTHS * length / speed;
  result->tick = s->tick;
  const double eta0[6] = {0}, nu0[6] = {speed, 0, 0, 0, 0, 0};
  if (!at_full_ahead && solve_orders(s, eta0, nu0, speed, rpm, pitch, error) != 0)
    return -1;
  shipsim_actuator_state a;
  steady_actuators(s, rpm, pitch, &a);
  shipsim_vessel_set_state(s->vessel, 0.0, eta0, nu0, &a);
  hold(s, rpm, pitch);
  const double approach = fmax(APPROACH_LENGTHS * length / speed, APPROACH_MIN_S);
  if (run_straight(s, approach, error) != 0)
    return -1;

  /* Asked for a speed: solve again with heave and pitch settled, then settle the speed.
   * At full ahead the orders stay and the ship has run into its own equilibrium. */
  shipsim_vessel_state st;
  if (!at_full_ahead) {
    current_state(s, &st);
    if (solve_orders(s, st.eta, st.nu, speed, rpm, pitch, error) != 0)
      return -1;
    double eta[6], nu[6];
    memcpy(eta, st.eta, sizeof eta);
    memcpy(nu, st.nu, sizeof nu);
    eta[0] = eta[1] = eta[5] = 0.0;
    nu[0] = speed;
    nu[1] = nu[5] = 0.0;
    steady_actuators(s, rpm, pitch, &a);
    shipsim_vessel_set_state(s->vessel, 0.0, eta, nu, &a);
    hold(s, rpm, pitch);
  }
  if (run_straight(s, fmax(SETTLE_LENGTHS * length / speed, 20.0), error) != 0)
    return -1;

  current_state(s, &st);
  result->speed = at_full_ahead ? st.nu[0] : speed;
  report_orders(s, rpm, pitch, result);
  result->approach_acceleration = st.nu_dot[0];
  s->time = 0.0;
  s->north0 = st.eta[0];
  s->east0 = st.eta[1];
  s->heading0 = st.eta[5];
  s->heading = st.eta[5];
  s->last_yaw = st.eta[5];
  result->series.count = 0;
  result->power = record(s, result).power;
  return 0;
}

validate_ship *validate_begin(const validate_options *o, const char *manoeuvre,
                              validate_result *r, validate_error *error)
{
  snprintf(r->manoeuvre, sizeof r->manoeuvre, "%s", manoeuvre);
  validate_ship *ship = validate_ship_open(o, error);
  if (ship == NULL)
    return NULL;
  if (validate_ship_approach(ship, validate_approach_speed(o), r, error) != 0) {
    validate_ship_close(&ship);
    return NULL;
  }
  r->side = o->side >= 0 ? 1 : -1;
  return ship;
}

void validate_finish(validate_ship **ship, validate_result *r)
{
  validate_imo_assess(r);
  validate_ship_close(ship);
}

int validate_ship_step(validate_ship *s, validate_result *result, validate_error *error)
{
  if (shipsim_vessel_step(s->vessel, s->tick, NULL) != SHIPSIM_OK) {
    validate_fail(error, 1, "the integrator failed at t = %.1f s", s->time);
    return -1;
  }
  s->time += s->tick;
  result->simulated_s = s->time;
  record(s, result);
  return 0;
}

/* ---- reading the record --------------------------------------------------------------- */

const validate_sample *validate_last(const validate_result *result)
{
  return result->series.count > 0 ? &result->series.samples[result->series.count - 1] : NULL;
}

double validate_heading_change(const validate_result *result, const validate_sample *sample)
{
  return sample->heading - result->series.samples[0].heading;
}

void validate_track(const validate_result *result, const validate_sample *sample,
                    double *along, double *across)
{
  const validate_sample *start = &result->series.samples[0];
  const double dn = sample->north - start->north, de = sample->east - start->east;
  const double c = cos(start->heading), s = sin(start->heading);
  *along = dn * c + de * s;
  *across = -dn * s + de * c;
}

double validate_path_length(const validate_result *result)
{
  double length = 0.0;
  for (size_t i = 1; i < result->series.count; i++) {
    const validate_sample *a = &result->series.samples[i - 1], *b = &result->series.samples[i];
    length += hypot(b->north - a->north, b->east - a->east);
  }
  return length;
}

int validate_write_csv(const validate_result *result, const char *path, validate_error *error)
{
  FILE *f = fopen(path, "w");
  if (f == NULL) {
    validate_fail(error, 1, "cannot write %s", path);
    return -1;
  }
  fprintf(f, "time_s,north_m,east_m,heading_deg,u_m_s,v_m_s,r_deg_s,roll_deg,helm_deg,rpm,"
             "thrust_n,power_w\n");
  for (size_t i = 0; i < result->series.count; i++) {
    const validate_sample *x = &result->series.samples[i];
    fprintf(f, "%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.5f,%.4f,%.4f,%.3f,%.1f,%.1f\n", x->time,
            x->north, x->east, x->heading / SHIPSIM_DEG, x->u, x->v, x->r / SHIPSIM_DEG,
            x->roll / SHIPSIM_DEG, x->helm / SHIPSIM_DEG, x->rpm, x->thrust, x->power);
  }
  if (fclose(f) != 0) {
    validate_fail(error, 1, "cannot write %s", path);
    return -1;
  }
  return 0;
}
