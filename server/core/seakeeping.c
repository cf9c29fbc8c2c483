/*
 * seakeeping.c — one vessel in the sea: the per-tick pass over the wave components that
 * gives the wave-frequency motion and the environment loads (shipsim/seakeeping.h has the
 * model and its sources; seakeeping_response.c and seakeeping_drift.c the equations).
 *
 * Per component i, with Phi = omega t - (k_n n + k_e e) + phase at the body origin (n, e),
 * omega_e = omega - (k_n v_n + k_e v_e) from the velocity over ground, a = a_i(t):
 *   xi_j   += Re{H_j a e^{i Phi}}          xi_j'  += Re{i omega_e H_j a e^{i Phi}}
 *   xi_j'' += -omega_e^2 Re{H_j a e^{i Phi}}
 *   M_roll += Re{M a e^{i Phi}}            (vessels that integrate their roll)
 *   S_j^(sign T_j) += a sqrt|T_j| e^{i Phi}, drift_j = |S_j^+|^2 - |S_j^-|^2   (Newman)
 *   zeta   += a cos(Phi)
 * The responses H, M, T depend on the relative direction and the encounter frequency; they
 * are cached per component and recomputed when the components change (environment
 * revision), the heading moves by more than 1 deg or the velocity by 0.2 m/s (a heading
 * step of 1 deg changes a response by at most about 2 %). The roll, whose resonance is
 * sharp, takes its dynamics 1 / (Delta GM - w_e^2 M44 + i w_e B44) at every tick's own
 * encounter frequency from the cached moment (a vessel with a motion table takes its roll
 * from the table, like the other degrees of freedom). The cache follows the state, so the
 * result is still a function of the state and time.
 */
#include "shipsim/seakeeping.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "seakeeping_internal.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "shipsim/wind.h"

#define DEFAULT_ROLL_DAMPING_RATIO 0.05
#define REFRESH_HEADING (1.0 * SHIPSIM_PI / 180.0)
#define REFRESH_VELOCITY 0.2

typedef struct cached_component {
  double k_north, k_east, omega, phase;
  double h_re[6], h_im[6];     /* roll (j = 3) is added per tick from the moment below */
  double roll_moment_im;       /* M = i roll_moment_im (estimate: purely imaginary) */
  double roll_moment_re;
  double drift_root[3];        /* sqrt|T_j| */
  double drift_sign[3];        /* +1 or -1 */
} cached_component;

struct shipsim_seakeeping {
  const shipsim_vessel_config *config;
  shipsim__hull hull;
  cached_component *components;
  double *amplitudes;
  unsigned capacity, count;
  uint64_t revision;           /* of the environment the cache was built for; 0 = none */
  double heading, v_north, v_east;
};

void shipsim__hull_init(shipsim__hull *h, const shipsim_vessel_config *config,
                        const double mass[36])
{
  const shipsim_particulars *p = &config->particulars;
  const shipsim_seakeeping_config *s = config->seakeeping;
  memset(h, 0, sizeof *h);
  h->rho = p->water_density > 0.0 ? p->water_density : 1025.0;
  h->length = p->length;
  h->beam = p->beam;
  h->draught = p->draught;
  h->block = p->mass / h->rho / (p->length * p->beam * p->draught);
  h->box_breadth = h->block * p->beam;
  h->roll_restoring = p->mass * SHIPSIM_GRAVITY * p->gm_transverse;
  h->roll_inertia = mass[6 * 3 + 3];
  const double zeta = s != NULL ? s->roll_damping_ratio : DEFAULT_ROLL_DAMPING_RATIO;
  h->roll_damping = 2.0 * zeta * sqrt(h->roll_restoring * h->roll_inertia);
  const double og = -p->cg[2];   /* height of G above the waterline */
  h->slope_coefficient = fmin(1.0, fmax(0.3, 0.73 + 0.6 * og / p->draught));
  h->roll_integrated = config->roll != NULL;
  h->motion = s != NULL ? s->wave_frequency_motion : true;
  h->drift = s != NULL ? s->drift_forces : true;
  h->rao = s != NULL ? s->motion_table : NULL;
  shipsim__hull_drift_shape(h, p->waterplane_area / (p->length * p->beam));
}

