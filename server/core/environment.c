/*
 * environment.c — wind with gusts, a slowly varying current, the water depth and the
 * waves, with ramped changes (shipsim/environment.h: models, conventions and the blend).
 *
 *   wind(t)    = |W(t)| + sum_i a_i(t) cos(2 pi f_i t + phi_i)      (>= 0), from W's direction
 *   current(t) = (|C(t)| + sigma_v(t) r_v(t), dir C(t) + sigma_d(t) r_d(t))   (speed >= 0)
 *   zeta(x,t)  = sum_i a_i(t) cos(omega_i t - k_i . x + phi_i)
 * W, C: the mean wind ("coming from" as a vector) and current vectors, blended linearly
 * from their values when the change began to the target; a_i(t): the ramped amplitudes of
 * environment_ramp.c; r_v, r_d: the unit variations of environment_current.c.
 */
#include "shipsim/environment.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "environment_internal.h"
#include "shipsim/random.h"
#include "shipsim/scalar_math.h"

#define DEFAULT_CURRENT_TIME 1800.0
#define MAX_RAMP_TIME 3600.0

typedef struct vector2 {
  double north, east;
} vector2;

struct shipsim_environment {
  uint64_t seed;
  shipsim_environment_config settings;   /* after the ramp, defaults and seeds filled in */
  vector2 wind_from, wind_to;            /* mean wind "coming from" as a vector, m/s */
  vector2 current_from, current_to;      /* mean current, setting towards, m/s */
  double variation_from[2], variation_to[2];  /* current sigma: speed m/s, direction rad */
  double ramp_start, ramp_end;           /* s */
  bool settled;                          /* the last ramp's leftovers are cleared */
  shipsim__ramped_set gusts;
  shipsim__ramped_set waves;
  shipsim__current_variation current;
  uint64_t revision;
};

static vector2 polar(double speed, double direction_rad)
{
  vector2 v = {speed * cos(direction_rad), speed * sin(direction_rad)};
  return v;
}

static double direction_of(vector2 v)
{
  double a = atan2(v.east, v.north);
  return a < 0.0 ? a + 2.0 * SHIPSIM_PI : a;
}

static vector2 mix(vector2 a, vector2 b, double f)
{
  vector2 v = {a.north + f * (b.north - a.north), a.east + f * (b.east - a.east)};
  return v;
}

/* Blend factor in [0, 1] at time t. */
static double blend(const shipsim_environment *e, double t)
{
  if (t >= e->ramp_end || e->ramp_end <= e->ramp_start)
    return 1.0;
  if (t <= e->ramp_start)
    return 0.0;
  return (t - e->ramp_start) / (e->ramp_end - e->ramp_start);
}

/* Defaults and seeds of a checked config, as they will be realised. */
static shipsim_environment_config realised_settings(const shipsim_environment_config *c,
                                                    uint64_t seed)
{
  shipsim_environment_config s = *c;
  if (s.gust_components == 0)
    s.gust_components = SHIPSIM_DEFAULT_GUST_COMPONENTS;
  if (s.gust_seed == 0)
    s.gust_seed = shipsim_random_derive(seed, SHIPSIM__TAG_GUSTS);
  if (s.current_variation_time == 0.0)
    s.current_variation_time = DEFAULT_CURRENT_TIME;
  return s;
}

/* The new gust and wave components for `target` (realised settings). On success the caller
 * owns *gusts and *field, and `target` gets the wave systems' realised settings. */
static int realise(shipsim_environment_config *target, uint64_t seed,
                   shipsim_wave_component **gusts, shipsim_wave_field **field,
                   shipsim_diagnostic *diag)
{
  *field = shipsim_wave_field_create(target->sea, target->sea_count, target->water_depth, seed,
                                     diag);
  if (*field == NULL)
    return SHIPSIM_E_RANGE;
  memcpy(target->sea, shipsim_wave_field_systems(*field),
         target->sea_count * sizeof target->sea[0]);
  *gusts = shipsim__gust_components(target->gust_spectrum, target->wind_speed,
                                    target->gust_components, target->gust_seed);
  if (*gusts == NULL) {
    shipsim_wave_field_destroy(field);
    shipsim_diagnostic_set(diag, "", "out of memory");
    return SHIPSIM_E_NOMEM;
  }
  return SHIPSIM_OK;
}

