/*
 * sensors.c — a vessel's sensor suite: defaults, checks, output schedule, latency queue
 * and fault settings (shipsim/sensors.h). What each sensor measures is in
 * sensor_models.c, what a fault does in sensor_faults.c.
 *
 * Schedule: sensor k of rate f outputs at t = 0, 1/f, 2/f, ... (the first tick at or
 * after each instant, so rates are exact when 1/f is a multiple of the tick); a reading
 * is stamped with the time it was measured and released latency_s later.
 */
#include "shipsim/sensors.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sensors_internal.h"
#include "shipsim/scalar_math.h"

#define OUTBOX 64
#define MAX_RATE_HZ 100.0
#define MAX_LATENCY_S 2.0

struct shipsim_sensor_suite {
  shipsim_sensors_config config;
  sensor_state sensors[SHIPSIM_SENSOR_KIND_COUNT][SHIPSIM_MAX_SENSORS_PER_KIND];
  shipsim_sensor_sample outbox[OUTBOX];
  unsigned head, count;
  uint64_t dropped;
};

static const char *const kind_names[] = {"gnss", "gyro", "mru", "wind"};

const char *shipsim_sensor_kind_name(shipsim_sensor_kind kind)
{
  return (unsigned)kind < SHIPSIM_SENSOR_KIND_COUNT ? kind_names[kind] : "?";
}

const char *shipsim_sensor_fault_name(shipsim_sensor_fault fault)
{
  static const char *const names[] = {"none", "dropout", "freeze", "drift", "jump"};
  return (unsigned)fault <= SHIPSIM_SENSOR_FAULT_JUMP ? names[fault] : "?";
}

const char *shipsim_sensor_quality_name(shipsim_sensor_quality quality)
{
  static const char *const names[] = {"INVALID", "NORMAL", "DEGRADED",
                                      "DIFFERENTIAL", "RTK", "DEAD_RECKONING"};
  return (unsigned)quality <= SHIPSIM_QUALITY_DEAD_RECKONING ? names[quality] : "?";
}

void shipsim_sensors_config_defaults(shipsim_sensors_config *out,
                                     const shipsim_vessel_config *vessel)
{
  memset(out, 0, sizeof *out);
  const double length = vessel != NULL && vessel->particulars.length > 0.0
                            ? vessel->particulars.length : 100.0;
  const double mast_x = 0.25 * length;
  const double mast_z = -(10.0 + 0.1 * length); /* above the waterline */
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++)
    out->count[k] = 1;

  shipsim_sensor_config *g = &out->sensors[SHIPSIM_SENSOR_GNSS][0];
  snprintf(g->id, sizeof g->id, "gnss1");
  g->position[0] = mast_x;
  g->position[2] = mast_z;
  g->rate_hz = 2.0;
  g->latency_s = 0.1;
  g->noise = 0.15;
  g->rate_noise = 0.05;
  g->bias = 0.35;
  g->bias_time_s = 300.0;
  g->nominal_quality = SHIPSIM_QUALITY_DIFFERENTIAL;

  shipsim_sensor_config *y = &out->sensors[SHIPSIM_SENSOR_GYRO][0];
  snprintf(y->id, sizeof y->id, "gyro1");
  y->rate_hz = 10.0;
  y->noise = 0.05 * SHIPSIM_DEG;
  y->rate_noise = 0.01 * SHIPSIM_DEG;
  y->bias = 0.05 * SHIPSIM_DEG;
  y->bias_time_s = 1800.0;
  y->nominal_quality = SHIPSIM_QUALITY_NORMAL;

  shipsim_sensor_config *m = &out->sensors[SHIPSIM_SENSOR_MRU][0];
  snprintf(m->id, sizeof m->id, "mru1");
  m->rate_hz = 25.0;
  m->noise = 0.02 * SHIPSIM_DEG;
  m->rate_noise = 0.05;
  m->nominal_quality = SHIPSIM_QUALITY_NORMAL;

  shipsim_sensor_config *w = &out->sensors[SHIPSIM_SENSOR_WIND][0];
  snprintf(w->id, sizeof w->id, "wind1");
  w->position[0] = mast_x;
  w->position[2] = mast_z - 2.0;
  w->rate_hz = 2.0;
  w->noise = 0.2;
  w->rate_noise = 2.0 * SHIPSIM_DEG;
  w->nominal_quality = SHIPSIM_QUALITY_NORMAL;
}