shipsim_seakeeping *shipsim_seakeeping_create(const shipsim_vessel_config *config,
                                              const double mass[36], shipsim_diagnostic *diag)
{
  shipsim_seakeeping *sk = calloc(1, sizeof *sk);
  if (sk == NULL) {
    shipsim_diagnostic_set(diag, "", "out of memory");
    return NULL;
  }
  sk->config = config;
  shipsim__hull_init(&sk->hull, config, mass);
  return sk;
}

void shipsim_seakeeping_destroy(shipsim_seakeeping **seakeeping)
{
  if (seakeeping == NULL || *seakeeping == NULL)
    return;
  free((*seakeeping)->components);
  free((*seakeeping)->amplitudes);
  free(*seakeeping);
  *seakeeping = NULL;
}

void shipsim_seakeeping_response(const shipsim_seakeeping *sk, double omega, double wavenumber,
                                 double relative_direction, double encounter_frequency,
                                 shipsim_wave_response *out)
{
  shipsim__hull_response(&sk->hull, omega, wavenumber, relative_direction, encounter_frequency,
                         out);
}

static int reserve(shipsim_seakeeping *sk, unsigned count)
{
  if (count <= sk->capacity)
    return SHIPSIM_OK;
  cached_component *components = realloc(sk->components, count * sizeof *components);
  if (components == NULL)
    return SHIPSIM_E_NOMEM;
  sk->components = components;
  double *amplitudes = realloc(sk->amplitudes, count * sizeof *amplitudes);
  if (amplitudes == NULL)
    return SHIPSIM_E_NOMEM;
  sk->amplitudes = amplitudes;
  sk->capacity = count;
  return SHIPSIM_OK;
}

static void refresh(shipsim_seakeeping *sk, const shipsim_environment *env, double heading,
                    double v_north, double v_east)
{
  const shipsim_wave_component *w = shipsim_environment_wave_components(env);
  for (unsigned i = 0; i < sk->count; i++) {
    cached_component *c = &sk->components[i];
    c->k_north = w[i].wavenumber * cos(w[i].direction);
    c->k_east = w[i].wavenumber * sin(w[i].direction);
    c->omega = w[i].omega;
    c->phase = w[i].phase;
    const double omega_e = c->omega - (c->k_north * v_north + c->k_east * v_east);
    shipsim_wave_response r;
    shipsim__hull_response(&sk->hull, w[i].omega, w[i].wavenumber, w[i].direction - heading,
                           omega_e, &r);
    memcpy(c->h_re, r.re, sizeof c->h_re);
    memcpy(c->h_im, r.im, sizeof c->h_im);
    if (sk->hull.rao == NULL)
      c->h_re[3] = c->h_im[3] = 0.0;   /* roll: from the moment, at each tick's omega_e */
    c->roll_moment_re = r.roll_moment[0];
    c->roll_moment_im = r.roll_moment[1];
    for (int j = 0; j < 3; j++) {
      c->drift_root[j] = sqrt(fabs(r.drift[j]));
      c->drift_sign[j] = r.drift[j] < 0.0 ? -1.0 : 1.0;
    }
  }
  sk->heading = heading;
  sk->v_north = v_north;
  sk->v_east = v_east;
}

static bool stale(const shipsim_seakeeping *sk, uint64_t revision, double heading,
                  double v_north, double v_east)
{
  return revision != sk->revision ||
         fabs(remainder(heading - sk->heading, 2.0 * SHIPSIM_PI)) > REFRESH_HEADING ||
         hypot(v_north - sk->v_north, v_east - sk->v_east) > REFRESH_VELOCITY;
}