shipsim_environment *shipsim_environment_create(const shipsim_environment_config *config,
                                                uint64_t seed, shipsim_diagnostic *diag)
{
  if (shipsim_environment_config_check(config, diag) != SHIPSIM_OK)
    return NULL;
  shipsim_environment *e = calloc(1, sizeof *e);
  shipsim_wave_component *gusts = NULL;
  shipsim_wave_field *field = NULL;
  if (e == NULL) {
    shipsim_diagnostic_set(diag, "", "out of memory");
    return NULL;
  }
  e->seed = seed;
  e->settings = realised_settings(config, seed);
  if (realise(&e->settings, seed, &gusts, &field, diag) != SHIPSIM_OK)
    goto fail;
  if (shipsim__ramped_set_merge(&e->gusts, 1.0, gusts, e->settings.gust_components) != SHIPSIM_OK ||
      shipsim__ramped_set_merge(&e->waves, 1.0, shipsim_wave_field_components(field),
                                shipsim_wave_field_count(field)) != SHIPSIM_OK) {
    shipsim_diagnostic_set(diag, "", "out of memory");
    goto fail;
  }
  free(gusts);
  shipsim_wave_field_destroy(&field);
  e->wind_from = e->wind_to = polar(config->wind_speed, config->wind_direction_deg * SHIPSIM_DEG);
  e->current_from = e->current_to =
      polar(config->current_speed, config->current_direction_deg * SHIPSIM_DEG);
  e->variation_from[0] = e->variation_to[0] = config->current_speed_variation;
  e->variation_from[1] = e->variation_to[1] = config->current_direction_variation_deg * SHIPSIM_DEG;
  shipsim__current_variation_init(&e->current, e->settings.current_variation_time,
                                  shipsim_random_derive(seed, SHIPSIM__TAG_CURRENT));
  e->settled = true;
  e->revision = 1;
  return e;

fail:
  free(gusts);
  shipsim_wave_field_destroy(&field);
  shipsim_environment_destroy(&e);
  return NULL;
}

void shipsim_environment_destroy(shipsim_environment **environment)
{
  if (environment == NULL || *environment == NULL)
    return;
  shipsim__ramped_set_free(&(*environment)->gusts);
  shipsim__ramped_set_free(&(*environment)->waves);
  free(*environment);
  *environment = NULL;
}

void shipsim_environment_settings(const shipsim_environment *e, shipsim_environment_config *out)
{
  *out = e->settings;
}

static double gust_at(const shipsim_environment *e, double t, double f)
{
  double u = 0.0;
  for (unsigned i = 0; i < e->gusts.count; i++) {
    const shipsim_wave_component *c = &e->gusts.components[i];
    const double a = f >= 1.0 ? c->amplitude : shipsim__ramped_amplitude(&e->gusts, i, f);
    if (a != 0.0)
      u += a * cos(c->omega * t + c->phase);
  }
  return u;
}

void shipsim_environment_sample_at(const shipsim_environment *e, double t,
                                   shipsim_environment_sample *out)
{
  const double f = blend(e, t);
  const vector2 wind = mix(e->wind_from, e->wind_to, f);
  const vector2 current = mix(e->current_from, e->current_to, f);
  memset(out, 0, sizeof *out);
  out->wind_mean_speed = hypot(wind.north, wind.east);
  out->wind_direction = direction_of(f < 1.0 && out->wind_mean_speed < 1e-9 ? e->wind_to : wind);
  const double gust = out->wind_mean_speed > 0.0 ? gust_at(e, t, f) : 0.0;
  out->wind_speed = fmax(0.0, out->wind_mean_speed + gust);
  out->wind_gust = out->wind_speed - out->wind_mean_speed;

  double speed = hypot(current.north, current.east);
  double direction = direction_of(current);
  const double sigma_speed = e->variation_from[0] + f * (e->variation_to[0] - e->variation_from[0]);
  const double sigma_direction =
      e->variation_from[1] + f * (e->variation_to[1] - e->variation_from[1]);
  if (sigma_speed > 0.0)
    speed = fmax(0.0, speed + sigma_speed * shipsim__current_variation_at(&e->current, 0, t));
  if (sigma_direction > 0.0 && speed > 0.0)
    direction += sigma_direction * shipsim__current_variation_at(&e->current, 1, t);
  direction = shipsim_wrap_2pi(direction);
  out->current_speed = speed;
  out->current_direction = direction;
  out->current_north = speed * cos(direction);
  out->current_east = speed * sin(direction);
  out->water_depth = e->settings.water_depth;
  out->ramp_remaining = t < e->ramp_end ? e->ramp_end - t : 0.0;
}

