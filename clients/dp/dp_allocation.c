/*
 * dp_allocation.c — thrust allocation with azimuth rate limits, forbidden zones and
 * yaw-first saturation (shipsim/dp_allocation.h).
 *
 * Thruster j at (x_j, y_j) giving thrust T_j in direction alpha_j adds to
 *   tau = sum_j T_j [cos a_j, sin a_j, x_j sin a_j - y_j cos a_j]^T      (N = x F_y - y F_x)
 * (Fossen 2021, sec. 11.2.1, eq. 11.17: tau = T(alpha) K u). Tunnels have a = 90 deg and
 * T in [T_min, T_max]; shaft propellers a = 0; azimuths T in [0, T_max] at any a.
 *
 * Three stages each time (the "extended thrust" formulation, Fossen 2021 sec. 11.2.2,
 * Sordalen 1997, followed by a rate-limited angle and a fixed-angle re-solve):
 *  1. Extended: an azimuth becomes two forces, f_a along the direction it points now and
 *     f_c across it, with f_a^2 + f_c^2 <= T_max^2, so tau = B f is linear. Solve
 *        min  sum_j p_j (f_a,j^2 + (1 + c) f_c,j^2) / T_max,j^2
 *        s.t. B f = tau, bounds, discs
 *     The quadratic cost matches the actuator-disc power P_j = T^1.5 / sqrt(2 rho A_j) at
 *     full thrust (p_j = P_max,j), so the cheaper thruster per newton works harder; the
 *     extra c = 10 on the force across is the cost of turning (f_c ~ T sin(delta alpha),
 *     the convex form of Johansen's (alpha - alpha_0)^T Omega (alpha - alpha_0) term):
 *     without it a lightly loaded azimuth chases every wiggle of the demand's direction
 *     and, slower than the wiggles, leaves the tunnels to fight each other.
 *  2. Angles: a_j* = a_now + atan2(f_c, f_a) (kept where |f| is negligible), moved out of the
 *     forbidden zones in force (to the nearer edge; a zone is lifted while the thruster it
 *     protects is out), and turned from where the azimuth points now
 *     by at most max_rate dt, the short way unless that way crosses a forbidden zone.
 *  3. Thrusts at those angles: the same problem with every direction fixed (linear in T),
 *     so what is ordered is what the thrusters give while they turn. If meeting the demand
 *     exactly at those angles costs more than 4 times the power of stage 1 (the tunnels,
 *     2 m apart, would fight each other to fake a moment the azimuths do not give yet),
 *     the demand is met in the least-squares sense instead for the moment:
 *        min sum p_j u_j^2 + 300 (s_X^2 + s_Y^2) + 30000 s_N^2    (scaled units)
 *     a small, brief shortfall while the azimuths turn, reported in `shortfall` but not as
 *     saturation.
 * When B f = tau cannot be met (stage 1 or 3), it is solved again in order of priority
 * (a lexicographic solution, not one weighted sum), with s = B f - tau:
 *   B1  s_N = 0 (hard):  min sum_j p_j u_j^2 + q (s_X^2 + s_Y^2)     (q = 1000 max p_j)
 *   B2  if the yaw moment itself is beyond reach: s_X, s_Y almost free, min q s_N^2, which
 *       finds the largest yaw moment there is; then B1 with that moment.
 * The yaw moment is given up last, since losing heading swings the whole hull through the
 * weather and the forces with it (the priority of Johansen & Fossen, "Control allocation
 * — a survey", Automatica 49(5), 2013, sec. 2.4). Surge and sway share the rest in the
 * least-squares sense.
 * Two flags tell of a shortfall of more than 1 % of the capacity in a DOF: `saturated`
 * when stage 1 or stage 3 could not meet the demand — including azimuths still turning
 * that cannot give it at their present angles — for the controller's anti-windup;
 * `capacity_saturated` only when stage 1, the azimuths free to point anywhere, could not
 * (the thrusters' capacity is exceeded), for the operator's saturation warning.
 * Forces are scaled by the total available thrust F (yaw by F L) and thrusts by T_max, so
 * the problem is well conditioned.
 *
 * Solver: NLopt's SLSQP (Kraft 1988; Debian libnlopt-dev), a sequential quadratic
 * programming method that takes the quadratic cost, the linear equalities and the disc
 * inequalities as they are. A problem has at most 2 n variables (n thrusters).
 */
