/*
 * bridge_environment.c — the Environment topic (bridge.h): wind, current, depth, the sea
 * systems in force and the realised wave field, so that a visual system draws the sea the
 * ship feels:
 *   zeta(x, y, t) = sum_i a_i cos(omega_i t - k_i (x cos beta_i + y sin beta_i) + phase_i)
 * with t = sim_time_ns * 1e-9 s, x north, y east in metres from the scenario origin and
 * beta_i the direction the component travels towards. During a ramp the amplitudes are
 * those at the sample's time and both the fading and the rising components are listed.
 *
 * Written when the environment changes (its revision or settings), every `period` seconds
 * of wall time, and during a ramp at most every 0.2 s (the amplitudes move). The wind's
 * `speed` is the gusting speed at the sample's time.
 */
#include <math.h>
#include <string.h>

#include "bridge_internal.h"
#include "shipsim/scalar_math.h"
#include "shipsim/wind.h"

#define RAMP_PERIOD 0.2

static shipsim_WaveSpectrum spectrum_of(shipsim_wave_spectrum s)
{
  switch (s) {
  case SHIPSIM_SPECTRUM_REGULAR: return shipsim_SPECTRUM_REGULAR;
  case SHIPSIM_SPECTRUM_PIERSON_MOSKOWITZ: return shipsim_SPECTRUM_PIERSON_MOSKOWITZ;
  case SHIPSIM_SPECTRUM_ITTC: return shipsim_SPECTRUM_ITTC;
  case SHIPSIM_SPECTRUM_JONSWAP: return shipsim_SPECTRUM_JONSWAP;
  case SHIPSIM_SPECTRUM_TORSETHAUGEN: return shipsim_SPECTRUM_TORSETHAUGEN;
  case SHIPSIM_SPECTRUM_NONE: break;
  }
  return shipsim_SPECTRUM_NONE;
}

void shipsim_bridge_publish_environment(shipsim_bridge *b, double now_wall, double period)
{
  const shipsim_environment *environment = shipsim_session_environment(b->session);
  const double t = (double)shipsim_session_time_ns(b->session) * 1e-9;
  shipsim_environment_sample env;
  shipsim_environment_sample_at(environment, t, &env);
  shipsim_environment_config settings;
  shipsim_environment_settings(environment, &settings);
  const uint64_t revision = shipsim_environment_revision(environment);
  const bool changed = revision != b->environment_revision ||
                       memcmp(&settings, &b->environment_settings, sizeof settings) != 0;
  const double since = now_wall - b->environment_last_wall;
  if (!changed && since < period && !(env.ramp_remaining > 0.0 && since >= RAMP_PERIOD))
    return;
  b->environment_revision = revision;
  b->environment_settings = settings;
  b->environment_last_wall = now_wall;

  shipsim_SeaSystem sea[SHIPSIM_MAX_SEA_SYSTEMS];
  unsigned sea_count = 0;
  for (unsigned i = 0; i < settings.sea_count && i < SHIPSIM_MAX_SEA_SYSTEMS; i++) {
    const shipsim_sea_system_config *c = &settings.sea[i];
    if (c->spectrum == SHIPSIM_SPECTRUM_NONE)
      continue;
    sea[sea_count++] = (shipsim_SeaSystem){
        .spectrum = spectrum_of(c->spectrum), .hs = c->hs, .tp = c->tp, .gamma = c->gamma,
        .direction = fmod(c->direction_deg * SHIPSIM_DEG + 4.0 * SHIPSIM_PI, 2.0 * SHIPSIM_PI),
        .spreading_s = c->spreading_s, .components = c->components, .seed = c->seed};
  }
  unsigned count = shipsim_environment_wave_count(environment);
  const unsigned capacity = sizeof b->waves / sizeof b->waves[0];
  if (count > capacity)
    count = capacity;
  const shipsim_wave_component *w = shipsim_environment_wave_components(environment);
  shipsim_environment_wave_amplitudes(environment, t, b->wave_amplitudes);
  for (unsigned i = 0; i < count; i++)
    b->waves[i] = (shipsim_WaveComponent){.amplitude = b->wave_amplitudes[i],
                                          .omega = w[i].omega, .wavenumber = w[i].wavenumber,
                                          .direction = w[i].direction, .phase = w[i].phase};

  shipsim_Environment s;
  memset(&s, 0, sizeof s);
  s.schema_version = shipsim_SCHEMA_VERSION;
  s.sim_time_ns = shipsim_session_time_ns(b->session);
  s.wind.mean_speed = env.wind_mean_speed;
  s.wind.speed = env.wind_speed;
  s.wind.direction = env.wind_direction;
  s.wind.gust_spectrum = (char *)shipsim_gust_spectrum_name(settings.gust_spectrum);
  s.current.speed = env.current_speed;
  s.current.direction = env.current_direction;
  s.water_depth = env.water_depth;
  s.ramp_remaining = env.ramp_remaining;
  s.sea._buffer = sea;
  s.sea._length = s.sea._maximum = sea_count;
  s.waves._buffer = b->waves;
  s.waves._length = s.waves._maximum = count;
  dds_write(b->environment_writer, &s);
}
