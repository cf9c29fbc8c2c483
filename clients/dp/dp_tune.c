/*
 * dp_tune.c — `shipsim-dp tune`: controller and reference-model gains chosen by a genetic
 * algorithm over a set of weather cases, on the in-process simulation (dp_trials.h: the
 * core physics, the server's sensor models and the console's own code; no DDS).
 *
 * Genome (6 genes, each coded in [0, 1], frequencies on a log scale):
 *   controller omega surge/sway [0.03, 0.3] rad/s, omega yaw [0.05, 0.6] rad/s,
 *   zeta [0.6, 1.5], integral ratio [0.02, 0.3],
 *   reference omega position [0.02, 0.4] rad/s, reference omega heading [0.02, 0.4] rad/s.
 * Cases (the core's weather, heading 000): Hs 2.5 m JONSWAP, 12 m/s wind with NORSOK gusts
 * and 0.5 m/s current from ahead; the same from 045; a 0.3 m/s beam current in calm air.
 * Fitness (lower is better), summed over the cases, of a 10 m position step and a 10 deg
 * heading step from station keeping (each observed for `duration` s):
 *   J = (T_s,pos + T_s,hdg) / 100 s + 10 (overshoot_pos + overshoot_hdg)
 *   with an unsettled step counted as 2 x duration, plus, for robustness, the footprint
 *   p95 (m) of the head case keeping station for `duration` s after the largest thruster
 *   fails (gains tuned on steps alone came out unstable with a thruster gone).
 * The GA (Holland 1975; Goldberg 1989, "Genetic Algorithms in Search, Optimization and
 * Machine Learning"): binary tournament selection, BLX-0.3 blend crossover (Eshelman &
 * Schaffer 1993), Gaussian mutation (sigma 0.1, probability 0.3 per gene), two elites;
 * the first individual is the starting tuning, so the result is never worse than it.
 * Seeded (--seed): the same command gives the same gains.
 *
 * The starting tuning is the MSS DP demo's (Fossen's MSS toolbox, REFERENCE.md): omega_n =
 * 0.1 diag(1, 1, 3) rad/s, zeta = 1, a setpoint filter of 30 s (reference omega 1/30
 * rad/s), integral ratio 0.1 — the "hand-tuned" controller of the comparison.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "client_options.h"
#include "dp_commands.h"
#include "dp_trials.h"
#include "shipsim/config.h"
#include "shipsim/measure.h"
#include "shipsim/scalar_math.h"
#include "shipsim/sensor_random.h"

#define PROGRAM "shipsim-dp tune"
#define GENES 6
#define MAX_POPULATION 64
#define CASES 3
#define WARMUP 60.0
#define ELITES 2

static const char usage[] =
    "usage: shipsim-dp tune [--vessel NAME|FILE] [--population N] [--generations N]\n"
    "                       [--duration S] [--seed N] [--json]\n"
    "Chooses controller and reference-model gains with a genetic algorithm over three\n"
    "weather cases, in-process (no DDS), and reports settle time and overshoot of a 10 m\n"
    "position step and a 10 deg heading step before (the MSS DP demo tuning) and after,\n"
    "the footprint after losing the largest thruster, and the time the tuning took.\n"
    "Exit 0, 1 (a run failed), 2 (bad usage).\n";

typedef struct gene_range {
  double low, high;
  bool log_scale;
} gene_range;

static const gene_range ranges[GENES] = {
    {0.03, 0.3, true}, {0.05, 0.6, true}, {0.6, 1.5, false},
    {0.02, 0.3, false}, {0.02, 0.4, true}, {0.02, 0.4, true}};

typedef struct weather_case {
  const char *name;
  shipsim_dp_weather weather;
  double heading_deg;
} weather_case;

static const weather_case cases[CASES] = {
    {"head: Hs 2.5 m, wind 12 m/s, current 0.5 m/s from 000",
     {.hs = 2.5, .wind_speed = 12.0, .current_speed = 0.5, .direction = 0.0, .gusts = true}, 0.0},
    {"bow quarter: Hs 2.5 m, wind 12 m/s, current 0.5 m/s from 045",
     {.hs = 2.5, .wind_speed = 12.0, .current_speed = 0.5, .direction = 45.0 * SHIPSIM_DEG,
      .gusts = true}, 0.0},
    {"beam current: calm, current 0.3 m/s from 090",
     {.wind_speed = 0.0, .current_speed = 0.3, .direction = 90.0 * SHIPSIM_DEG}, 0.0}};

static double decode(int g, double x)
{
  const gene_range *r = &ranges[g];
  x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
  return r->log_scale ? r->low * pow(r->high / r->low, x) : r->low + x * (r->high - r->low);
}

static double encode(int g, double v)
{
  const gene_range *r = &ranges[g];
  return r->log_scale ? log(v / r->low) / log(r->high / r->low) : (v - r->low) / (r->high - r->low);
}

static void to_gains(const double genome[GENES], shipsim_dp_controller_gains *gains,
                     shipsim_dp_reference_limits *reference)
{
  shipsim_dp_controller_gains_default(gains);
  shipsim_dp_reference_limits_default(reference);
  gains->omega[0] = gains->omega[1] = decode(0, genome[0]);
  gains->omega[2] = decode(1, genome[1]);
  gains->zeta[0] = gains->zeta[1] = gains->zeta[2] = decode(2, genome[2]);
  gains->integral_ratio = decode(3, genome[3]);
  reference->omega[0] = reference->omega[1] = decode(4, genome[4]);
  reference->omega[2] = decode(5, genome[5]);
}

typedef struct case_result {
  shipsim_dp_step_result position, heading;
  double loss_footprint;   /* [0] only: footprint p95 after losing the largest thruster */
} case_result;

