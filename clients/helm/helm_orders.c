/*
 * helm_orders.c — the helm console's orders and how actions change them (helm.h). Pure.
 *
 * Bumpless. While the console does not hold a group it mirrors what is in force (the
 * rudder order, the mode and autopilot settings, the telegraph step nearest to the rpm
 * order), so the first order after taking over starts from there: one degree more rudder
 * is one degree more than the rudder order in force, not than some old value. Switching
 * modes is bumpless the same way: into follow-up the order is the rudder order in force;
 * into the autopilot the set heading is the present heading (unless one is given); into
 * non-follow-up the tiller is at hold and the server stops the order where the rudder is.
 */
#include "helm.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shipsim/scalar_math.h"

void helm_orders_init(helm_orders *o)
{
  memset(o, 0, sizeof *o);
  o->mode = HELM_FOLLOW_UP;
}

void helm_orders_mirror_steering(helm_orders *o, const helm_actuals *s)
{
  if (!s->known)
    return;
  o->mode = s->mode;
  o->tiller = s->tiller;
  o->rudder = s->rudder_count > 0 ? s->rudder_order[0] : 0.0;
  if (s->mode == HELM_AUTOPILOT) {
    o->heading = s->heading_order;
    o->rot_limit = s->rot_limit;
    o->rudder_limit = s->rudder_limit;
  }
}

/* Index of the step nearest to rpm in p's table, or -1. */
static int nearest_step(const helm_propulsor *p, double rpm)
{
  int best = -1;
  for (unsigned k = 0; k < p->step_count; k++)
    if (best < 0 || fabs(p->step_rpm[k] - rpm) < fabs(p->step_rpm[best] - rpm))
      best = (int)k;
  return best;
}

void helm_orders_mirror_engine(helm_orders *o, unsigned p, const helm_vessel *v,
                               const helm_actuals *s)
{
  if (!s->known || p >= s->propulsor_count || p >= HELM_MAX_PROPULSORS)
    return;
  o->rpm[p] = s->rpm_order[p];
  o->engine_known[p] = true;
  int k = v->known && p < v->propulsor_count ? nearest_step(&v->propulsors[p], s->rpm_order[p])
                                             : -1;
  o->telegraph[p] = k >= 0 ? v->propulsors[p].step[k] : 0;
}

const char *helm_step_name(const helm_vessel *v, unsigned p, int step)
{
  if (p >= v->propulsor_count)
    return NULL;
  for (unsigned k = 0; k < v->propulsors[p].step_count; k++)
    if (v->propulsors[p].step[k] == step)
      return v->propulsors[p].step_name[k];
  return NULL;
}

static int fail(char *error, size_t size, const char *text)
{
  snprintf(error, size, "%s", text);
  return -1;
}

static void steering_command(const helm_orders *o, helm_command *out)
{
  out->steering = true;
  out->mode = o->mode;
  out->rudder = o->rudder;
  out->tiller = o->tiller;
  out->heading = o->heading;
  out->rot_limit = o->rot_limit;
  out->rudder_limit = o->rudder_limit;
}

/* The propulsors a telegraph order goes to: p, or every one with a table. */
static int engine_targets(const helm_vessel *v, int p, unsigned targets[], char *error,
                          size_t size)
{
  int n = 0;
  if (!v->known)
    return fail(error, size, "the vessel's description has not arrived yet");
  if (p >= 0) {
    if ((unsigned)p >= v->propulsor_count)
      return fail(error, size, "the vessel has no such propulsor");
    targets[n++] = (unsigned)p;
    return n;
  }
  for (unsigned k = 0; k < v->propulsor_count && k < HELM_MAX_PROPULSORS; k++)
    if (v->propulsors[k].step_count > 0)
      targets[n++] = k;
  if (n == 0)
    return fail(error, size, "the vessel has no engine telegraph");
  return n;
}

static int telegraph(helm_orders *o, const helm_action *a, const helm_vessel *v,
                     helm_command *out, char *error, size_t size)
{
  unsigned targets[HELM_MAX_PROPULSORS];
  int n = engine_targets(v, a->propulsor, targets, error, size);
  if (n < 0)
    return -1;
  int steps[HELM_MAX_PROPULSORS];
  for (int i = 0; i < n; i++) {
    const helm_propulsor *p = &v->propulsors[targets[i]];
    if (p->step_count == 0)
      return fail(error, size, "that propulsor has no telegraph");
    if (a->kind == HELM_TELEGRAPH) {
      steps[i] = a->step; /* the server refuses a step the table lacks */
      continue;
    }
    int k = nearest_step(p, o->rpm[targets[i]]);
    for (unsigned j = 0; j < p->step_count; j++)
      if (p->step[j] == o->telegraph[targets[i]])
        k = (int)j;
    int next = k + a->step;
    if (next < 0 || next >= (int)p->step_count)
      return fail(error, size, a->step > 0 ? "the telegraph is at its last step ahead"
                                           : "the telegraph is at its last step astern");
    steps[i] = p->step[next];
  }
  for (int i = 0; i < n; i++) {
    unsigned t = targets[i];
    o->telegraph[t] = steps[i];
    o->engine_known[t] = true;
    out->engines[out->engine_count].propulsor = t;
    out->engines[out->engine_count].telegraph = true;
    out->engines[out->engine_count].step = steps[i];
    out->engine_count++;
  }
  return 0;
}

