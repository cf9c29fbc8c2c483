/*
 * session_steering.c — the steering modes of a vessel (shipsim/steering.h and the
 * shipsim__steering_* functions of session_internal.h).
 *
 *   FOLLOW_UP      the station orders the rudder angle; the gear drives to it.
 *   NON_FOLLOW_UP  while the tiller is held (-1 port / +1 starboard) the rudder order runs
 *                  ahead of the rudder at the gear's rate; let go (0), it stops where the
 *                  rudder is.
 *   AUTOPILOT      the heading autopilot (shipsim/autopilot.h) gives the rudder order each
 *                  tick, for the ordered heading within the rate-of-turn and rudder limits.
 *
 * A held tiller is let go (shipsim__steering_let_go, 0: the rudder stops where it is)
 * whenever the holder of the vessel's steering group changes or is cleared (authority.c:
 * the station leaves or is lost, releases, is revoked, overridden or replaced by a grant),
 * so a station that goes does not leave the rudder running to the stops; a reset or a new
 * scenario starts in follow-up with the tiller at 0.
 *
 * Switching is bumpless: into NON_FOLLOW_UP the order becomes the rudder's angle; into
 * AUTOPILOT the controller starts from the order in force and the ship's present rate of
 * turn; a new heading or limit while engaged carries on the turn in progress. Out of
 * AUTOPILOT into FOLLOW_UP the station gives the angle it wants (a console that wants no
 * jump orders the rudder order it sees in VesselState).
 */
#include <math.h>
#include <stdio.h>

#include "session_internal.h"
#include "shipsim/scalar_math.h"
#include "shipsim/steering.h"

static shipsim_autopilot_settings ordered_settings(const shipsim_helm_order *o)
{
  return (shipsim_autopilot_settings){o->heading_order, o->rot_limit, o->rudder_limit};
}

int shipsim__steering_check(const shipsim_vessel_config *c, const shipsim_helm_order *o,
                            shipsim_refusal *why)
{
  if (!o->steering_valid)
    return SHIPSIM_OK;
  switch (o->steering_mode) {
  case SHIPSIM_STEERING_FOLLOW_UP: {
    if (c->rudder_count == 0)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "rudder_order",
                            "this vessel has no rudder");
    double limit = 0.0; /* the smallest max_angle of the rudders */
    shipsim_autopilot_defaults(c, NULL, &limit);
    if (!isfinite(o->rudder_order))
      return shipsim_refuse(why, SHIPSIM_REFUSAL_NOT_FINITE, "rudder_order",
                            "rudder_order is not a finite number");
    if (o->rudder_order < -limit || o->rudder_order > limit)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "rudder_order",
                            "rudder_order %.4g deg is outside %.4g .. %.4g deg",
                            o->rudder_order / SHIPSIM_DEG, -limit / SHIPSIM_DEG,
                            limit / SHIPSIM_DEG);
    return SHIPSIM_OK;
  }
  case SHIPSIM_STEERING_NON_FOLLOW_UP:
    if (c->rudder_count == 0)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "nfu_tiller",
                            "this vessel has no rudder");
    if (o->nfu_tiller < -1 || o->nfu_tiller > 1)
      return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "nfu_tiller",
                            "nfu_tiller must be -1 (port), 0 (hold) or +1 (starboard), got %d",
                            o->nfu_tiller);
    return SHIPSIM_OK;
  case SHIPSIM_STEERING_AUTOPILOT: {
    const shipsim_autopilot_settings ordered = ordered_settings(o);
    return shipsim_autopilot_check(c, &ordered, why);
  }
  }
  return shipsim_refuse(why, SHIPSIM_REFUSAL_OUT_OF_RANGE, "steering_mode",
                        "unknown steering mode %d", (int)o->steering_mode);
}

static shipsim_autopilot_input autopilot_input(const shipsim_vessel_state *st)
{
  return (shipsim_autopilot_input){
      .heading = st->eta[5],
      .rate_of_turn = st->nu[5],
      .speed = hypot(st->nu_r[0], st->nu_r[1]),
      .rudder_order = st->actuators.rudder_count > 0 ? st->actuators.rudders[0].order : 0.0};
}