static int refuse(shipsim_diagnostic *diag, unsigned kind, unsigned index, const char *member,
                  const char *message, double value)
{
  char field[128];
  snprintf(field, sizeof field, "sensors.%s[%u]%s%s", kind_names[kind], index,
           member[0] != '\0' ? "." : "", member);
  shipsim_diagnostic_set(diag, field, "%s, got %g", message, value);
  return SHIPSIM_E_CONFIG;
}

int shipsim_sensors_config_check(const shipsim_sensors_config *c, shipsim_diagnostic *diag)
{
  shipsim_diagnostic_clear(diag);
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++) {
    if (c->count[k] > SHIPSIM_MAX_SENSORS_PER_KIND) {
      char field[64];
      snprintf(field, sizeof field, "sensors.%s", kind_names[k]);
      shipsim_diagnostic_set(diag, field, "at most %d sensors of a kind, got %u",
                             SHIPSIM_MAX_SENSORS_PER_KIND, c->count[k]);
      return SHIPSIM_E_CONFIG;
    }
    for (unsigned i = 0; i < c->count[k]; i++) {
      const shipsim_sensor_config *s = &c->sensors[k][i];
      if (s->id[0] == '\0')
        return refuse(diag, k, i, "id", "needs an id", 0.0);
      for (unsigned j = 0; j < i; j++)
        if (strcmp(c->sensors[k][j].id, s->id) == 0)
          return refuse(diag, k, i, "id", "ids of one kind must differ", (double)j);
      if (!(s->rate_hz > 0.0) || s->rate_hz > MAX_RATE_HZ)
        return refuse(diag, k, i, "rate_hz", "must be > 0 and <= 100 Hz", s->rate_hz);
      if (!(s->latency_s >= 0.0) || s->latency_s > MAX_LATENCY_S)
        return refuse(diag, k, i, "latency_s", "must be from 0 to 2 s", s->latency_s);
      const double noise[4] = {s->noise, s->rate_noise, s->bias, s->bias_time_s};
      const char *names[4] = {"noise", "rate_noise", "bias", "bias_time_s"};
      for (unsigned n = 0; n < 4; n++)
        if (!(noise[n] >= 0.0) || !isfinite(noise[n]))
          return refuse(diag, k, i, names[n], "must be a finite number >= 0", noise[n]);
      for (unsigned n = 0; n < 3; n++)
        if (!isfinite(s->position[n]))
          return refuse(diag, k, i, "position", "must be finite", s->position[n]);
      if (k == SHIPSIM_SENSOR_GNSS && s->nominal_quality != SHIPSIM_QUALITY_NORMAL &&
          s->nominal_quality != SHIPSIM_QUALITY_DIFFERENTIAL &&
          s->nominal_quality != SHIPSIM_QUALITY_RTK)
        return refuse(diag, k, i, "quality", "must be normal, differential or rtk",
                      (double)s->nominal_quality);
    }
  }
  return SHIPSIM_OK;
}

shipsim_sensor_suite *shipsim_sensor_suite_create(const shipsim_sensors_config *config,
                                                  const shipsim_vessel_config *vessel,
                                                  uint64_t seed, unsigned vessel_index)
{
  shipsim_sensor_suite *suite = calloc(1, sizeof *suite);
  if (suite == NULL)
    return NULL;
  if (config != NULL)
    suite->config = *config;
  else
    shipsim_sensors_config_defaults(&suite->config, vessel);
  const uint64_t base = seed + suite->config.seed_offset;
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++) {
    for (unsigned i = 0; i < suite->config.count[k]; i++) {
      sensor_state *s = &suite->sensors[k][i];
      s->kind = (shipsim_sensor_kind)k;
      s->index = i;
      s->config = &suite->config.sensors[k][i];
      shipsim_sensor_rng_seed(&s->rng, shipsim_sensor_rng_derive(base, vessel_index, k, i));
      s->period_ns = (int64_t)llround(1e9 / s->config->rate_hz);
      if (s->period_ns < 1)
        s->period_ns = 1;
      s->latency_ns = (int64_t)llround(s->config->latency_s * 1e9);
    }
  }
  return suite;
}

void shipsim_sensor_suite_destroy(shipsim_sensor_suite **suite)
{
  if (suite == NULL || *suite == NULL)
    return;
  free(*suite);
  *suite = NULL;
}