#include "shipsim/dp_allocation.h"

#include <math.h>
#include <nlopt.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define MAX_VARS (2 * SHIPSIM_DP_MAX_THRUSTERS)
#define MAX_DISCS SHIPSIM_DP_MAX_THRUSTERS
#define SHORTFALL_WEIGHT 1.0e3
#define SHORTFALL_FREE 1.0e-6
#define DISC_START 0.1
#define TURNING_COST 10.0
#define FIGHT_RATIO 4.0
#define FIGHT_FLOOR 1e4   /* W */
#define TURNING_SHORTFALL 300.0
#define FEASIBLE_RESIDUAL 1e-7
#define NEGLIGIBLE_FORCE 1e-3
#define RHO 1025.0
#define ASSUMED_KT0 0.5

typedef struct problem {
  unsigned n;                      /* variables (slack last when `slack`) */
  double weight[MAX_VARS];
  double lower[MAX_VARS], upper[MAX_VARS];
  double b[3][MAX_VARS];           /* scaled B */
  double tau[3];                   /* scaled demand */
  unsigned disc_count;
  unsigned disc[MAX_DISCS][2];
  double soft[3];                  /* > 0: row k in the cost with this weight; 0: hard */
  double cost_scale;               /* the cost is divided by this (SLSQP likes it O(1)) */
  double power[MAX_VARS];          /* P_max of the thruster of each variable, W */
} problem;

static double row_residual(const problem *p, unsigned k, const double *x)
{
  double r = -p->tau[k];
  for (unsigned i = 0; i < p->n; i++)
    r += p->b[k][i] * x[i];
  return r;
}

/* sum_i w_i x_i^2 + sum_k soft_k (B_k x - tau_k)^2 */
static double objective(unsigned n, const double *x, double *grad, void *data)
{
  const problem *p = data;
  double f = 0.0;
  for (unsigned i = 0; i < n; i++) {
    f += p->weight[i] * x[i] * x[i];
    if (grad != NULL)
      grad[i] = 2.0 * p->weight[i] * x[i];
  }
  for (unsigned k = 0; k < 3; k++) {
    if (!(p->soft[k] > 0.0))
      continue;
    const double r = row_residual(p, k, x);
    f += p->soft[k] * r * r;
    if (grad != NULL)
      for (unsigned i = 0; i < n; i++)
        grad[i] += 2.0 * p->soft[k] * r * p->b[k][i];
  }
  if (grad != NULL)
    for (unsigned i = 0; i < n; i++)
      grad[i] /= p->cost_scale;
  return f / p->cost_scale;
}

/* The hard rows (soft_k = 0), in order. */
static void equality(unsigned m, double *result, unsigned n, const double *x, double *grad,
                     void *data)
{
  const problem *p = data;
  unsigned row = 0;
  for (unsigned k = 0; k < 3 && row < m; k++) {
    if (p->soft[k] > 0.0)
      continue;
    result[row] = row_residual(p, k, x);
    if (grad != NULL)
      for (unsigned i = 0; i < n; i++)
        grad[row * n + i] = p->b[k][i];
    row++;
  }
}

typedef struct disc_data {
  const problem *p;
  unsigned index;
} disc_data;

static double disc(unsigned n, const double *x, double *grad, void *data)
{
  const disc_data *d = data;
  const unsigned a = d->p->disc[d->index][0], b = d->p->disc[d->index][1];
  if (grad != NULL) {
    memset(grad, 0, n * sizeof *grad);
    grad[a] = 2.0 * x[a];
    grad[b] = 2.0 * x[b];
  }
  return x[a] * x[a] + x[b] * x[b] - 1.0;
}

