# shipsim_core: the physics and the session logic. Links SUNDIALS and libm only —
# it must build and test without DDS.
add_library(shipsim_core STATIC
  error.c
  commands.c
  geodesy.c
  check_common.c
  vessel_config_check.c
  vessel_config_check_sea.c
  scenario_check.c
  actuators.c
  linalg.c
  rigid_body.c
  force_model.c
  model_common.c
  model_fossen.c
  model_son_nomoto.c
  model_mmg.c
  four_quadrant.c
  propeller.c
  propulsion.c
  vessel.c
  environment.c
  environment_check.c
  environment_ramp.c
  environment_gusts.c
  environment_current.c
  random.c
  wave_spectra.c
  wave_torsethaugen.c
  wave_check.c
  wave_field.c
  wind_gust.c
  wind_loads.c
  roll_model.c
  seakeeping.c
  seakeeping_rao.c
  seakeeping_response.c
  seakeeping_drift.c
  session.c
  session_describe.c
  session_stations.c
  session_steering.c
  autopilot.c
  authority.c
  faults.c
  session_sensors.c
  sensor_random.c
  sensors.c
  sensor_models.c
  sensor_faults.c)
target_include_directories(shipsim_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(shipsim_core
  PUBLIC SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared ${MATH_LIBRARY}
  PRIVATE shipsim_warnings)