int helm_orders_apply(helm_orders *o, const helm_action *a, const helm_vessel *v,
                      const helm_actuals *s, helm_command *out, char *error, size_t size)
{
  memset(out, 0, sizeof *out);
  helm_orders next = *o;
  const double max_rudder = v->known && v->max_rudder > 0.0 ? v->max_rudder : 35.0 * SHIPSIM_DEG;
  switch (a->kind) {
  case HELM_RUDDER:
    next.mode = HELM_FOLLOW_UP;
    next.rudder = a->value;
    break;
  case HELM_RUDDER_BY:
    if (o->mode != HELM_FOLLOW_UP)
      return fail(error, size, "the rudder is ordered in follow-up mode (f)");
    next.rudder = shipsim_clamp(o->rudder + a->value, -max_rudder, max_rudder);
    break;
  case HELM_TILLER:
    next.mode = HELM_NON_FOLLOW_UP;
    next.tiller = a->step;
    break;
  case HELM_HEADING:
    next.mode = HELM_AUTOPILOT;
    next.heading = shipsim_wrap_2pi(a->value);
    if (a->has_rot)
      next.rot_limit = a->rot;
    else if (o->mode != HELM_AUTOPILOT)
      next.rot_limit = 0.0;
    if (a->has_rudder_limit)
      next.rudder_limit = a->rudder_limit;
    else if (o->mode != HELM_AUTOPILOT)
      next.rudder_limit = 0.0;
    break;
  case HELM_HEADING_BY:
    if (o->mode != HELM_AUTOPILOT)
      return fail(error, size, "the set heading is changed in autopilot mode (a)");
    next.heading = shipsim_wrap_2pi(o->heading + a->value);
    break;
  case HELM_ROT_LIMIT:
  case HELM_ROT_LIMIT_BY:
  case HELM_RUDDER_LIMIT:
  case HELM_RUDDER_LIMIT_BY: {
    if (o->mode != HELM_AUTOPILOT)
      return fail(error, size, "the autopilot's limits are set in autopilot mode (a)");
    const double rot = o->rot_limit > 0.0 ? o->rot_limit : (s->known ? s->rot_limit : 0.0);
    const double rudder =
        o->rudder_limit > 0.0 ? o->rudder_limit : (s->known ? s->rudder_limit : max_rudder);
    if (a->kind == HELM_ROT_LIMIT)
      next.rot_limit = a->value;
    else if (a->kind == HELM_ROT_LIMIT_BY)
      next.rot_limit =
          shipsim_clamp(rot + a->value, 1.0 / 60.0 * SHIPSIM_DEG, 300.0 / 60.0 * SHIPSIM_DEG);
    else if (a->kind == HELM_RUDDER_LIMIT)
      next.rudder_limit = a->value;
    else
      next.rudder_limit = shipsim_clamp(rudder + a->value, 1.0 * SHIPSIM_DEG, max_rudder);
    break;
  }
  case HELM_MODE:
    if (!s->known)
      return fail(error, size, "no state of the ship yet: a bumpless switch starts from it");
    next.mode = a->mode;
    if (a->mode == HELM_FOLLOW_UP) {
      next.rudder = s->rudder_count > 0 ? s->rudder_order[0] : 0.0;
    } else if (a->mode == HELM_NON_FOLLOW_UP) {
      next.tiller = 0;
    } else {
      next.heading = shipsim_wrap_2pi(s->heading);
      if (o->mode != HELM_AUTOPILOT)
        next.rot_limit = next.rudder_limit = 0.0;
    }
    break;
  case HELM_TELEGRAPH:
  case HELM_TELEGRAPH_BY:
    if (telegraph(&next, a, v, out, error, size) < 0)
      return -1;
    *o = next;
    return 0;
  case HELM_RPM: {
    unsigned p = a->propulsor >= 0 ? (unsigned)a->propulsor : 0u;
    if (p >= HELM_MAX_PROPULSORS || (v->known && p >= v->propulsor_count))
      return fail(error, size, "the vessel has no such propulsor");
    next.rpm[p] = a->value;
    next.engine_known[p] = true;
    out->engines[0].propulsor = p;
    out->engines[0].rpm = a->value;
    out->engines[0].pitch_ratio = s->known && p < s->propulsor_count ? s->pitch_order[p] : 0.0;
    out->engine_count = 1;
    *o = next;
    return 0;
  }
  default:
    return fail(error, size, "not an order");
  }
  *o = next;
  steering_command(o, out);
  return 0;
}

unsigned helm_command_groups(const helm_command *c, char groups[HELM_MAX_GROUPS][32])
{
  unsigned n = 0;
  if (c->steering)
    snprintf(groups[n++], 32, "steering");
  for (unsigned k = 0; k < c->engine_count && n < HELM_MAX_GROUPS; k++)
    snprintf(groups[n++], 32, "propulsor:%u", c->engines[k].propulsor);
  return n;
}

unsigned helm_default_groups(const helm_vessel *v, char groups[HELM_MAX_GROUPS][32])
{
  unsigned n = 0;
  if (v->rudder_count > 0)
    snprintf(groups[n++], 32, "steering");
  for (unsigned k = 0; k < v->propulsor_count && n < HELM_MAX_GROUPS; k++)
    if (v->propulsors[k].step_count > 0)
      snprintf(groups[n++], 32, "propulsor:%u", k);
  return n;
}
