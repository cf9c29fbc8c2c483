/*
 * dp_trials.c — station keeping and step trials on the in-process simulation
 * (dp_trials.h).
 *
 * Station-keeping figures are taken from the vessel's true state (not the console's
 * estimate), once per control period (0.1 s); step figures from the console's estimate
 * (what its operator sees: the true position also carries the GNSS bias):
 *   footprint: r = |(n, e) - setpoint|, its 95th percentile and maximum;
 *   heading: |wrap(psi - psi_d)|, its 95th percentile;
 *   utilisation: |T_j| / T_max,j of each thruster's actual thrust (from its rpm);
 *   settle time: from the order to the last instant the error, low-passed over 5 s (first
 *   order) to discount the sensor noise the estimate still carries, is outside 5 % of the
 *   step (0.5 m, 0.5 deg);
 *   overshoot: the largest travel beyond the target along the step, over the step size.
 */
#include "dp_trials.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/measure.h"
#include "shipsim/scalar_math.h"

#define SAMPLE_PERIOD 0.1
#define BAND 0.05
#define SETTLE_FILTER 5.0

int shipsim_dp_trial_keeping(const shipsim_dp_sim_options *options, double warmup,
                             double seconds, int fail_thruster, shipsim_dp_keeping_result *out,
                             char *error, unsigned error_size)
{
  memset(out, 0, sizeof *out);
  const double start = shipsim_cpu_seconds();
  shipsim_dp_sim *sim = shipsim_dp_sim_create(options, error, error_size);
  if (sim == NULL)
    return SHIPSIM_E_CONFIG;
  int rc = shipsim_dp_sim_run_until(sim, warmup);
  if (fail_thruster >= 0)
    shipsim_dp_sim_fail_thruster(sim, (unsigned)fail_thruster);
  shipsim_dp_console *c = shipsim_dp_sim_console(sim);
  shipsim_dp_alarm_event e;
  while (shipsim_dp_console_take_event(c, &e)) {
  }
  const size_t n = (size_t)(seconds / SAMPLE_PERIOD) + 1;
  double *radius = malloc(n * sizeof *radius), *heading = malloc(n * sizeof *heading);
  double *radius_lf = malloc(n * sizeof *radius_lf), *heading_lf = malloc(n * sizeof *heading_lf);
  if (radius == NULL || heading == NULL || radius_lf == NULL || heading_lf == NULL) {
    free(radius);
    free(radius_lf);
    free(heading);
    free(heading_lf);
    shipsim_dp_sim_destroy(&sim);
    return SHIPSIM_E_NOMEM;
  }
  const shipsim_dp_model *m = &c->model;
  out->thruster_count = m->thruster_count;
  size_t count = 0, saturated = 0, capacity_saturated = 0;
  for (size_t k = 0; k < n && rc == SHIPSIM_OK; k++) {
    rc = shipsim_dp_sim_run_until(sim, warmup + (double)k * SAMPLE_PERIOD);
    shipsim_vessel_state st;
    double total[6];
    shipsim_dp_sim_state(sim, &st);
    shipsim_dp_sim_total_pose(sim, total);
    radius[count] = hypot(total[0], total[1]);
    radius_lf[count] = hypot(st.eta[0], st.eta[1]);
    heading[count] = fabs(remainder(total[5] - options->heading, 2.0 * SHIPSIM_PI));
    heading_lf[count] = fabs(remainder(st.eta[5] - options->heading, 2.0 * SHIPSIM_PI));
    if (radius[count] > out->max_excursion)
      out->max_excursion = radius[count];
    for (unsigned j = 0; j < m->thruster_count; j++) {
      double u = fabs(shipsim_dp_rpm_to_thrust(&m->thrusters[j], st.actuators.propulsors[j].rpm)) /
                 m->thrusters[j].max_thrust;
      out->utilisation_mean[j] += u;
      if (u > out->utilisation_max[j])
        out->utilisation_max[j] = u;
    }
    if (c->allocation.saturated)
      saturated++;
    if (c->allocation.capacity_saturated)
      capacity_saturated++;
    if (getenv("SHIPSIM_DP_TRACE") != NULL && k % 10 == 0)
      fprintf(stderr, "t %6.1f pos %6.2f %6.2f psi %6.2f | est %6.2f %6.2f %6.2f | ref %6.2f %6.2f | tau %7.0f %7.0f %9.0f | sat %d | T %6.0f %6.0f %6.0f %6.0f | az %6.1f %6.1f | bias %7.0f %7.0f\n",
              warmup + (double)k * SAMPLE_PERIOD, st.eta[0], st.eta[1], st.eta[5] * 57.2958,
              c->observer.eta[0], c->observer.eta[1], c->observer.eta[2] * 57.2958,
              c->reference.position[0], c->reference.position[1], c->tau[0], c->tau[1],
              c->tau[2], c->allocation.saturated, c->allocation.thrust[0], c->allocation.thrust[1],
              c->allocation.thrust[2], c->allocation.thrust[3], c->allocation.azimuth[2] * 57.2958,
              c->allocation.azimuth[3] * 57.2958, c->observer.bias[0], c->observer.bias[1]);
    while (shipsim_dp_console_take_event(c, &e))
      if (e.active)
        out->alarms_raised++;
    count++;
  }
  for (unsigned j = 0; j < m->thruster_count; j++)
    out->utilisation_mean[j] /= (double)(count > 0 ? count : 1);
  out->saturated_fraction = (double)saturated / (double)(count > 0 ? count : 1);
  out->capacity_saturated_fraction = (double)capacity_saturated / (double)(count > 0 ? count : 1);
  out->footprint_p95 = shipsim_percentile(radius, count, 0.95);
  out->footprint_lf_p95 = shipsim_percentile(radius_lf, count, 0.95);
  out->heading_lf_p95 = shipsim_percentile(heading_lf, count, 0.95);
  out->heading_p95 = shipsim_percentile(heading, count, 0.95);
  out->simulated = seconds;
  free(radius);
  free(radius_lf);
  free(heading);
  free(heading_lf);
  shipsim_dp_sim_destroy(&sim);
  out->wall = shipsim_cpu_seconds() - start;
  if (rc != SHIPSIM_OK)
    snprintf(error, error_size, "the integrator failed");
  return rc;
}

