/*
 * motion_test_support.h — what the motion-driver tests share: the shipped platform,
 * vessel motion sources, and a loop that runs the driver on a source while keeping
 * the statistics the tests assert on.
 *
 * Sources. A test takes its vessel motion from a motion_source: the violent-sea test runs
 * the core on the violent_beam_sea scenario (VIOLENT_SEA_SCENARIO in test_motion_driver.c;
 * NULL switches it back to the synthetic sea), the ramp, loss-of-state and derating tests
 * the synthetic sea:
 *
 *   synthetic beam sea   a superposition of sinusoids of the magnitudes and periods an
 *                        S-175-sized ship has in Hs 8 m beam seas (Tp about 12 s); the
 *                        numbers and their reasoning are in motion_test_support.c
 *   session              a scenario run by the server's core (no DDS), its own ship's
 *                        state converted exactly as shipsim-motion converts VesselState
 */
#ifndef SHIPSIM_MOTION_TEST_SUPPORT_H
#define SHIPSIM_MOTION_TEST_SUPPORT_H

#include <stdbool.h>

#include "motion_driver.h"
#include "platform_config.h"

/* The shipped platform (config/platforms/hexapod-1500.yaml); fails the test if absent. */
shipsim_platform_config *motion_test_platform(void);

/* cmocka group setup / teardown that put the shipped platform in *state. */
int motion_test_setup(void **state);
int motion_test_teardown(void **state);

typedef struct motion_source {
  /* The vessel at sim time t (s); false when the source has nothing more. */
  bool (*sample)(void *context, double t, shipsim_motion_sample *out);
  void *context;
  double period;      /* s between samples (VesselState's tick) */
  void (*destroy)(void *context);
  double next_time;   /* sim time of the next sample motion_run feeds */
} motion_source;

/* The synthetic Hs 8 m beam sea, `scale` times its magnitudes (1 = violent). */
motion_source motion_source_beam_sea(double scale);

/* One sinusoid per attitude axis and heave (amplitudes m / rad, periods s), nothing else. */
typedef struct motion_sines {
  double roll, roll_period, pitch, pitch_period, heave, heave_period;
} motion_sines;
motion_source motion_source_sines(const motion_sines *sines);

/* A vessel at rest with a constant body-frame acceleration nu_dot (sustained cue). */
motion_source motion_source_constant(const double acceleration[6], const double velocity[6]);

/* The own ship of a scenario run by the core; NULL source.sample if it cannot load. */
motion_source motion_source_session(const char *scenario);

void motion_source_destroy(motion_source *source);

/* What a run saw. */
typedef struct motion_run_stats {
  unsigned long steps;
  double min_length, max_length;        /* m */
  double max_speed, max_acceleration;   /* |v|, |a| of any leg */
  double max_jerk;                      /* |a[k] - a[k-1]| / h of any leg */
  unsigned flags_seen;                  /* OR of limit_flags */
  unsigned long steps_scaled;           /* steps with LIMIT_POSE_SCALED */
  shipsim_motion_output last;
} motion_run_stats;

void motion_run_stats_init(motion_run_stats *stats);

/* Called after every output step; return false to stop the run early. */
typedef bool (*motion_observer)(const shipsim_motion_output *out, double now, void *context);

/*
 * Run `driver` from wall time *now to `until` (s) at step h, feeding it samples from
 * `source` every source->period (source sim time = wall time) unless feeding is false.
 * Keeps statistics in `stats` (may be NULL) and calls observer (may be NULL). Advances *now.
 */
/* Parked on `source` until 1 s, engage, run until `until`; fails unless then ENGAGED. */
void motion_run_engaged(shipsim_motion_driver *driver, motion_source *source, double h,
                        double *now, double until, motion_run_stats *stats,
                        motion_observer observer, void *context);

void motion_run(shipsim_motion_driver *driver, motion_source *source, bool feeding, double h,
                double *now, double until, motion_run_stats *stats, motion_observer observer,
                void *context);

#endif