/* Solve p from the start in x. Returns NLopt's result; x holds the solution. */
static int solve(const problem *p, double *x)
{
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, p->n);
  if (opt == NULL)
    return NLOPT_OUT_OF_MEMORY;
  disc_data discs[MAX_DISCS];
  const double tol[3] = {1e-12, 1e-12, 1e-12};
  nlopt_set_min_objective(opt, objective, (void *)p);
  nlopt_set_lower_bounds(opt, p->lower);
  nlopt_set_upper_bounds(opt, p->upper);
  unsigned hard = 0;
  for (unsigned k = 0; k < 3; k++)
    hard += p->soft[k] > 0.0 ? 0u : 1u;
  if (hard > 0)
    nlopt_add_equality_mconstraint(opt, hard, equality, (void *)p, tol);
  for (unsigned k = 0; k < p->disc_count; k++) {
    discs[k].p = p;
    discs[k].index = k;
    nlopt_add_inequality_constraint(opt, disc, &discs[k], 1e-12);
  }
  nlopt_set_ftol_rel(opt, 1e-12);
  nlopt_set_xtol_abs1(opt, 1e-10);
  nlopt_set_maxeval(opt, 400);
  problem *scaled = (problem *)p;
  scaled->cost_scale = 1.0;
  const double start = objective(p->n, x, NULL, scaled);
  scaled->cost_scale = start > 1.0 ? start : 1.0;
  double value = 0.0;
  nlopt_result r = nlopt_optimize(opt, x, &value);
  nlopt_destroy(opt);
  /* SLSQP ends "roundoff limited" when it cannot improve at the last digits: the point is
   * the optimum if it meets the constraints, which the caller checks. */
  if (r == NLOPT_ROUNDOFF_LIMITED)
    r = NLOPT_SUCCESS;
  return (int)r;
}

/* The largest violation of the hard rows. */
static double residual(const problem *p, const double *x)
{
  double worst = 0.0;
  for (unsigned k = 0; k < 3; k++)
    if (!(p->soft[k] > 0.0) && fabs(row_residual(p, k, x)) > worst)
      worst = fabs(row_residual(p, k, x));
  return worst;
}

/* The yaw moment of the thrusters. */
static double yaw_of(const problem *p, const double *x)
{
  return row_residual(p, 2, x) + p->tau[2];
}

static void set_soft(problem *p, double x, double y, double n)
{
  p->soft[0] = x;
  p->soft[1] = y;
  p->soft[2] = n;
}

/* Divide the power weights by the largest: the cost is then O(1) near the optimum, which
 * the identity SLSQP starts its Hessian estimate from expects. */
static void normalise_weights(problem *p)
{
  double most = 0.0;
  for (unsigned i = 0; i < p->n; i++)
    if (p->weight[i] > most)
      most = p->weight[i];
  for (unsigned i = 0; i < p->n; i++)
    p->weight[i] = most > 0.0 ? p->weight[i] / most : 1.0;
}

static bool solve3(const double a[9], const double b[3], double x[3])
{
  const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                     a[2] * (a[3] * a[7] - a[4] * a[6]);
  if (fabs(det) < 1e-300)
    return false;
  for (int c = 0; c < 3; c++) {
    double m[9];
    memcpy(m, a, sizeof m);
    for (int r = 0; r < 3; r++)
      m[3 * r + c] = b[r];
    x[c] = (m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
            m[2] * (m[3] * m[7] - m[4] * m[6])) / det;
  }
  return true;
}

/*
 * The least-power solution without bounds, x = W^-1 B^T (B W^-1 B^T)^-1 tau (the
 * weighted pseudo-inverse, Fossen 2021 eq. 11.36). If it is within every bound and disc
 * it is the answer (returns true); otherwise x is it pulled into the bounds and discs, a
 * start for SLSQP near the answer.
 */