typedef struct tuner {
  const shipsim_vessel_config *vessel;
  int largest;              /* the thruster with the most thrust */
  double duration;
  uint64_t seed;
  unsigned evaluations;
} tuner;

static double settle_cost(const tuner *t, double settle)
{
  return isfinite(settle) ? settle : 2.0 * t->duration;
}

/* J of a genome; results per case into out (may be NULL). Returns INFINITY on failure. */
static double evaluate(tuner *t, const double genome[GENES], case_result out[CASES])
{
  shipsim_dp_controller_gains gains;
  shipsim_dp_reference_limits reference;
  to_gains(genome, &gains, &reference);
  double j = 0.0;
  char error[256];
  for (int k = 0; k < CASES; k++) {
    shipsim_dp_sim_options o = {.vessel = t->vessel, .weather = cases[k].weather,
                                .heading = cases[k].heading_deg * SHIPSIM_DEG,
                                .seed = t->seed + (uint64_t)k,
                                .gains = &gains, .reference = &reference,
                                .wind_feedforward = true};
    case_result r;
    if (shipsim_dp_trial_step(&o, SHIPSIM_DP_STEP_POSITION, 10.0, WARMUP, t->duration,
                              &r.position, error, sizeof error) != SHIPSIM_OK ||
        shipsim_dp_trial_step(&o, SHIPSIM_DP_STEP_HEADING, 10.0 * SHIPSIM_DEG, WARMUP, t->duration,
                              &r.heading, error, sizeof error) != SHIPSIM_OK)
      return INFINITY;
    j += (settle_cost(t, r.position.settle_time) + settle_cost(t, r.heading.settle_time)) / 100.0 +
         10.0 * (r.position.overshoot + r.heading.overshoot);
    if (out != NULL)
      out[k] = r;
  }
  /* robustness: the head case again, keeping station after the largest thruster is lost */
  shipsim_dp_sim_options o = {.vessel = t->vessel, .weather = cases[0].weather,
                              .heading = cases[0].heading_deg * SHIPSIM_DEG, .seed = t->seed,
                              .gains = &gains, .reference = &reference,
                              .wind_feedforward = true};
  shipsim_dp_keeping_result keep;
  if (shipsim_dp_trial_keeping(&o, WARMUP, t->duration, t->largest, &keep, error,
                               sizeof error) != SHIPSIM_OK)
    return INFINITY;
  j += keep.footprint_p95;
  if (out != NULL)
    out[0].loss_footprint = keep.footprint_p95;
  t->evaluations++;
  return j;
}