int shipsim_dp_trial_step(const shipsim_dp_sim_options *options, shipsim_dp_step_kind kind,
                          double size, double warmup, double duration,
                          shipsim_dp_step_result *out, char *error, unsigned error_size)
{
  memset(out, 0, sizeof *out);
  shipsim_dp_sim *sim = shipsim_dp_sim_create(options, error, error_size);
  if (sim == NULL)
    return SHIPSIM_E_CONFIG;
  int rc = shipsim_dp_sim_run_until(sim, warmup);
  shipsim_dp_console *c = shipsim_dp_sim_console(sim);
  const double psi0 = options->heading;
  double target[3] = {0.0, 0.0, remainder(psi0, 2.0 * SHIPSIM_PI)};
  if (kind == SHIPSIM_DP_STEP_POSITION) {
    target[0] = size * cos(psi0);
    target[1] = size * sin(psi0);
  } else {
    target[2] = remainder(psi0 + size, 2.0 * SHIPSIM_PI);
  }
  char why[128];
  if (shipsim_dp_console_set_setpoint(c, target[0], target[1], target[2], why, sizeof why) !=
      SHIPSIM_OK) {
    snprintf(error, error_size, "the step was refused: %s", why);
    shipsim_dp_sim_destroy(&sim);
    return SHIPSIM_E_STATE;
  }
  double last_outside = 0.0, beyond = 0.0, t10 = -1.0, t90 = -1.0, error_now = 0.0;
  double filtered = fabs(size);
  for (double t = SAMPLE_PERIOD; t <= duration + 1e-9 && rc == SHIPSIM_OK; t += SAMPLE_PERIOD) {
    rc = shipsim_dp_sim_run_until(sim, warmup + t);
    /* on the console's estimate, as its operator sees the step: the true position also
     * carries the GNSS's slowly wandering bias (0.5 m), which is not the controller's */
    const double *eta = c->observer.eta;
    double progress;
    if (kind == SHIPSIM_DP_STEP_POSITION) {
      progress = eta[0] * cos(psi0) + eta[1] * sin(psi0);
      error_now = hypot(eta[0] - target[0], eta[1] - target[1]);
    } else {
      progress = remainder(eta[2] - psi0, 2.0 * SHIPSIM_PI);
      error_now = fabs(remainder(eta[2] - target[2], 2.0 * SHIPSIM_PI));
    }
    const double fraction = progress / size;
    if (getenv("SHIPSIM_DP_TRACE") != NULL && fmod(t + 1e-9, 5.0) < SAMPLE_PERIOD)
      fprintf(stderr, "step t %6.1f progress %7.3f error %6.3f ref %7.3f %7.3f mode %d int %g %g\n", t,
              progress, error_now, c->reference.position[0], c->reference.position[1], (int)c->mode,
              c->controller.integral[0], c->controller.integral[1]);
    if (t10 < 0.0 && fraction >= 0.1)
      t10 = t;
    if (t90 < 0.0 && fraction >= 0.9)
      t90 = t;
    if (fraction - 1.0 > beyond)
      beyond = fraction - 1.0;
    filtered += (1.0 - exp(-SAMPLE_PERIOD / SETTLE_FILTER)) * (error_now - filtered);
    if (filtered > BAND * fabs(size))
      last_outside = t;
  }
  out->settle_time = last_outside >= duration - SAMPLE_PERIOD ? (double)INFINITY : last_outside;
  out->overshoot = beyond;
  out->final_error = error_now;
  out->rise_time = t10 >= 0.0 && t90 >= 0.0 ? t90 - t10 : (double)INFINITY;
  shipsim_dp_sim_destroy(&sim);
  if (rc != SHIPSIM_OK)
    snprintf(error, error_size, "the integrator failed");
  return rc;
}