const shipsim_sensors_config *shipsim_sensor_suite_config(const shipsim_sensor_suite *suite)
{
  return &suite->config;
}

static void post(shipsim_sensor_suite *suite, const shipsim_sensor_sample *sample)
{
  if (suite->count == OUTBOX) {
    suite->head = (suite->head + 1) % OUTBOX;
    suite->count--;
    suite->dropped++;
  }
  suite->outbox[(suite->head + suite->count) % OUTBOX] = *sample;
  suite->count++;
}

static void release(shipsim_sensor_suite *suite, sensor_state *s, int64_t now)
{
  unsigned kept = 0;
  for (unsigned k = 0; k < s->pending_count; k++) {
    if (s->release_ns[k] <= now) {
      post(suite, &s->pending[k]);
    } else {
      s->pending[kept] = s->pending[k];
      s->release_ns[kept] = s->release_ns[k];
      kept++;
    }
  }
  s->pending_count = kept;
}

void shipsim_sensor_suite_step(shipsim_sensor_suite *suite, const shipsim_sensor_truth *truth)
{
  for (unsigned k = 0; k < SHIPSIM_SENSOR_KIND_COUNT; k++) {
    for (unsigned i = 0; i < suite->config.count[k]; i++) {
      sensor_state *s = &suite->sensors[k][i];
      if (truth->time_ns >= s->next_due_ns) {
        /* one reading per tick even if the rate is higher than the tick */
        while (s->next_due_ns <= truth->time_ns)
          s->next_due_ns += s->period_ns;
        shipsim_sensor_sample sample;
        shipsim__sensor_measure(s, truth, &sample);
        shipsim__sensor_apply_fault(s, truth, &sample);
        if (s->pending_count == SENSOR_LATENCY_QUEUE) {
          post(suite, &s->pending[0]); /* cannot hold more: let the oldest go early */
          memmove(&s->pending[0], &s->pending[1], (SENSOR_LATENCY_QUEUE - 1) * sizeof s->pending[0]);
          memmove(&s->release_ns[0], &s->release_ns[1],
                  (SENSOR_LATENCY_QUEUE - 1) * sizeof s->release_ns[0]);
          s->pending_count--;
        }
        s->pending[s->pending_count] = sample;
        s->release_ns[s->pending_count] = truth->time_ns + s->latency_ns;
        s->pending_count++;
      }
      release(suite, s, truth->time_ns);
    }
  }
}

bool shipsim_sensor_suite_take(shipsim_sensor_suite *suite, shipsim_sensor_sample *out)
{
  if (suite->count == 0)
    return false;
  *out = suite->outbox[suite->head];
  suite->head = (suite->head + 1) % OUTBOX;
  suite->count--;
  return true;
}

uint64_t shipsim_sensor_suite_dropped(const shipsim_sensor_suite *suite)
{
  return suite->dropped;
}

int shipsim_sensor_suite_set_fault(shipsim_sensor_suite *suite, shipsim_sensor_kind kind,
                                   unsigned index, shipsim_sensor_fault fault, double value,
                                   int64_t time_ns)
{
  if ((unsigned)kind >= SHIPSIM_SENSOR_KIND_COUNT || index >= suite->config.count[kind] ||
      (unsigned)fault > SHIPSIM_SENSOR_FAULT_JUMP)
    return SHIPSIM_E_NOT_FOUND;
  if (!isfinite(value))
    return SHIPSIM_E_RANGE;
  sensor_state *s = &suite->sensors[kind][index];
  s->fault = fault;
  s->fault_value = value;
  s->fault_since_ns = time_ns;
  if (fault == SHIPSIM_SENSOR_FAULT_DRIFT || fault == SHIPSIM_SENSOR_FAULT_JUMP)
    s->fault_direction = 2.0 * SHIPSIM_PI * shipsim_sensor_rng_uniform(&s->rng);
  return SHIPSIM_OK;
}

shipsim_sensor_fault shipsim_sensor_suite_fault(const shipsim_sensor_suite *suite,
                                                shipsim_sensor_kind kind, unsigned index)
{
  if ((unsigned)kind >= SHIPSIM_SENSOR_KIND_COUNT || index >= suite->config.count[kind])
    return SHIPSIM_SENSOR_FAULT_NONE;
  return suite->sensors[kind][index].fault;
}
