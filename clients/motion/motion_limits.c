/* motion_limits.c — soft limits and the second-order limiter (motion_limits.h). */
#include "motion_limits.h"

#include <math.h>
#include <stddef.h>

double shipsim_motion_soft_limit(double x, double limit, double knee, bool *compressed)
{
  const double edge = knee * limit;
  const double magnitude = fabs(x);
  if (magnitude <= edge)
    return x;
  if (compressed != NULL)
    *compressed = true;
  const double band = limit - edge;
  const double y = edge + band * tanh((magnitude - edge) / band);
  return x < 0.0 ? -y : y;
}

double shipsim_motion_soft_limit_range(double x, double low, double high, double knee,
                                       bool *compressed)
{
  const double centre = 0.5 * (low + high), half = 0.5 * (high - low);
  return centre + shipsim_motion_soft_limit(x - centre, half, knee, compressed);
}

bool shipsim_motion_limiter_init(shipsim_motion_limiter *l, double min, double max,
                                 double max_velocity, double max_acceleration, double omega,
                                 double h, double position)
{
  if (!(min < max) || !(max_velocity > 0.0) || !(max_acceleration > 0.0) || !(omega > 0.0) ||
      !(h > 0.0) || !isfinite(max_velocity) || !isfinite(max_acceleration) || !isfinite(h) ||
      !(position >= min && position <= max))
    return false;
  l->min = min;
  l->max = max;
  l->max_velocity = max_velocity;
  l->max_acceleration = max_acceleration;
  l->h = h;
  omega = fmin(omega, 4.0 * max_acceleration / max_velocity);
  /* Both poles of the error dynamics at rho = exp(-omega h): h kd = 1 - rho^2,
   * h^2 kp = (1 - rho)^2 (the characteristic polynomial of the discrete loop is
   * z^2 - (2 - h^2 kp - h kd) z + (1 - h kd)). */
  const double rho = exp(-omega * h);
  l->kd = (1.0 - rho * rho) / h;
  l->kp = (1.0 - rho) * (1.0 - rho) / (h * h);
  l->max_jerk = HUGE_VAL;
  l->omega = omega;
  shipsim_motion_limiter_reset(l, position);
  return true;
}

void shipsim_motion_limiter_reset(shipsim_motion_limiter *l, double position)
{
  l->position = position;
  l->velocity = 0.0;
  l->acceleration = 0.0;
  l->target = position;
  l->previous_target = position;
  l->older_target = position;
}

/*
 * The largest acceleration after which the leg can still stop before `end` (above the
 * position): x' + max(v', 0)^2 / (2 A) <= end with v' = v + a h, x' = x + v' h. The
 * left side grows with a, so solve for equality on the branch that applies.
 */
static double braking_bound(double x, double v, double end, double A, double h)
{
  /* With v' = 0 (a = -v / h): x' = x. */
  if (x <= end) {
    /* v' >= 0 branch: x + h w + w^2 / (2A) = end for w = v' >= 0. */
    const double room = end - x;
    const double w = A * (-h + sqrt(h * h + 2.0 * room / A));
    return (w - v) / h;
  }
  /* Already past the end (cannot happen from a feasible state): move back. */
  return ((end - x) / h - v) / h;
}

static unsigned step_third_order(shipsim_motion_limiter *l, double target);

unsigned shipsim_motion_limiter_step(shipsim_motion_limiter *l, double target)
{
  if (isfinite(l->max_jerk))
    return step_third_order(l, target);
  const double h = l->h, A = l->max_acceleration, V = l->max_velocity;
  const double x = l->position, v = l->velocity;
  const double feed_forward = (target - 2.0 * l->target + l->previous_target) / (h * h);
  const double target_velocity = (l->target - l->previous_target) / h;
  double a = feed_forward + l->kp * (l->target - x) + l->kd * (target_velocity - v);

  unsigned shaped = 0;
  double low = -A, high = A;
  unsigned low_by = SHIPSIM_LIMITER_ACCELERATION, high_by = SHIPSIM_LIMITER_ACCELERATION;
  const double v_low = (-V - v) / h, v_high = (V - v) / h;
  if (v_high < high) {
    high = v_high;
    high_by = SHIPSIM_LIMITER_VELOCITY;
  }
  if (v_low > low) {
    low = v_low;
    low_by = SHIPSIM_LIMITER_VELOCITY;
  }
  if (isfinite(l->max)) {
    const double bound = braking_bound(x, v, l->max, A, h);
    if (bound < high) {
      high = bound;
      high_by = SHIPSIM_LIMITER_STROKE;
    }
  }
  if (isfinite(l->min)) {
    /* Mirror: the lower end seen from a coordinate that increases downwards. */
    const double bound = -braking_bound(-x, -v, -l->min, A, h);
    if (bound > low) {
      low = bound;
      low_by = SHIPSIM_LIMITER_STROKE;
    }
  }
  if (high < low) {
    /* Not reachable from a feasible state; brake as hard as allowed towards the middle. */
    a = x > 0.5 * (l->min + l->max) ? -A : A;
    shaped = SHIPSIM_LIMITER_STROKE;
  } else if (a > high) {
    a = high;
    shaped = high_by;
  } else if (a < low) {
    a = low;
    shaped = low_by;
  }
  a = fmax(-A, fmin(A, a));
  l->velocity = v + a * h;
  l->position = x + l->velocity * h;
  l->acceleration = a;
  l->previous_target = l->target;
  l->target = target;
  return shaped;
}


