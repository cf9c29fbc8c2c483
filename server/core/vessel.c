/*
 * vessel.c — one vessel: state, orders and the integrator (shipsim/vessel.h).
 *
 * State y = [eta(6), nu(6)], y' = f(t, y):
 *   eta' = J(eta) nu
 *   nu'  = M^-1 (F(t, eta, nu, nu_r, actuators) + tau_roll + tau_external + tau_environment)
 *   nu_r = nu - nu_c(eta)
 * tau_roll: the nonlinear roll terms of a `roll:` block (roll_model.c); tau_environment:
 * wind, wave drift and first-order wave moments, computed by the session's seakeeping at
 * the start of the tick and held over it (shipsim/seakeeping.h).
 * with M and F from the vessel's force model (shipsim/force_model.h). M is constant, so it
 * is LU-factorised once at creation.
 *
 * Why ARKODE's explicit ERKStep (adaptive, embedded Runge-Kutta) and not CVODE:
 *  - the equations are not stiff at the step sizes a tick allows (the fastest motions,
 *    heave and roll, have periods of seconds), so an explicit method needs no Jacobian and
 *    no linear solves: the cheapest per step, which is what 10 000x real time needs;
 *  - the inputs (rudder, rpm, environment) change at every tick boundary. A multistep
 *    method (CVODE's BDF/Adams) would restart at first order with tiny steps after every
 *    change; a one-step method restarts for free, and ERKStepReset keeps its step-size
 *    history across ticks.
 * The error is controlled to relative 1e-6 / absolute 1e-8 by default; the largest step is
 * the tick. Everything is deterministic: same inputs -> bit-identical results.
 */
#include "shipsim/vessel.h"

#include <arkode/arkode_erkstep.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>

#include "linalg.h"
#include "roll_model.h"
#include "shipsim/force_model.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"

#define STATE_SIZE 12

struct shipsim_vessel {
  const shipsim_vessel_config *config;
  const shipsim_force_model_ops *ops;
  void *model;
  double mass[36];
  double mass_lu[36];
  int pivots[6];

  double time;
  double y[STATE_SIZE];
  double nu_dot[6];
  double nu_r[6];
  shipsim_actuator_state actuators;
  double external[6];
  double environment_force[6];            /* wind, drift, wave moments: held over a tick */
  shipsim_environment_sample environment; /* held constant over a tick */

  SUNContext sundials;
  N_Vector vector;
  void *arkode;
  long rhs_evaluations;
};

/* Relative velocity for the environment sample held in the vessel. */
static void relative_velocity(const shipsim_environment_sample *env, const double eta[6],
                              const double nu[6], double nu_r[6])
{
  double nu_c[6] = {0};
  if (env != NULL && (env->current_north != 0.0 || env->current_east != 0.0))
    shipsim_current_in_body(eta, env->current_north, env->current_east, nu_c);
  for (int i = 0; i < 6; i++)
    nu_r[i] = nu[i] - nu_c[i];
}

/* The right-hand side at the vessel's orders, actuals and external force. Pure. */
static int evaluate(const shipsim_vessel *v, double t, const double y[STATE_SIZE],
                    const shipsim_environment_sample *env, double ydot[STATE_SIZE],
                    shipsim_force_output *forces_out)
{
  const double *eta = y;
  const double *nu = y + 6;
  double nu_r[6];
  relative_velocity(env, eta, nu, nu_r);

  shipsim_force_output out;
  shipsim_force_input in = {.time = t, .eta = eta, .nu = nu, .nu_r = nu_r,
                            .actuators = &v->actuators};
  int rc = v->ops->forces(v->model, &in, &out);
  if (rc != 0)
    return rc;
  if (v->config->roll != NULL)
    out.force[3] += shipsim__roll_model_moment(v->config->roll, &v->config->particulars, eta, nu);
  shipsim_kinematics(eta, nu, ydot);
  double rhs[6];
  for (int i = 0; i < 6; i++)
    rhs[i] = out.force[i] + v->external[i] + v->environment_force[i];
  shipsim__lu_solve(v->mass_lu, 6, v->pivots, rhs);
  for (int i = 0; i < 6; i++)
    ydot[6 + i] = rhs[i];
  if (forces_out != NULL)
    *forces_out = out;
  return 0;
}

