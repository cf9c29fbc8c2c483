/*
 * shipsim/dp_allocation.h — thrust allocation: the generalized force tau = [X Y N]
 * the controller asks for, turned into a thrust and (for azimuths) a direction per
 * thruster, within every thruster's limits, at the least power, and when the demand is
 * beyond what the thrusters can give, keeping the yaw moment first. Equations, the solver
 * and why in dp_allocation.c. No DDS; deterministic.
 */
#ifndef SHIPSIM_DP_ALLOCATION_H
#define SHIPSIM_DP_ALLOCATION_H

#include <stdbool.h>

#include "shipsim/dp_model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct shipsim_dp_allocation {
  double thrust[SHIPSIM_DP_MAX_THRUSTERS];   /* N, demanded */
  double azimuth[SHIPSIM_DP_MAX_THRUSTERS];  /* rad, demanded (rate-limited, out of zones) */
  double rpm[SHIPSIM_DP_MAX_THRUSTERS];      /* rev/min for that thrust */
  double achieved[3];                        /* B(alpha) T: what the thrusters give */
  double shortfall[3];                       /* tau - achieved */
  bool saturated;                            /* the demand was not given (> 1 % of the
                                                capacity short in a DOF): beyond capacity,
                                                or the azimuths cannot give it at the
                                                angles they have turned to yet — what the
                                                controller's anti-windup goes by */
  bool capacity_saturated;                   /* the demand is beyond the thrusters'
                                                capacity: not met (> 1 % short) even with
                                                the azimuths free to point anywhere
                                                (stage 1), or no thruster in use — what
                                                the operator's saturation warning goes by;
                                                implies saturated */
  int solver_status;                         /* NLopt's result of the last solve (> 0 ok) */
} shipsim_dp_allocation;

/*
 * Allocate tau (N, N, N m) over the available thrusters of model. azimuth_now[i] is where
 * azimuth i points now (feedback, rad); dt the time until the next allocation (s), which
 * bounds how far an azimuth may turn. Writes out. Returns SHIPSIM_OK, or
 * SHIPSIM_E_SOLVER if the solver failed (out then holds zero thrust, azimuths unchanged).
 */
int shipsim_dp_allocate(const shipsim_dp_model *model, const double tau[3],
                        const double azimuth_now[], double dt, shipsim_dp_allocation *out);

/* The largest |X|, |Y|, |N| the available thrusters can give alone in each DOF (for
 * utilisation figures, integrator limits and the joystick's scale). */
void shipsim_dp_capacity(const shipsim_dp_model *model, double capacity[3]);

#ifdef __cplusplus
}
#endif

#endif