/* ---- the third-order (jerk-bounded) limiter ------------------------------------------

 * The leg is a discrete triple integrator, a' = a + j h, v' = v + a' h, x' = x + v' h, so
 * the velocity, acceleration and jerk reported are exactly the first, second and third
 * differences of the positions, and |j| <= J bounds the jerk a finite difference sees.
 *
 * Every step the jerk is chosen as
 *
 *   1. a tracking law: feed-forward (third difference of the target) + state feedback
 *      placing the three error poles at exp(-omega h); a target within the limits passes
 *      through unchanged;
 *   2. no overshoot of the target: the error state after the step (relative to the target
 *      continuing with its present velocity and acceleration) must be able to brake to
 *      rest without crossing the target; if not, the jerk is moved (bisection) towards
 *      full braking until it can. Far from the target this gives the time-optimal
 *      jerk-limited approach: full jerk, full acceleration, full speed, then riding the
 *      braking curve into the target;
 *   3. the hard limits: the state after the step must be *safe*, i.e. the braking policy
 *      below, applied from it, brings the leg to rest without ever exceeding the stroke,
 *      the velocity or the acceleration. If the jerk of 1-2 is not safe, it is moved
 *      (bisection) towards the braking policy's own jerk, which is safe: applying the
 *      policy from a safe state gives the next state of the very trajectory that was
 *      checked (the policy is a deterministic feedback, the same code), which is safe
 *      again. By induction, from a safe start (at rest inside the stroke) the stroke,
 *      velocity, acceleration and jerk limits are never exceeded, whatever the target
 *      does.
 *
 * The braking policy on (v, a) is the discrete time-optimal control of a double
 * integrator with bounded input and bounded state, the same structure as the second-order
 * limiter above one derivative higher: aim at a' = -v / h (dead-beat: v' = 0), clamped to
 * |j| <= J, |a'| <= A and to the braking condition that v does not cross 0. It is the
 * jerk-limited "double S" stop (Biagiotti & Melchiorri, Trajectory Planning for Automatic
 * Machines and Robots, Springer 2008, sec. 3.4 and 4.4), in discrete time as in the
 * minimum-time tracking filters of Zanasi, Guarino Lo Bianco & Tonielli (2000, Automatica
 * 36(3)) and for a chain of three integrators Zanasi & Morselli (2003, "Discrete
 * minimum-time tracking problem for a chain of three integrators with bounded input",
 * Automatica 39(9)); the safe set by look-ahead of a braking policy is the approach of
 * on-line trajectory generation with jerk limits (Kroeger & Wahl 2010, IEEE T-RO 26(1)).
 */

typedef struct kstate {
  double x, v, a;
} kstate;

static void advance(kstate *s, double j, double h)
{
  s->a += j * h;
  s->v += s->a * h;
  s->x += s->v * h;
}

static double brake_jerk(double v, double a, double A, double J, double h)
{
  double lo = fmax(-J, (-A - a) / h), hi = fmin(J, (A - a) / h);
  double olo = -HUGE_VAL, ohi = HUGE_VAL;
  if (v >= 0.0)
    olo = -braking_bound(-v, -a, 0.0, J, h);
  if (v <= 0.0)
    ohi = braking_bound(v, a, 0.0, J, h);
  const double l2 = fmax(lo, olo), h2 = fmin(hi, ohi);
  if (l2 <= h2) {
    lo = l2;
    hi = h2;
  }
  const double j = (-v / h - a) / h;
  return fmin(hi, fmax(lo, j));
}