static int arkode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data)
{
  shipsim_vessel *v = user_data;
  v->rhs_evaluations++;
  return evaluate(v, t, N_VGetArrayPointer(y), &v->environment, N_VGetArrayPointer(ydot), NULL);
}

/* The core does no I/O: integrator messages are dropped (failures surface as codes). */
static void arkode_silence(int error_code, const char *module, const char *function, char *msg,
                           void *user_data)
{
  (void)error_code;
  (void)module;
  (void)function;
  (void)msg;
  (void)user_data;
}

shipsim_vessel *shipsim_vessel_create(const shipsim_vessel_config *config,
                                      const shipsim_integrator_options *options,
                                      shipsim_diagnostic *diag)
{
  double rtol = 1e-6, atol = 1e-8;
  if (options != NULL && options->relative_tolerance > 0.0)
    rtol = options->relative_tolerance;
  if (options != NULL && options->absolute_tolerance > 0.0)
    atol = options->absolute_tolerance;

  shipsim_vessel *v = calloc(1, sizeof *v);
  if (v == NULL) {
    shipsim_diagnostic_set(diag, "", "out of memory");
    return NULL;
  }
  v->config = config;
  v->ops = shipsim_force_model_find(config->model);
  if (v->ops == NULL) {
    shipsim_diagnostic_set(diag, "model", "unknown force model '%s'",
                           config->model != NULL ? config->model : "");
    goto fail;
  }
  if (v->ops->create(config, &v->model, diag) != SHIPSIM_OK)
    goto fail;
  v->ops->mass_matrix(v->model, v->mass);
  memcpy(v->mass_lu, v->mass, sizeof v->mass_lu);
  if (shipsim__lu_factor(v->mass_lu, 6, v->pivots) != 0) {
    shipsim_diagnostic_set(diag, "particulars.mass", "the generalized mass matrix is singular");
    goto fail;
  }
  shipsim_actuators_init(config, &v->actuators);

  if (SUNContext_Create(NULL, &v->sundials) != 0)
    goto fail_solver;
  v->vector = N_VNew_Serial(STATE_SIZE, v->sundials);
  if (v->vector == NULL)
    goto fail_solver;
  N_VConst(0.0, v->vector);
  v->arkode = ERKStepCreate(arkode_rhs, 0.0, v->vector, v->sundials);
  if (v->arkode == NULL)
    goto fail_solver;
  if (ERKStepSetErrHandlerFn(v->arkode, arkode_silence, NULL) != ARK_SUCCESS ||
      ERKStepSStolerances(v->arkode, rtol, atol) != ARK_SUCCESS ||
      ERKStepSetUserData(v->arkode, v) != ARK_SUCCESS ||
      ERKStepSetMaxNumSteps(v->arkode, 100000) != ARK_SUCCESS)
    goto fail_solver;
  return v;

fail_solver:
  shipsim_diagnostic_set(diag, "", "cannot set up the SUNDIALS ARKODE integrator");
fail:
  shipsim_vessel_destroy(&v);
  return NULL;
}

void shipsim_vessel_destroy(shipsim_vessel **vessel)
{
  if (vessel == NULL || *vessel == NULL)
    return;
  shipsim_vessel *v = *vessel;
  if (v->arkode != NULL)
    ERKStepFree(&v->arkode);
  if (v->vector != NULL)
    N_VDestroy(v->vector);
  if (v->sundials != NULL)
    SUNContext_Free(&v->sundials);
  if (v->model != NULL)
    v->ops->destroy(v->model);
  free(v);
  *vessel = NULL;
}