static bool warm_start(const problem *p, double *x)
{
  double a[9] = {0}, lambda[3] = {0};
  for (unsigned r = 0; r < 3; r++)
    for (unsigned c = 0; c < 3; c++)
      for (unsigned i = 0; i < p->n; i++)
        a[3 * r + c] += p->b[r][i] * p->b[c][i] / p->weight[i];
  const bool ok = solve3(a, p->tau, lambda);
  bool inside = ok;
  for (unsigned i = 0; i < p->n; i++) {
    x[i] = ok ? (p->b[0][i] * lambda[0] + p->b[1][i] * lambda[1] + p->b[2][i] * lambda[2]) /
                    p->weight[i]
              : 0.0;
    if (x[i] < p->lower[i] - 1e-12 || x[i] > p->upper[i] + 1e-12) {
      inside = false;
      x[i] = x[i] < p->lower[i] ? p->lower[i] : p->upper[i];
    }
  }
  for (unsigned k = 0; k < p->disc_count; k++) {
    double *u = &x[p->disc[k][0]], *v = &x[p->disc[k][1]];
    const double r = hypot(*u, *v);
    if (r > 1.0) {
      inside = false;
      *u /= r;
      *v /= r;
    }
  }
  if (inside)
    return true;
  for (unsigned k = 0; k < p->disc_count; k++) /* off the centre, where a disc's gradient vanishes */
    if (hypot(x[p->disc[k][0]], x[p->disc[k][1]]) < DISC_START)
      x[p->disc[k][0]] += DISC_START;
  return false;
}

/*
 * Solve exactly if possible; else in order of priority (yaw first):
 *   B1  yaw hard, surge and sway in the cost (least squares on what cannot be given);
 *   B2  if even the yaw moment is beyond reach: surge and sway free, the yaw shortfall in
 *       the cost, which gives the largest yaw moment there is; then B1 with that moment.
 * If the solver gives up, a weighted least squares, and failing that the warm start pulled
 * into the bounds. Returns NLopt's result (> 0); *saturated tells whether the demand was
 * cut.
 */
static int solve_with_priority(problem *p, double *x, bool *saturated)
{
  set_soft(p, 0.0, 0.0, 0.0);
  normalise_weights(p);
  *saturated = false;
  double start[MAX_VARS];
  if (warm_start(p, start)) {
    memcpy(x, start, p->n * sizeof *x);
    return NLOPT_SUCCESS;
  }
  memcpy(x, start, p->n * sizeof *x);
  int r = solve(p, x);
  if (r > 0 && residual(p, x) < FEASIBLE_RESIDUAL)
    return r;
  *saturated = true;
  set_soft(p, SHORTFALL_WEIGHT, SHORTFALL_WEIGHT, 0.0);
  memcpy(x, start, p->n * sizeof *x);
  r = solve(p, x);
  if (r > 0 && residual(p, x) < FEASIBLE_RESIDUAL)
    return r;
  const double wanted = p->tau[2];
  set_soft(p, SHORTFALL_FREE, SHORTFALL_FREE, SHORTFALL_WEIGHT);
  memcpy(x, start, p->n * sizeof *x);
  r = solve(p, x);
  if (r <= 0) {
    /* the solver gave up (it can at the corners of the feasible set): a weighted least
     * squares with yaw 100 times dearer, and failing that the warm start pulled into the
     * bounds; the allocation always has an answer */
    p->tau[2] = wanted;
    set_soft(p, SHORTFALL_WEIGHT, SHORTFALL_WEIGHT, 100.0 * SHORTFALL_WEIGHT);
    memcpy(x, start, p->n * sizeof *x);
    r = solve(p, x);
    if (r <= 0)
      memcpy(x, start, p->n * sizeof *x);
    return NLOPT_SUCCESS;
  }
  double most[MAX_VARS];
  memcpy(most, x, p->n * sizeof *x);
  p->tau[2] = yaw_of(p, x) * (1.0 - 1e-4);
  set_soft(p, SHORTFALL_WEIGHT, SHORTFALL_WEIGHT, 0.0);
  int r1 = solve(p, x);
  if (!(r1 > 0 && residual(p, x) < 1e-5)) {
    /* at the very edge the equality can defeat the solver: keep the largest moment */
    memcpy(x, most, p->n * sizeof *x);
    r1 = r;
  }
  p->tau[2] = wanted;
  return r1;
}

