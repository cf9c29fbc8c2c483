/*
 * dp_trials.h — the closed-loop trials of the bench, the tuner and the tests, run on the
 * in-process simulation (dp_sim.h): station keeping with figures of merit, and position
 * and heading steps with settle time and overshoot.
 */
#ifndef SHIPSIM_DP_TRIALS_H
#define SHIPSIM_DP_TRIALS_H

#include "dp_sim.h"

typedef struct shipsim_dp_keeping_result {
  double footprint_p95;         /* m: 95th percentile of the distance of the total position
                                   (wave motion included, as VesselState) from the setpoint */
  double footprint_lf_p95;      /* m: the same of the low-frequency position */
  double heading_p95;           /* rad: 95th percentile of |heading - setpoint| (total) */
  double heading_lf_p95;        /* rad: the same of the low-frequency heading */
  double max_excursion;         /* m, total */
  unsigned thruster_count;
  double utilisation_mean[SHIPSIM_DP_MAX_THRUSTERS];  /* mean |T| / T_max */
  double utilisation_max[SHIPSIM_DP_MAX_THRUSTERS];
  double saturated_fraction;    /* of the control steps: the demand not given at once
                                   (allocation.saturated, azimuths turning included) */
  double capacity_saturated_fraction;  /* of the control steps: the demand beyond the
                                   thrusters' capacity (allocation.capacity_saturated) */
  double simulated;             /* s measured (after the warm-up) */
  double wall;                  /* s of CPU time for the whole run */
  unsigned alarms_raised;       /* alarm and warning rises during the measurement */
} shipsim_dp_keeping_result;

/*
 * Keep station for `seconds` after a warm-up (the integral builds up, the thrusters
 * settle). fail_thruster >= 0: that thruster fails at the end of the warm-up (the
 * measurement includes the transient). Returns SHIPSIM_OK or an error (message in error).
 */
int shipsim_dp_trial_keeping(const shipsim_dp_sim_options *options, double warmup,
                             double seconds, int fail_thruster, shipsim_dp_keeping_result *out,
                             char *error, unsigned error_size);

typedef enum shipsim_dp_step_kind {
  SHIPSIM_DP_STEP_POSITION = 0,  /* `size` m ahead along the initial heading */
  SHIPSIM_DP_STEP_HEADING = 1    /* `size` rad to starboard */
} shipsim_dp_step_kind;

typedef struct shipsim_dp_step_result {
  double settle_time;           /* s from the order until the error stays within the band
                                   (5 % of the step); INFINITY if it never does */
  double overshoot;             /* fraction of the step beyond the target (0 = none) */
  double final_error;           /* m or rad at the end */
  double rise_time;             /* s from 10 % to 90 % of the step */
} shipsim_dp_step_result;

/* Station keeping for `warmup` s, then the step, observed for `duration` s. */
int shipsim_dp_trial_step(const shipsim_dp_sim_options *options, shipsim_dp_step_kind kind,
                          double size, double warmup, double duration,
                          shipsim_dp_step_result *out, char *error, unsigned error_size);

#endif
