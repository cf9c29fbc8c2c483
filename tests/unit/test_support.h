/*
 * test_support.h — vessels and scenarios built in code for the core's unit tests, so
 * the physics tests do not depend on the config files (those have their own tests), and
 * the few session steps the session tests all take. The session helpers assert with
 * cmocka: a failure fails the calling test.
 */
#ifndef SHIPSIM_TEST_SUPPORT_H
#define SHIPSIM_TEST_SUPPORT_H

#include "shipsim/scenario.h"
#include "shipsim/session.h"
#include "shipsim/vessel_config.h"

/* Everything a test vessel owns, so it can live on the stack of a test. */
typedef struct test_vessel {
  shipsim_vessel_config config;
  shipsim_fossen_coefficients fossen;
  shipsim_rudder_config rudder;
  shipsim_propulsor_config propulsor;
  shipsim_telegraph_step_config telegraph[3];
  shipsim_wind_config wind;           /* not attached: set config.wind = &wind to use */
  shipsim_roll_config roll;           /* not attached: set config.roll = &roll to use */
} test_vessel;

/*
 * A 100 m box-like vessel (mass 6e6 kg, CG at the origin) with the Fossen model:
 * diagonal added mass and damping, one rudder behind one shaft propeller with a
 * telegraph of -1/0/+1 = -60/0/+120 rpm. with_actuators=false leaves both out.
 */
void test_vessel_init(test_vessel *v, bool with_actuators);

typedef struct test_scenario {
  shipsim_scenario scenario;
  shipsim_scenario_vessel vessels[2];
  test_vessel vessel;
} test_scenario;

/* One vessel "ownship" at 5 m/s, 50 Hz ticks, no timeline. */
void test_scenario_init(test_scenario *s);

/* test_scenario_init(s) and a session of it (asserted to be created). The caller
 * destroys it; s must outlive it. */
shipsim_session *test_session_start(test_scenario *s);

/* A heartbeat of station_id with role and origin at `now` (s): joins the station the
 * first time. Asserts that the session takes it. */
void test_station_join(shipsim_session *s, const char *station_id, const char *role,
                       const char *origin, double now);

/* Drop every event the session has queued. */
void test_drain_events(shipsim_session *s);

#endif