#define REST_VELOCITY 1e-13
#define REST_ACCELERATION 1e-11

/* 0 if the state is safe, else the SHIPSIM_LIMITER_* bit of the first limit broken. */
static unsigned unsafe(const shipsim_motion_limiter *l, kstate s)
{
  const double h = l->h, A = l->max_acceleration, V = l->max_velocity, J = l->max_jerk;
  if (!(fabs(s.a) <= A))
    return SHIPSIM_LIMITER_ACCELERATION;
  if (!(fabs(s.v) <= V))
    return SHIPSIM_LIMITER_VELOCITY;
  if (!(s.x >= l->min && s.x <= l->max))
    return SHIPSIM_LIMITER_STROKE;
  /* Far from both ends and slow enough: the brake cannot reach them (a bound on its
   * duration, doubled, times the speed it cannot exceed). */
  const double peak = fabs(s.v) + 0.5 * s.a * s.a / J + fabs(s.a) * h;
  const double duration =
      2.0 * ((fabs(s.a) + A) / J + (fabs(s.v) + 0.5 * s.a * s.a / J) / A + A / J) + 10.0 * h;
  if (peak < 0.5 * V && s.x - l->min > V * duration && l->max - s.x > V * duration)
    return 0;
  for (int k = 0; k < l->brake_steps; k++) {
    if (fabs(s.v) <= REST_VELOCITY && fabs(s.a) <= REST_ACCELERATION)
      return 0;
    advance(&s, brake_jerk(s.v, s.a, A, J, h), h);
    if (!(fabs(s.a) <= A))
      return SHIPSIM_LIMITER_ACCELERATION;
    if (!(fabs(s.v) <= V))
      return SHIPSIM_LIMITER_VELOCITY;
    if (!(s.x >= l->min && s.x <= l->max))
      return SHIPSIM_LIMITER_STROKE;
  }
  return SHIPSIM_LIMITER_STROKE; /* not at rest in time: count as unsafe */
}

/* True if the error state (e, ev, ea) can brake to rest without crossing e = 0. */
#define TARGET_TOLERANCE 1e-10
static bool stops_short(const shipsim_motion_limiter *l, kstate e)
{
  const double h = l->h, A = l->max_acceleration, J = l->max_jerk;
  const double side = e.x < 0.0 ? -1.0 : 1.0;
  for (int k = 0; k < l->brake_steps; k++) {
    if (fabs(e.v) <= REST_VELOCITY && fabs(e.a) <= REST_ACCELERATION)
      return true;
    if (side * e.x < -TARGET_TOLERANCE)
      return false;
    advance(&e, brake_jerk(e.v, e.a, A, J, h), h);
  }
  return side * e.x >= -TARGET_TOLERANCE;
}

#define BISECTIONS 24

static unsigned step_third_order(shipsim_motion_limiter *l, double target)
{
  const double h = l->h, A = l->max_acceleration, J = l->max_jerk;
  const kstate s = {l->position, l->velocity, l->acceleration};
  const double xd = l->target, xd1 = l->previous_target, xd2 = l->older_target;
  const double vd = (xd - xd1) / h, ad = (xd - 2.0 * xd1 + xd2) / (h * h);
  const double ad_next = (target - 2.0 * xd + xd1) / (h * h);
  const double vd_next = (target - xd) / h;
  double j = (ad_next - ad) / h + l->k3[0] * (xd - s.x) + l->k3[1] * (vd - s.v) +
             l->k3[2] * (ad - s.a);
  j = fmax(fmax(-J, (-A - s.a) / h), fmin(fmin(J, (A - s.a) / h), j));
  unsigned shaped = 0;

  /* 2. no overshoot of the target */
  kstate n = s;
  advance(&n, j, h);
  kstate e = {n.x - target, n.v - vd_next, n.a - ad_next};
  if (!stops_short(l, e)) {
    const double side = e.x < 0.0 ? -1.0 : 1.0;  /* below the target: brake = -J */
    const double brake = side < 0.0 ? fmax(-J, (-A - s.a) / h) : fmin(J, (A - s.a) / h);
    kstate nb = s;
    advance(&nb, brake, h);
    const kstate eb = {nb.x - target, nb.v - vd_next, nb.a - ad_next};
    if (!stops_short(l, eb)) {
      j = brake;
    } else {
      double good = brake, bad = j;
      for (int it = 0; it < BISECTIONS; it++) {
        const double mid = 0.5 * (good + bad);
        kstate nm = s;
        advance(&nm, mid, h);
        const kstate em = {nm.x - target, nm.v - vd_next, nm.a - ad_next};
        if (stops_short(l, em))
          good = mid;
        else
          bad = mid;
      }
      j = good;
    }
  }

  /* 3. the hard limits */
  n = s;
  advance(&n, j, h);
  const unsigned broken = unsafe(l, n);
  if (broken != 0) {
    shaped = broken;
    const double fallback = brake_jerk(s.v, s.a, A, J, h);
    double good = fallback, bad = j;
    for (int it = 0; it < BISECTIONS; it++) {
      const double mid = 0.5 * (good + bad);
      kstate nm = s;
      advance(&nm, mid, h);
      if (unsafe(l, nm) == 0)
        good = mid;
      else
        bad = mid;
    }
    j = good;
  }
  kstate next = s;
  advance(&next, j, h);
  l->position = next.x;
  l->velocity = next.v;
  l->acceleration = next.a;
  l->older_target = l->previous_target;
  l->previous_target = l->target;
  l->target = target;
  return shaped;
}