const shipsim_vessel_config *shipsim_vessel_config_of(const shipsim_vessel *vessel)
{
  return vessel->config;
}

/* Recompute nu_r and nu_dot for the current state (after a step or a set). */
static void refresh_outputs(shipsim_vessel *v)
{
  double ydot[STATE_SIZE];
  shipsim_force_output forces;
  relative_velocity(&v->environment, v->y, v->y + 6, v->nu_r);
  if (evaluate(v, v->time, v->y, &v->environment, ydot, &forces) == 0) {
    memcpy(v->nu_dot, ydot + 6, sizeof v->nu_dot);
    for (unsigned k = 0; k < v->actuators.propulsor_count; k++) {
      shipsim_propulsor_state *p = &v->actuators.propulsors[k];
      p->thrust = forces.propulsor_thrust[k];
      p->torque = forces.propulsor_torque[k];
      p->advance_speed = forces.propulsor_advance_speed[k];
      p->power = fabs(forces.propulsor_torque[k] * 2.0 * SHIPSIM_PI * p->rpm / 60.0);
    }
  }
}

int shipsim_vessel_set_state(shipsim_vessel *vessel, double time, const double eta[6],
                             const double nu[6], const shipsim_actuator_state *actuators)
{
  for (int i = 0; i < 6; i++)
    if ((eta != NULL && !isfinite(eta[i])) || (nu != NULL && !isfinite(nu[i])))
      return SHIPSIM_E_INVALID;
  if (!isfinite(time))
    return SHIPSIM_E_INVALID;
  vessel->time = time;
  if (eta != NULL)
    memcpy(vessel->y, eta, 6 * sizeof(double));
  if (nu != NULL)
    memcpy(vessel->y + 6, nu, 6 * sizeof(double));
  if (actuators != NULL) {
    vessel->actuators = *actuators;
    vessel->actuators.rudder_count = vessel->config->rudder_count;
    vessel->actuators.propulsor_count = vessel->config->propulsor_count;
  }
  refresh_outputs(vessel);
  return SHIPSIM_OK;
}

void shipsim_vessel_set_environment(shipsim_vessel *vessel,
                                    const shipsim_environment *environment)
{
  if (environment != NULL)
    shipsim_environment_sample_at(environment, vessel->time, &vessel->environment);
  else
    memset(&vessel->environment, 0, sizeof vessel->environment);
  refresh_outputs(vessel);
}

void shipsim_vessel_get_state(const shipsim_vessel *vessel, shipsim_vessel_state *out)
{
  out->time = vessel->time;
  memcpy(out->eta, vessel->y, sizeof out->eta);
  memcpy(out->nu, vessel->y + 6, sizeof out->nu);
  memcpy(out->nu_dot, vessel->nu_dot, sizeof out->nu_dot);
  memcpy(out->nu_r, vessel->nu_r, sizeof out->nu_r);
  out->actuators = vessel->actuators;
}

void shipsim_vessel_set_rudder_order(shipsim_vessel *vessel, unsigned rudder, double angle)
{
  if (rudder >= vessel->actuators.rudder_count || !isfinite(angle))
    return;
  double limit = vessel->config->rudders[rudder].max_angle_deg * SHIPSIM_PI / 180.0;
  vessel->actuators.rudders[rudder].order = angle < -limit ? -limit : (angle > limit ? limit : angle);
}

void shipsim_vessel_set_propulsor_order(shipsim_vessel *vessel, unsigned propulsor, double rpm,
                                        double pitch_ratio, double azimuth)
{
  if (propulsor >= vessel->actuators.propulsor_count || !isfinite(rpm) ||
      !isfinite(pitch_ratio) || !isfinite(azimuth))
    return;
  const shipsim_propulsor_config *p = &vessel->config->propulsors[propulsor];
  shipsim_propulsor_state *s = &vessel->actuators.propulsors[propulsor];
  s->rpm_order = rpm < p->min_rpm ? p->min_rpm : (rpm > p->max_rpm ? p->max_rpm : rpm);
  if (p->controllable_pitch)
    s->pitch_ratio_order = pitch_ratio < p->min_pitch_ratio
                               ? p->min_pitch_ratio
                               : (pitch_ratio > p->max_pitch_ratio ? p->max_pitch_ratio : pitch_ratio);
  s->azimuth_order = azimuth; /* limited by shipsim_actuators_step */
}