int shipsim_seakeeping_update(shipsim_seakeeping *sk, const shipsim_environment *env,
                              const shipsim_environment_sample *sample, double t,
                              const shipsim_vessel_state *state, shipsim_wave_motion *motion,
                              shipsim_environment_loads *loads)
{
  memset(motion, 0, sizeof *motion);
  memset(loads, 0, sizeof *loads);
  const double *eta = state->eta;
  if (env == NULL)
    return SHIPSIM_OK;
  shipsim_wind_load(sk->config->wind, sample->wind_speed, sample->wind_direction, eta, state->nu,
                    loads->wind);

  const unsigned count = shipsim_environment_wave_count(env);
  if (reserve(sk, count) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;
  double eta_dot[6];
  shipsim_kinematics(eta, state->nu, eta_dot);
  const double v_north = eta_dot[0], v_east = eta_dot[1];
  const uint64_t revision = shipsim_environment_revision(env);
  sk->count = count;
  if (stale(sk, revision, eta[5], v_north, v_east)) {
    refresh(sk, env, eta[5], v_north, v_east);
    sk->revision = revision;
  }
  shipsim_environment_wave_amplitudes(env, t, sk->amplitudes);

  double pos[6] = {0}, vel[6] = {0}, acc[6] = {0};
  double drift_re[3][2] = {{0}}, drift_im[3][2] = {{0}};
  double roll_moment = 0.0, zeta = 0.0;
  const shipsim__hull *hull = &sk->hull;
  const bool roll_superposed = hull->motion && !hull->roll_integrated && hull->rao == NULL;
  for (unsigned i = 0; i < count; i++) {
    const double a = sk->amplitudes[i];
    if (a == 0.0)
      continue;
    const cached_component *c = &sk->components[i];
    const double phase = c->omega * t - (c->k_north * eta[0] + c->k_east * eta[1]) + c->phase;
    const double ar = a * cos(phase), ai = a * sin(phase);
    const double we = c->omega - (c->k_north * v_north + c->k_east * v_east);
    zeta += ar;
    for (int j = 0; j < 6; j++) {
      const double p = c->h_re[j] * ar - c->h_im[j] * ai;   /* Re{H a e^{i Phi}} */
      const double q = c->h_re[j] * ai + c->h_im[j] * ar;   /* Im{H a e^{i Phi}} */
      pos[j] += p;
      vel[j] -= we * q;
      acc[j] -= we * we * p;
    }
    if (roll_superposed) {
      /* The roll resonance is sharp: its dynamics at this tick's encounter frequency,
       * roll = M / (Delta GM - we^2 M44 + i we B44). */
      const double d_re = hull->roll_restoring - we * we * hull->roll_inertia;
      const double d_im = we * hull->roll_damping;
      const double d2 = d_re * d_re + d_im * d_im;
      if (d2 > 0.0) {
        const double h_re = (c->roll_moment_re * d_re + c->roll_moment_im * d_im) / d2;
        const double h_im = (c->roll_moment_im * d_re - c->roll_moment_re * d_im) / d2;
        const double p = h_re * ar - h_im * ai, q = h_re * ai + h_im * ar;
        pos[3] += p;
        vel[3] -= we * q;
        acc[3] -= we * we * p;
      }
    } else if (hull->roll_integrated) {
      roll_moment += c->roll_moment_re * ar - c->roll_moment_im * ai;
    }
    for (int j = 0; j < 3; j++) {
      const int side = c->drift_sign[j] < 0.0;
      drift_re[j][side] += c->drift_root[j] * ar;
      drift_im[j][side] += c->drift_root[j] * ai;
    }
  }
  memcpy(motion->eta, pos, sizeof pos);
  memcpy(motion->nu, vel, sizeof vel);
  memcpy(motion->nu_dot, acc, sizeof acc);
  motion->elevation = zeta;
  static const int drift_dof[3] = {0, 1, 5};
  for (int j = 0; j < 3; j++)
    loads->drift[drift_dof[j]] = drift_re[j][0] * drift_re[j][0] + drift_im[j][0] * drift_im[j][0] -
                                 drift_re[j][1] * drift_re[j][1] - drift_im[j][1] * drift_im[j][1];
  loads->wave[3] = roll_moment;
  for (int j = 0; j < 6; j++)
    loads->total[j] = loads->wind[j] + loads->drift[j] + loads->wave[j];
  return SHIPSIM_OK;
}

void shipsim_seakeeping_forget(shipsim_seakeeping *sk)
{
  sk->revision = 0;
}

void shipsim_seakeeping_total(const shipsim_vessel_state *lf, const shipsim_wave_motion *wave,
                              double eta[6], double nu[6], double nu_dot[6])
{
  const double c = cos(lf->eta[5]), s = sin(lf->eta[5]);
  eta[0] = lf->eta[0] + c * wave->eta[0] - s * wave->eta[1];
  eta[1] = lf->eta[1] + s * wave->eta[0] + c * wave->eta[1];
  for (int j = 2; j < 6; j++)
    eta[j] = lf->eta[j] + wave->eta[j];
  for (int j = 0; j < 6; j++) {
    nu[j] = lf->nu[j] + wave->nu[j];
    nu_dot[j] = lf->nu_dot[j] + wave->nu_dot[j];
  }
}