static void print_results(const char *title, const double genome[GENES], double j,
                          const case_result r[CASES], bool json)
{
  shipsim_dp_controller_gains g;
  shipsim_dp_reference_limits ref;
  to_gains(genome, &g, &ref);
  if (json) {
    printf("\"%s\": {\"fitness\": %.4f, \"omega\": [%.4f, %.4f, %.4f], \"zeta\": %.4f, "
           "\"integral_ratio\": %.4f, \"reference_omega\": [%.4f, %.4f], \"cases\": [",
           title, j, g.omega[0], g.omega[1], g.omega[2], g.zeta[0], g.integral_ratio,
           ref.omega[0], ref.omega[2]);
    for (int k = 0; k < CASES; k++)
      printf("%s{\"case\": \"%s\", \"position_settle_s\": %.1f, \"position_overshoot_pct\": %.2f, "
             "\"heading_settle_s\": %.1f, \"heading_overshoot_pct\": %.2f}",
             k > 0 ? ", " : "", cases[k].name, r[k].position.settle_time,
             100.0 * r[k].position.overshoot, r[k].heading.settle_time,
             100.0 * r[k].heading.overshoot);
    printf("], \"footprint_after_loss_m\": %.3f}", r[0].loss_footprint);
    return;
  }
  printf("%s: fitness %.3f\n  --omega %.4f,%.4f,%.4f --zeta %.3f --integral-ratio %.4f "
         "--reference-omega %.4f,%.4f\n",
         title, j, g.omega[0], g.omega[1], g.omega[2], g.zeta[0], g.integral_ratio, ref.omega[0],
         ref.omega[2]);
  printf("  head case, largest thruster lost: footprint p95 %.2f m\n", r[0].loss_footprint);
  for (int k = 0; k < CASES; k++)
    printf("  %-54s 10 m step: settle %6.1f s, overshoot %5.2f %%   10 deg step: settle %6.1f s, "
           "overshoot %5.2f %%\n",
           cases[k].name, r[k].position.settle_time, 100.0 * r[k].position.overshoot,
           r[k].heading.settle_time, 100.0 * r[k].heading.overshoot);
}

