/* test_support.c — vessels and scenarios built in code (test_support.h). */
#include "test_support.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

void test_vessel_init(test_vessel *v, bool with_actuators)
{
  memset(v, 0, sizeof *v);
  shipsim_vessel_config *c = &v->config;
  c->name = "testship";
  c->model = "fossen";
  c->particulars = (shipsim_particulars){
      .length = 100.0, .beam = 16.0, .draught = 6.0, .mass = 6.0e6, .water_density = 1025.0,
      .cg = {0.0, 0.0, 0.0}, .gyration = {6.0, 25.0, 25.0}, .gm_transverse = 1.2,
      .gm_longitudinal = 110.0, .waterplane_area = 1200.0};
  const double added[6] = {3.0e5, 4.0e6, 6.0e6, 3.0e7, 3.0e9, 2.0e9};
  const double linear[6] = {2.0e4, 2.0e5, 1.0e6, 2.0e6, 1.0e9, 1.0e9};
  const double quadratic[6] = {3.0e3, 5.0e4, 0.0, 0.0, 0.0, 1.0e9};
  for (int i = 0; i < 6; i++) {
    v->fossen.added_mass[i][i] = added[i];
    v->fossen.linear_damping[i][i] = linear[i];
    v->fossen.quadratic_damping[i] = quadratic[i];
  }
  c->fossen = &v->fossen;
  if (!with_actuators)
    return;
  v->rudder = (shipsim_rudder_config){.name = "rudder", .position = {-48.0, 0.0, 4.0},
                                      .area = 15.0, .aspect_ratio = 1.6, .max_angle_deg = 35.0,
                                      .max_rate_deg_s = 2.32, .propulsor = 0};
  v->telegraph[0] = (shipsim_telegraph_step_config){"astern", -1, -60.0, 0.0};
  v->telegraph[1] = (shipsim_telegraph_step_config){"stop", 0, 0.0, 0.0};
  v->telegraph[2] = (shipsim_telegraph_step_config){"ahead", 1, 120.0, 0.0};
  v->propulsor = (shipsim_propulsor_config){
      .name = "main engine", .kind = SHIPSIM_PROPULSOR_SHAFT, .position = {-46.0, 0.0, 4.0},
      .diameter = 4.0, .min_rpm = -120.0, .max_rpm = 150.0, .max_rpm_rate = 10.0,
      .kt = {0.45, -0.40}, .thrust_deduction = 0.2, .wake_fraction = 0.25,
      .min_azimuth_deg = 0.0, .max_azimuth_deg = 0.0, .telegraph = v->telegraph,
      .telegraph_count = 3};
  c->rudders = &v->rudder;
  c->rudder_count = 1;
  c->propulsors = &v->propulsor;
  c->propulsor_count = 1;
}

void test_scenario_init(test_scenario *s)
{
  memset(s, 0, sizeof *s);
  test_vessel_init(&s->vessel, true);
  s->vessels[0].id = "ownship";
  s->vessels[0].vessel = "testship";
  s->vessels[0].config = &s->vessel.config;
  s->vessels[0].initial = (shipsim_initial_state){.heading_deg = 30.0, .speed = 5.0,
                                                  .telegraph_step = 1};
  s->scenario.name = "test";
  s->scenario.seed = 7;
  s->scenario.own_vessel = "ownship";
  s->scenario.rates = (shipsim_rates){.tick_hz = 50.0, .status_hz = 1.0};
  s->scenario.environment = (shipsim_environment_config){.current_speed = 0.5,
                                                         .current_direction_deg = 90.0};
  s->scenario.vessels = s->vessels;
  s->scenario.vessel_count = 1;
}

shipsim_session *test_session_start(test_scenario *s)
{
  test_scenario_init(s);
  shipsim_diagnostic diag;
  shipsim_session *session = shipsim_session_create(&s->scenario, &diag);
  assert_non_null(session);
  return session;
}

void test_station_join(shipsim_session *s, const char *station_id, const char *role,
                       const char *origin, double now)
{
  shipsim_station st;
  memset(&st, 0, sizeof st);
  snprintf(st.station_id, sizeof st.station_id, "%s", station_id);
  snprintf(st.role, sizeof st.role, "%s", role);
  snprintf(st.origin, sizeof st.origin, "%s", origin);
  assert_int_equal(shipsim_session_heartbeat(s, &st, now, NULL), SHIPSIM_OK);
}

void test_drain_events(shipsim_session *s)
{
  shipsim_event e;
  while (shipsim_session_pop_event(s, &e)) {
  }
}