int shipsim_environment_change(shipsim_environment *e, const shipsim_environment_config *target,
                               double now, double ramp_time, shipsim_diagnostic *diag)
{
  int rc = shipsim_environment_config_check(target, diag);
  if (rc != SHIPSIM_OK)
    return rc;
  if (!isfinite(ramp_time) || ramp_time < 0.0 || ramp_time > MAX_RAMP_TIME) {
    shipsim_diagnostic_set(diag, "ramp_time", "must be from 0 to 3600 s, got %g", ramp_time);
    return SHIPSIM_E_RANGE;
  }
  if (target->water_depth != e->settings.water_depth) {
    shipsim_diagnostic_set(diag, "water_depth",
                           "is a scenario value and cannot change during a session "
                           "(in force %g m, asked %g m)", e->settings.water_depth,
                           target->water_depth);
    return SHIPSIM_E_RANGE;
  }
  shipsim_environment_config next = realised_settings(target, e->seed);
  shipsim_wave_component *gusts = NULL;
  shipsim_wave_field *field = NULL;
  if ((rc = realise(&next, e->seed, &gusts, &field, diag)) != SHIPSIM_OK)
    return rc;
  /* Merge into copies so that a failure leaves everything as it was. */
  const double f = blend(e, now);
  shipsim__ramped_set new_gusts = {0}, new_waves = {0};
  rc = shipsim__ramped_set_copy(&e->gusts, &new_gusts);
  if (rc == SHIPSIM_OK)
    rc = shipsim__ramped_set_merge(&new_gusts, f, gusts, next.gust_components);
  if (rc == SHIPSIM_OK)
    rc = shipsim__ramped_set_copy(&e->waves, &new_waves);
  if (rc == SHIPSIM_OK)
    rc = shipsim__ramped_set_merge(&new_waves, f, shipsim_wave_field_components(field),
                                   shipsim_wave_field_count(field));
  free(gusts);
  shipsim_wave_field_destroy(&field);
  if (rc != SHIPSIM_OK) {
    shipsim__ramped_set_free(&new_gusts);
    shipsim__ramped_set_free(&new_waves);
    shipsim_diagnostic_set(diag, "", "out of memory");
    return rc;
  }
  shipsim__ramped_set_free(&e->gusts);
  shipsim__ramped_set_free(&e->waves);
  e->gusts = new_gusts;
  e->waves = new_waves;

  e->wind_from = mix(e->wind_from, e->wind_to, f);
  e->current_from = mix(e->current_from, e->current_to, f);
  for (int i = 0; i < 2; i++)
    e->variation_from[i] += f * (e->variation_to[i] - e->variation_from[i]);
  e->wind_to = polar(target->wind_speed, target->wind_direction_deg * SHIPSIM_DEG);
  e->current_to = polar(target->current_speed, target->current_direction_deg * SHIPSIM_DEG);
  e->variation_to[0] = target->current_speed_variation;
  e->variation_to[1] = target->current_direction_variation_deg * SHIPSIM_DEG;
  if (next.current_variation_time != e->settings.current_variation_time)
    shipsim__current_variation_init(&e->current, next.current_variation_time,
                                    shipsim_random_derive(e->seed, SHIPSIM__TAG_CURRENT));
  e->settings = next;
  e->ramp_start = now;
  e->ramp_end = now + ramp_time;
  e->settled = false;
  e->revision++;
  shipsim_environment_settle(e, now);
  return SHIPSIM_OK;
}

void shipsim_environment_settle(shipsim_environment *e, double t)
{
  if (e->settled || t < e->ramp_end)
    return;
  shipsim__ramped_set_settle(&e->gusts);
  if (shipsim__ramped_set_settle(&e->waves))
    e->revision++;
  e->settled = true;
}

uint64_t shipsim_environment_revision(const shipsim_environment *e)
{
  return e->revision;
}

unsigned shipsim_environment_wave_count(const shipsim_environment *e)
{
  return e->waves.count;
}

const shipsim_wave_component *shipsim_environment_wave_components(const shipsim_environment *e)
{
  return e->waves.components;
}

void shipsim_environment_wave_amplitudes(const shipsim_environment *e, double t,
                                         double *amplitudes)
{
  const double f = blend(e, t);
  for (unsigned i = 0; i < e->waves.count; i++)
    amplitudes[i] = shipsim__ramped_amplitude(&e->waves, i, f);
}

double shipsim_environment_wave_elevation(const shipsim_environment *e, double north, double east,
                                          double t)
{
  const double f = blend(e, t);
  double zeta = 0.0;
  for (unsigned i = 0; i < e->waves.count; i++) {
    const shipsim_wave_component *c = &e->waves.components[i];
    zeta += shipsim__ramped_amplitude(&e->waves, i, f) *
            cos(c->omega * t - c->wavenumber * (north * cos(c->direction) + east * sin(c->direction)) +
                c->phase);
  }
  return zeta;
}