int shipsim_dp_tune_main(int argc, char **argv)
{
  shipsim_dp_run_options run;
  shipsim_dp_run_options_init(&run);
  long population = 16, generations = 10;
  double duration = 250.0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (shipsim_dp_run_option(PROGRAM, usage, argc, argv, &i, &run)) {
      continue;
    } else if (strcmp(a, "--population") == 0) {
      population = shipsim_parse_long(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 4, MAX_POPULATION);
    } else if (strcmp(a, "--generations") == 0) {
      generations = shipsim_parse_long(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 0, 1000);
    } else if (strcmp(a, "--duration") == 0) {
      duration = shipsim_parse_double(PROGRAM, a, shipsim_option_value(PROGRAM, argc, argv, &i), 60, 3600);
    } else {
      fprintf(stderr, "%s: unknown option '%s'\n%s", PROGRAM, a, usage);
      return SHIPSIM_EXIT_USAGE;
    }
  }
  char path[1024];
  shipsim_vessel_config *vessel =
      shipsim_dp_load_vessel(PROGRAM, run.vessel_name, path, sizeof path);
  if (vessel == NULL)
    return SHIPSIM_EXIT_USAGE;
  tuner t = {.vessel = vessel, .duration = duration, .seed = (uint64_t)run.seed, .largest = 0};
  shipsim_dp_model model;
  shipsim_dp_model_from_vessel(vessel, &model);
  for (unsigned k = 1; k < model.thruster_count; k++)
    if (model.thrusters[k].max_thrust > model.thrusters[t.largest].max_thrust)
      t.largest = (int)k;
  const double start = shipsim_cpu_seconds();

  /* the starting (hand) tuning: the MSS DP demo */
  double start_genome[GENES] = {encode(0, 0.1), encode(1, 0.3), encode(2, 1.0),
                                encode(3, 0.1), encode(4, 1.0 / 30.0), encode(5, 1.0 / 30.0)};
  case_result before[CASES], after[CASES];
  const double j0 = evaluate(&t, start_genome, before);
  if (!isfinite(j0)) {
    fprintf(stderr, "%s: the starting tuning could not be run\n", PROGRAM);
    shipsim_config_free_vessel(&vessel);
    return SHIPSIM_EXIT_FAILURE;
  }

  shipsim_sensor_rng rng;
  shipsim_sensor_rng_seed(&rng, shipsim_sensor_rng_derive((uint64_t)run.seed, 7, 7, 7));
  double pop[MAX_POPULATION][GENES], next[MAX_POPULATION][GENES];
  double fit[MAX_POPULATION], next_fit[MAX_POPULATION];
  const int n = (int)population;
  memcpy(pop[0], start_genome, sizeof start_genome);
  fit[0] = j0;
  for (int i = 1; i < n; i++) {
    for (int g = 0; g < GENES; g++)
      pop[i][g] = shipsim_sensor_rng_uniform(&rng);
    fit[i] = evaluate(&t, pop[i], NULL);
  }
  for (long gen = 0; gen < generations; gen++) {
    /* elites */
    int order[MAX_POPULATION];
    for (int i = 0; i < n; i++)
      order[i] = i;
    for (int i = 0; i < n; i++)
      for (int k = i + 1; k < n; k++)
        if (fit[order[k]] < fit[order[i]]) {
          int tmp = order[i];
          order[i] = order[k];
          order[k] = tmp;
        }
    for (int e = 0; e < ELITES && e < n; e++) {
      memcpy(next[e], pop[order[e]], sizeof next[e]);
      next_fit[e] = fit[order[e]];
    }
    for (int i = ELITES; i < n; i++) {
      int parents[2];
      for (int p = 0; p < 2; p++) {
        int a = (int)(shipsim_sensor_rng_uniform(&rng) * n), b = (int)(shipsim_sensor_rng_uniform(&rng) * n);
        parents[p] = fit[a] <= fit[b] ? a : b;
      }
      for (int g = 0; g < GENES; g++) {
        const double x = pop[parents[0]][g], y = pop[parents[1]][g];
        const double lo = fmin(x, y), hi = fmax(x, y), span = hi - lo;
        double child = lo - 0.3 * span + shipsim_sensor_rng_uniform(&rng) * 1.6 * span;
        if (shipsim_sensor_rng_uniform(&rng) < 0.3)
          child += 0.1 * shipsim_sensor_rng_gaussian(&rng);
        next[i][g] = child < 0.0 ? 0.0 : (child > 1.0 ? 1.0 : child);
      }
      next_fit[i] = evaluate(&t, next[i], NULL);
    }
    memcpy(pop, next, sizeof pop);
    memcpy(fit, next_fit, sizeof fit);
    if (!run.json) {
      double best = fit[0];
      for (int i = 1; i < n; i++)
        best = fmin(best, fit[i]);
      fprintf(stderr, "%s: generation %ld: best fitness %.3f\n", PROGRAM, gen + 1, best);
    }
  }
  int best = 0;
  for (int i = 1; i < n; i++)
    if (fit[i] < fit[best])
      best = i;
  const double j1 = evaluate(&t, pop[best], after);
  const double elapsed = shipsim_cpu_seconds() - start;

  if (run.json) {
    printf("{\"vessel\": \"%s\", \"vessel_file\": \"%s\", \"population\": %ld, \"generations\": %ld, "
           "\"seed\": %ld, \"duration_s\": %g, \"evaluations\": %u, \"cpu_s\": %.1f, ",
           vessel->name, path, population, generations, run.seed, duration, t.evaluations, elapsed);
    print_results("before", start_genome, j0, before, true);
    printf(", ");
    print_results("after", pop[best], j1, after, true);
    printf("}\n");
  } else {
    printf("%s: %s, population %ld, %ld generations, %u evaluations of %d cases x 2 steps "
           "(%.0f s each), %.1f s CPU\n",
           PROGRAM, path, population, generations, t.evaluations, CASES, duration, elapsed);
    print_results("before (MSS DP demo tuning)", start_genome, j0, before, false);
    print_results("after (genetic algorithm)", pop[best], j1, after, false);
  }
  shipsim_config_free_vessel(&vessel);
  return SHIPSIM_EXIT_OK;
}