/* The power (W, quadratic model) of a solution: sum P_max,j |u_j|^2. */
static double power_cost(const problem *p, const double *x)
{
  double f = 0.0;
  for (unsigned i = 0; i < p->n; i++)
    f += p->power[i] * x[i] * x[i];
  return f;
}


static bool full_circle(const shipsim_dp_thruster *t)
{
  return t->max_azimuth - t->min_azimuth >= 2.0 * SHIPSIM_PI - 1e-9;
}

/* Power weight p_j: actuator-disc power at full thrust, the diameter estimated from K. */
static double power_weight(const shipsim_dp_thruster *t)
{
  double d4 = 3600.0 * t->thrust_coefficient / (RHO * ASSUMED_KT0);
  double area = SHIPSIM_PI / 4.0 * sqrt(d4 > 0.0 ? d4 : 1.0);
  return pow(t->max_thrust, 1.5) / sqrt(2.0 * RHO * area);
}

/* Does turning from a by delta (signed) pass through a forbidden zone? */
static bool path_blocked(const shipsim_dp_model *m, unsigned i, double a, double delta)
{
  const int steps = (int)ceil(fabs(delta) / (SHIPSIM_PI / 180.0)) + 1;
  for (int k = 1; k <= steps; k++)
    if (shipsim_dp_in_active_zone(m, i, a + delta * (double)k / (double)steps))
      return true;
  return false;
}

/* Out of a forbidden zone: to the nearer edge. */
static double out_of_zone(const shipsim_dp_model *m, unsigned i, double a)
{
  const shipsim_dp_thruster *t = &m->thrusters[i];
  for (unsigned z = 0; z < t->zone_count; z++) {
    const int other = t->zones[z].protects;
    if (other >= 0 && (unsigned)other < m->thruster_count && !m->thrusters[other].available)
      continue;
    double width = fmod(t->zones[z].to - t->zones[z].from + 4.0 * SHIPSIM_PI, 2.0 * SHIPSIM_PI);
    double into = fmod(a - t->zones[z].from + 4.0 * SHIPSIM_PI, 2.0 * SHIPSIM_PI);
    if (into < width)
      return into < width / 2.0 ? t->zones[z].from - 1e-6 : t->zones[z].to + 1e-6;
  }
  return a;
}

static double turn(const shipsim_dp_model *m, unsigned i, double now, double wanted, double dt)
{
  const shipsim_dp_thruster *t = &m->thrusters[i];
  const double step = t->max_azimuth_rate * dt;
  if (!full_circle(t)) {
    wanted = wanted < t->min_azimuth ? t->min_azimuth : (wanted > t->max_azimuth ? t->max_azimuth : wanted);
    double d = wanted - now;
    return now + (d > step ? step : (d < -step ? -step : d));
  }
  wanted = out_of_zone(m, i, wanted);
  double d = shipsim_wrap_pi(wanted - now);
  if (path_blocked(m, i, now, d)) {
    double other = d > 0.0 ? d - 2.0 * SHIPSIM_PI : d + 2.0 * SHIPSIM_PI;
    if (path_blocked(m, i, now, other))
      return now;
    d = other;
  }
  d = d > step ? step : (d < -step ? -step : d);
  return shipsim_wrap_pi(now + d);
}

void shipsim_dp_capacity(const shipsim_dp_model *m, double capacity[3])
{
  capacity[0] = capacity[1] = capacity[2] = 0.0;
  for (unsigned j = 0; j < m->thruster_count; j++) {
    const shipsim_dp_thruster *t = &m->thrusters[j];
    if (!t->available)
      continue;
    const double big = fmax(t->max_thrust, -t->min_thrust);
    switch (t->kind) {
    case SHIPSIM_DP_TUNNEL:
      capacity[1] += big;
      capacity[2] += big * fabs(t->x);
      break;
    case SHIPSIM_DP_FIXED:
      capacity[0] += big;
      capacity[2] += big * fabs(t->y);
      break;
    case SHIPSIM_DP_AZIMUTH:
      capacity[0] += big;
      capacity[1] += big;
      capacity[2] += big * hypot(t->x, t->y);
      break;
    }
  }
}