/* 3 x 3 helpers for the pole placement. */
static void mat3_mul(const double a[9], const double b[9], double c[9])
{
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 3; k++)
      c[3 * i + k] = a[3 * i] * b[k] + a[3 * i + 1] * b[3 + k] + a[3 * i + 2] * b[6 + k];
}

bool shipsim_motion_limiter_set_jerk(shipsim_motion_limiter *l, double max_jerk)
{
  if (!(max_jerk > 0.0) || !isfinite(max_jerk))
    return false;
  const double h = l->h, A = l->max_acceleration, V = l->max_velocity;
  l->max_jerk = max_jerk;
  /* Ackermann's formula for the three error poles at rho: K = [0 0 1] C^-1 p(Phi),
   * state (x, v, a), Phi = [1 h h^2; 0 1 h; 0 0 1], B = [h^3 h^2 h]. The feedback is
   * gentler than the second-order one so that the jerk stays within bounds in normal
   * tracking: omega <= 2 J / A as well. */
  const double omega = fmin(l->omega, 2.0 * max_jerk / A);
  const double rho = exp(-omega * h);
  const double phi[9] = {1, h, h * h, 0, 1, h, 0, 0, 1};
  double phi2[9], phi3[9], p[9];
  mat3_mul(phi, phi, phi2);
  mat3_mul(phi2, phi, phi3);
  for (int i = 0; i < 9; i++)
    p[i] = phi3[i] - 3.0 * rho * phi2[i] + 3.0 * rho * rho * phi[i] -
           rho * rho * rho * (i % 4 == 0 ? 1.0 : 0.0);
  const double b[3] = {h * h * h, h * h, h};
  double c[9]; /* columns B, Phi B, Phi^2 B */
  for (int i = 0; i < 3; i++) {
    c[3 * i] = b[i];
    c[3 * i + 1] = phi[3 * i] * b[0] + phi[3 * i + 1] * b[1] + phi[3 * i + 2] * b[2];
    c[3 * i + 2] = phi2[3 * i] * b[0] + phi2[3 * i + 1] * b[1] + phi2[3 * i + 2] * b[2];
  }
  /* last row of C^-1: the cofactors of C's last column... solve C^T y = e3 */
  const double det = c[0] * (c[4] * c[8] - c[5] * c[7]) - c[1] * (c[3] * c[8] - c[5] * c[6]) +
                     c[2] * (c[3] * c[7] - c[4] * c[6]);
  if (!(fabs(det) > 0.0))
    return false;
  /* row 3 of inverse: (adj C)[2][*] / det */
  const double r[3] = {(c[3] * c[7] - c[4] * c[6]) / det, -(c[0] * c[7] - c[1] * c[6]) / det,
                       (c[0] * c[4] - c[1] * c[3]) / det};
  for (int k = 0; k < 3; k++)
    l->k3[k] = r[0] * p[k] + r[1] * p[3 + k] + r[2] * p[6 + k];
  const double stop = (V / A + 2.0 * A / max_jerk) * 4.0;
  l->brake_steps = (int)ceil(stop / h) + 100;
  return true;
}