void shipsim__steering_apply(shipsim_session *s, unsigned vessel, const shipsim_helm_order *o,
                             char *text, size_t size)
{
  session_steering *steering = &s->steering[vessel];
  shipsim_vessel *v = s->vessels[vessel];
  const shipsim_vessel_config *c = shipsim_vessel_config_of(v);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  steering->mode = o->steering_mode;
  steering->nfu_tiller = o->steering_mode == SHIPSIM_STEERING_NON_FOLLOW_UP ? o->nfu_tiller : 0;
  switch (o->steering_mode) {
  case SHIPSIM_STEERING_FOLLOW_UP:
    shipsim_autopilot_disengage(&steering->autopilot);
    for (unsigned k = 0; k < c->rudder_count; k++)
      shipsim_vessel_set_rudder_order(v, k, o->rudder_order);
    snprintf(text, size, "rudder order %.1f deg", o->rudder_order / SHIPSIM_DEG);
    return;
  case SHIPSIM_STEERING_NON_FOLLOW_UP:
    shipsim_autopilot_disengage(&steering->autopilot);
    for (unsigned k = 0; k < c->rudder_count; k++)
      shipsim_vessel_set_rudder_order(v, k, st.actuators.rudders[k].angle);
    snprintf(text, size, "non-follow-up tiller %+d", o->nfu_tiller);
    return;
  case SHIPSIM_STEERING_AUTOPILOT: {
    const shipsim_autopilot_settings ordered = ordered_settings(o);
    const shipsim_autopilot_settings resolved = shipsim_autopilot_resolve(c, &ordered);
    const shipsim_autopilot_input in = autopilot_input(&st);
    shipsim_autopilot_engage(&steering->autopilot, c, &resolved, &in);
    snprintf(text, size, "autopilot heading %.1f deg, rate of turn limit %.2f deg/s, rudder "
             "limit %.1f deg", resolved.heading / SHIPSIM_DEG, resolved.rot_limit / SHIPSIM_DEG,
             resolved.rudder_limit / SHIPSIM_DEG);
    return;
  }
  }
}

void shipsim__steering_tick(shipsim_session *s, unsigned vessel, double dt)
{
  session_steering *steering = &s->steering[vessel];
  if (steering->mode == SHIPSIM_STEERING_FOLLOW_UP)
    return;
  shipsim_vessel *v = s->vessels[vessel];
  const shipsim_vessel_config *c = shipsim_vessel_config_of(v);
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  if (steering->mode == SHIPSIM_STEERING_NON_FOLLOW_UP) {
    /* The order runs ahead of the rudder at the gear's rate while the tiller is held and
     * stops where the rudder is when it is let go. */
    for (unsigned r = 0; r < st.actuators.rudder_count; r++) {
      double step = c->rudders[r].max_rate_deg_s * SHIPSIM_DEG * dt;
      double order = st.actuators.rudders[r].angle + steering->nfu_tiller * step;
      shipsim_vessel_set_rudder_order(v, r, order);
    }
    return;
  }
  const shipsim_autopilot_input in = autopilot_input(&st);
  const double order = shipsim_autopilot_step(&steering->autopilot, c, &in, dt);
  for (unsigned r = 0; r < st.actuators.rudder_count; r++)
    shipsim_vessel_set_rudder_order(v, r, order);
}

void shipsim__steering_let_go(shipsim_session *s, unsigned vessel)
{
  session_steering *steering = &s->steering[vessel];
  if (steering->mode != SHIPSIM_STEERING_NON_FOLLOW_UP || steering->nfu_tiller == 0)
    return;
  /* As a tiller that is let go on a bridge: the rudder stops where it is. */
  steering->nfu_tiller = 0;
  shipsim_vessel *v = s->vessels[vessel];
  shipsim_vessel_state st;
  shipsim_vessel_get_state(v, &st);
  for (unsigned r = 0; r < st.actuators.rudder_count; r++)
    shipsim_vessel_set_rudder_order(v, r, st.actuators.rudders[r].angle);
}

void shipsim__steering_reset(shipsim_session *s, unsigned vessel)
{
  session_steering *steering = &s->steering[vessel];
  steering->mode = SHIPSIM_STEERING_FOLLOW_UP;
  steering->nfu_tiller = 0;
  shipsim_autopilot_disengage(&steering->autopilot);
}

void shipsim_session_steering(const shipsim_session *s, unsigned vessel,
                              shipsim_steering_state *out)
{
  const session_steering *steering = &s->steering[vessel];
  const shipsim_vessel_config *c = shipsim_vessel_config_of(s->vessels[vessel]);
  out->mode = steering->mode;
  out->nfu_tiller = steering->nfu_tiller;
  if (steering->autopilot.engaged) {
    out->heading_order = steering->autopilot.settings.heading;
    out->rot_limit = steering->autopilot.settings.rot_limit;
    out->rudder_limit = steering->autopilot.settings.rudder_limit;
  } else {
    out->heading_order = 0.0;
    shipsim_autopilot_defaults(c, &out->rot_limit, &out->rudder_limit);
  }
}
