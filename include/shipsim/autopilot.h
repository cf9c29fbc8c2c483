/*
 * shipsim/autopilot.h — the heading autopilot of the steering system: it turns the ship
 * to an ordered heading without exceeding a rate-of-turn limit, with the rudder held
 * within a rudder limit. A pure module (no I/O, no DDS): the session runs it once per
 * tick for a vessel whose steering mode is AUTOPILOT and puts its output on the rudders
 * as their order.
 *
 * Structure (see autopilot.c for the equations): a planner turns the heading error into
 * a planned rate of turn r_p that never exceeds the limit and changes at a bounded yaw
 * acceleration, and comes down to zero as the heading is reached; a rate-of-turn loop
 * (Nomoto feedforward + PI feedback, gains scheduled on the speed through the water)
 * finds the rudder that makes the ship turn at r_p. The integral takes out steady yaw
 * moments (wind, current, an asymmetric hull): no steady heading error.
 *
 * Units: radians, seconds, metres; heading clockwise from north; rudder positive =
 * starboard (turns the ship to starboard); rate of turn = body yaw rate r.
 */
#ifndef SHIPSIM_AUTOPILOT_H
#define SHIPSIM_AUTOPILOT_H

#include <stdbool.h>

#include "shipsim/commands.h"
#include "shipsim/scalar_math.h"
#include "shipsim/vessel_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the officer of the watch sets. Zero limits mean "the vessel's default". */
typedef struct shipsim_autopilot_settings {
  double heading;        /* rad, ordered heading */
  double rot_limit;      /* rad/s, > 0 once resolved */
  double rudder_limit;   /* rad, > 0 once resolved */
} shipsim_autopilot_settings;

/* What the autopilot measures each tick. */
typedef struct shipsim_autopilot_input {
  double heading;        /* rad */
  double rate_of_turn;   /* rad/s (body yaw rate r) */
  double speed;          /* m/s through the water */
  double rudder_order;   /* rad, the order in force (for a bumpless start) */
} shipsim_autopilot_input;

/* The autopilot's state. Plain value; zero is "not engaged". */
typedef struct shipsim_autopilot {
  shipsim_autopilot_settings settings;   /* resolved: limits > 0, heading in [0, 2 pi) */
  double planned_rate;   /* rad/s, r_p */
  double integral;       /* rad of rudder from the PI loop's integral */
  double output;         /* rad, the last rudder order given */
  bool engaged;
} shipsim_autopilot;

/* Largest rate-of-turn limit a station may set, rad/s (5 deg/s = 300 deg/min). */
#define SHIPSIM_AUTOPILOT_MAX_ROT_LIMIT (5.0 * SHIPSIM_PI / 180.0)

/*
 * The vessel's defaults: rate-of-turn limit 0.04 sqrt(g / L) rad/s (a turn on a circle
 * of 5 ship lengths at Froude number 0.2: 0.54 deg/s = 33 deg/min for the S-175), and
 * the rudder limit = the smallest max_angle of its rudders. A vessel without rudders
 * gets a rudder limit of 0.
 */
void shipsim_autopilot_defaults(const shipsim_vessel_config *config, double *rot_limit,
                                double *rudder_limit);

/*
 * Check settings a station ordered: heading finite and within +-2 pi, rot_limit 0 (the
 * default) or in (0, SHIPSIM_AUTOPILOT_MAX_ROT_LIMIT], rudder_limit 0 (the default) or
 * in (0, the rudders' max angle]. Returns SHIPSIM_OK, or SHIPSIM_E_REFUSED with `why`
 * (code not_finite / out_of_range, field heading_order / rot_limit / rudder_limit).
 */
int shipsim_autopilot_check(const shipsim_vessel_config *config,
                            const shipsim_autopilot_settings *ordered, shipsim_refusal *why);

/* The ordered settings with zero limits replaced by the defaults and the heading
 * wrapped to [0, 2 pi). `ordered` must have passed shipsim_autopilot_check. */
shipsim_autopilot_settings shipsim_autopilot_resolve(const shipsim_vessel_config *config,
                                                     const shipsim_autopilot_settings *ordered);

/*
 * Take over the steering bumplessly: the planned rate starts at the ship's rate of turn
 * and the integral is set so that the first output equals in->rudder_order (clamped to
 * the rudder limit). If the autopilot is already engaged only the settings change (a new
 * heading or limit) and the turn in progress carries on from where it is.
 */
void shipsim_autopilot_engage(shipsim_autopilot *autopilot, const shipsim_vessel_config *config,
                              const shipsim_autopilot_settings *resolved,
                              const shipsim_autopilot_input *in);

/* Hand the steering back (another mode was ordered). */
void shipsim_autopilot_disengage(shipsim_autopilot *autopilot);

/* One tick of dt seconds: returns the rudder order, within +-rudder_limit. Pure apart
 * from updating *autopilot. */
double shipsim_autopilot_step(shipsim_autopilot *autopilot, const shipsim_vessel_config *config,
                              const shipsim_autopilot_input *in, double dt);

#ifdef __cplusplus
}
#endif

#endif