/* The scaled column of thruster t for a thrust direction a, and its scales. */
static void column(const shipsim_dp_thruster *t, double a, const double scale[3], double out[3])
{
  out[0] = t->max_thrust * cos(a) / scale[0];
  out[1] = t->max_thrust * sin(a) / scale[1];
  out[2] = t->max_thrust * (t->x * sin(a) - t->y * cos(a)) / scale[2];
}

int shipsim_dp_allocate(const shipsim_dp_model *m, const double tau[3],
                        const double azimuth_now[], double dt, shipsim_dp_allocation *out)
{
  memset(out, 0, sizeof *out);
  double total = 0.0;
  for (unsigned j = 0; j < m->thruster_count; j++) {
    out->azimuth[j] = m->thrusters[j].kind == SHIPSIM_DP_AZIMUTH ? azimuth_now[j]
                      : m->thrusters[j].kind == SHIPSIM_DP_TUNNEL ? SHIPSIM_PI / 2.0 : 0.0;
    if (m->thrusters[j].available)
      total += m->thrusters[j].max_thrust;
  }
  if (!(total > 0.0)) {
    memcpy(out->shortfall, tau, sizeof out->shortfall);
    out->saturated = out->capacity_saturated = true;
    return SHIPSIM_OK;
  }
  const double scale[3] = {total, total, total * (m->length > 0.0 ? m->length : 1.0)};

  /* stage 1: extended thrust */
  problem p;
  memset(&p, 0, sizeof p);
  unsigned var_of[SHIPSIM_DP_MAX_THRUSTERS];
  for (unsigned j = 0; j < m->thruster_count; j++) {
    const shipsim_dp_thruster *t = &m->thrusters[j];
    if (!t->available)
      continue;
    var_of[j] = p.n;
    const double w = power_weight(t);
    if (t->kind == SHIPSIM_DP_AZIMUTH) {
      double cx[3], cy[3];
      /* the two forces along and across where the azimuth points now; turning costs */
      column(t, azimuth_now[j], scale, cx);
      column(t, azimuth_now[j] + SHIPSIM_PI / 2.0, scale, cy);
      for (unsigned k = 0; k < 3; k++) {
        p.b[k][p.n] = cx[k];
        p.b[k][p.n + 1] = cy[k];
      }
      p.weight[p.n] = w;
      p.weight[p.n + 1] = w * (1.0 + TURNING_COST);
      p.power[p.n] = p.power[p.n + 1] = w;
      p.lower[p.n] = p.lower[p.n + 1] = -1.0;
      p.upper[p.n] = p.upper[p.n + 1] = 1.0;
      p.disc[p.disc_count][0] = p.n;
      p.disc[p.disc_count][1] = p.n + 1;
      p.disc_count++;
      p.n += 2;
    } else {
      double c[3];
      column(t, t->kind == SHIPSIM_DP_TUNNEL ? SHIPSIM_PI / 2.0 : 0.0, scale, c);
      for (unsigned k = 0; k < 3; k++)
        p.b[k][p.n] = c[k];
      p.weight[p.n] = w;
      p.power[p.n] = w;
      p.lower[p.n] = t->min_thrust / t->max_thrust;
      p.upper[p.n] = 1.0;
      p.n += 1;
    }
  }
  for (unsigned k = 0; k < 3; k++)
    p.tau[k] = tau[k] / scale[k];
  double x[MAX_VARS];
  bool saturated = false;
  int r = solve_with_priority(&p, x, &saturated);
  if (r < 0)
    goto failed;
  const double stage1_cost = power_cost(&p, x);
  double capacity[3];
  shipsim_dp_capacity(m, capacity);
  /* beyond capacity: stage 1, with every azimuth free to point anywhere, falls short by
   * more than 1 % of the capacity in a DOF */
  bool beyond_capacity = false;
  for (unsigned k = 0; k < 3 && saturated; k++)
    if (fabs(row_residual(&p, k, x) * scale[k]) > 0.01 * capacity[k])
      beyond_capacity = true;

  /* stage 2: angles */
  for (unsigned j = 0; j < m->thruster_count; j++) {
    const shipsim_dp_thruster *t = &m->thrusters[j];
    if (!t->available || t->kind != SHIPSIM_DP_AZIMUTH)
      continue;
    const double along = x[var_of[j]], across = x[var_of[j] + 1];
    const double wanted = hypot(along, across) > NEGLIGIBLE_FORCE
                              ? azimuth_now[j] + atan2(across, along) : azimuth_now[j];
    out->azimuth[j] = turn(m, j, azimuth_now[j], wanted, dt);
  }

  /* stage 3: thrusts at those angles */
  problem q;
  memset(&q, 0, sizeof q);
  unsigned fixed_var[SHIPSIM_DP_MAX_THRUSTERS];
  for (unsigned j = 0; j < m->thruster_count; j++) {
    const shipsim_dp_thruster *t = &m->thrusters[j];
    if (!t->available)
      continue;
    fixed_var[j] = q.n;
    double c[3];
    column(t, out->azimuth[j], scale, c);
    for (unsigned k = 0; k < 3; k++)
      q.b[k][q.n] = c[k];
    q.weight[q.n] = q.power[q.n] = power_weight(t);
    q.lower[q.n] = t->min_thrust / t->max_thrust;
    q.upper[q.n] = 1.0;
    q.n++;
  }
  memcpy(q.tau, p.tau, sizeof q.tau);
  bool short_of_capacity = false;
  r = solve_with_priority(&q, x, &short_of_capacity);
  if (r < 0)
    goto failed;
  /* While the azimuths are still turning the exact answer at their present angles can be
   * absurd: the two bow tunnels, 2 m apart, fighting each other with hundreds of kN to
   * fake the moment the azimuths do not yet give. Then give a little less of the demand
   * for the moment (yaw kept 100 times more dearly than surge and sway) instead. */
  if (!short_of_capacity && power_cost(&q, x) > FIGHT_RATIO * stage1_cost + FIGHT_FLOOR) {
    double y[MAX_VARS];
    memcpy(y, x, q.n * sizeof *y);
    set_soft(&q, TURNING_SHORTFALL, TURNING_SHORTFALL, 100.0 * TURNING_SHORTFALL);
    if (solve(&q, y) > 0)
      memcpy(x, y, q.n * sizeof *x);
  }
  saturated = saturated || short_of_capacity;
  out->solver_status = r;
  for (unsigned j = 0; j < m->thruster_count; j++) {
    const shipsim_dp_thruster *t = &m->thrusters[j];
    if (!t->available)
      continue;
    double u = x[fixed_var[j]];
    u = u < q.lower[fixed_var[j]] ? q.lower[fixed_var[j]] : (u > 1.0 ? 1.0 : u);
    out->thrust[j] = u * t->max_thrust;
    out->rpm[j] = shipsim_dp_thrust_to_rpm(t, out->thrust[j]);
    const double a = out->azimuth[j];
    out->achieved[0] += out->thrust[j] * cos(a);
    out->achieved[1] += out->thrust[j] * sin(a);
    out->achieved[2] += out->thrust[j] * (t->x * sin(a) - t->y * cos(a));
  }
  for (unsigned k = 0; k < 3; k++) {
    out->shortfall[k] = tau[k] - out->achieved[k];
    if (saturated && fabs(out->shortfall[k]) > 0.01 * capacity[k])
      out->saturated = true;
  }
  /* saturated is also set while the azimuths turn (stage 3 short at the angles they have
   * reached), which the anti-windup must know of but is no shortage of thrust;
   * capacity_saturated only when the thrusters could not give the demand however they
   * pointed */
  out->capacity_saturated = out->saturated && beyond_capacity;
  return SHIPSIM_OK;

failed:
  for (unsigned j = 0; j < m->thruster_count; j++) {
    out->thrust[j] = 0.0;
    out->rpm[j] = 0.0;
  }
  memcpy(out->shortfall, tau, sizeof out->shortfall);
  /* nothing is ordered: the demand is not given at all, which the operator must see */
  out->saturated = out->capacity_saturated = true;
  out->solver_status = r;
  return SHIPSIM_E_SOLVER;
}