void shipsim_vessel_set_external_force(shipsim_vessel *vessel, const double force[6])
{
  for (int i = 0; i < 6; i++)
    vessel->external[i] = isfinite(force[i]) ? force[i] : 0.0;
}

void shipsim_vessel_set_environment_force(shipsim_vessel *vessel, const double force[6])
{
  for (int i = 0; i < 6; i++)
    vessel->environment_force[i] = isfinite(force[i]) ? force[i] : 0.0;
}

void shipsim_vessel_mass_matrix(const shipsim_vessel *vessel, double mass[36])
{
  memcpy(mass, vessel->mass, sizeof vessel->mass);
}

int shipsim_vessel_step(shipsim_vessel *vessel, double dt,
                        const shipsim_environment *environment)
{
  shipsim_environment_sample sample;
  if (environment != NULL)
    shipsim_environment_sample_at(environment, vessel->time, &sample);
  else
    memset(&sample, 0, sizeof sample);
  return shipsim_vessel_step_sampled(vessel, dt, &sample);
}

int shipsim_vessel_step_sampled(shipsim_vessel *vessel, double dt,
                                const shipsim_environment_sample *sample)
{
  if (!(dt > 0.0) || !isfinite(dt))
    return SHIPSIM_E_INVALID;
  shipsim_vessel *v = vessel;
  const shipsim_actuator_state saved_actuators = v->actuators;
  const shipsim_environment_sample saved_environment = v->environment;

  shipsim_actuators_step(v->config, &v->actuators, dt);
  v->environment = *sample;

  double *y = N_VGetArrayPointer(v->vector);
  memcpy(y, v->y, sizeof v->y);
  sunrealtype t_end = v->time + dt, t_reached = v->time;
  int rc = ERKStepReset(v->arkode, v->time, v->vector);
  if (rc == ARK_SUCCESS)
    rc = ERKStepSetStopTime(v->arkode, t_end);
  if (rc == ARK_SUCCESS)
    rc = ERKStepSetMaxStep(v->arkode, dt);
  if (rc == ARK_SUCCESS)
    rc = ERKStepEvolve(v->arkode, t_end, v->vector, &t_reached, ARK_NORMAL);
  if (rc < 0 || fabs(t_reached - t_end) > 1e-9 * (1.0 + fabs(t_end))) {
    v->actuators = saved_actuators;
    v->environment = saved_environment;
    return SHIPSIM_E_SOLVER;
  }
  for (int i = 0; i < STATE_SIZE; i++) {
    if (!isfinite(y[i])) {
      v->actuators = saved_actuators;
      v->environment = saved_environment;
      return SHIPSIM_E_SOLVER;
    }
  }
  memcpy(v->y, y, sizeof v->y);
  /* Keep yaw in [0, 2 pi) so long runs do not lose precision. */
  v->y[5] = shipsim_wrap_2pi(v->y[5]);
  v->time = t_end;
  refresh_outputs(v);
  return SHIPSIM_OK;
}

int shipsim_vessel_derivative(const shipsim_vessel *vessel, double t, const double y[12],
                              const shipsim_environment_sample *environment, double ydot[12])
{
  return evaluate(vessel, t, y, environment, ydot, NULL);
}

void shipsim_vessel_solver_stats(const shipsim_vessel *vessel, long *steps, long *rhs_evaluations)
{
  long n = 0;
  ERKStepGetNumSteps(vessel->arkode, &n);
  if (steps != NULL)
    *steps = n;
  if (rhs_evaluations != NULL)
    *rhs_evaluations = vessel->rhs_evaluations;
}
