# Core physics and session (no DDS, no YAML).
add_library(shipsim_test_support STATIC test_support.c)
target_link_libraries(shipsim_test_support PUBLIC shipsim_core PkgConfig::CMOCKA
                      PRIVATE shipsim_warnings)
shipsim_add_unit_test(test_vessel_dynamics SOURCES test_vessel_dynamics.c
                      LIBS shipsim_test_support shipsim_core)
shipsim_add_unit_test(test_session SOURCES test_session.c LIBS shipsim_test_support shipsim_core)
# Force models against hand-computed right-hand sides (test_models).
shipsim_add_unit_test(test_models SOURCES test_models.c LIBS shipsim_core)
# Propellers in four quadrants, thrusters (test_propulsion).
shipsim_add_unit_test(test_propulsion SOURCES test_propulsion.c LIBS shipsim_core)
# The shipped vessels through shipsim-validate's code paths (test_maneuvers).
shipsim_add_unit_test(test_maneuvers SOURCES test_maneuvers.c LIBS shipsim_validate)
# Config library: YAML vessels and scenarios -> structs (test_config), and the semantic
# checks of shipsim_core on plain structs, without YAML (test_config_check).
shipsim_add_unit_test(test_config SOURCES test_config.c LIBS shipsim_config shipsim_core)
shipsim_add_unit_test(test_config_check SOURCES test_config_check.c LIBS shipsim_core)
# The sea: waves, environment (wind, gusts, current, ramps), seakeeping (loads, motion).
shipsim_add_unit_test(test_waves SOURCES test_waves.c LIBS shipsim_core shipsim_analysis)
shipsim_add_unit_test(test_environment SOURCES test_environment.c LIBS shipsim_core)
shipsim_add_unit_test(test_seakeeping SOURCES test_seakeeping.c
                      LIBS shipsim_test_support shipsim_core)
# Motion-platform driver (pure modules of clients/motion, no DDS).
add_library(shipsim_motion_test_support STATIC motion_test_support.c)
target_link_libraries(shipsim_motion_test_support PUBLIC shipsim_motion shipsim_config
                      PkgConfig::CMOCKA PRIVATE shipsim_warnings)
foreach(name test_stewart test_motion_limits test_washout test_motion_driver
             test_platform_config test_motion_datagram)
  shipsim_add_unit_test(${name} SOURCES ${name}.c LIBS shipsim_motion_test_support)
endforeach()
# Bridge station logic in the core: the autopilot and steering modes on the S-175 (needs
# the config files), control authority, faults.
shipsim_add_unit_test(test_autopilot SOURCES test_autopilot.c
                      LIBS shipsim_test_support shipsim_config shipsim_core)
shipsim_add_unit_test(test_authority SOURCES test_authority.c LIBS shipsim_test_support shipsim_core)
shipsim_add_unit_test(test_faults SOURCES test_faults.c LIBS shipsim_test_support shipsim_core)
# The bridge's pure bookkeeping (flood budget, command ids), compiled in without DDS.
shipsim_add_unit_test(test_command_sources SOURCES test_command_sources.c
                      ${PROJECT_SOURCE_DIR}/server/bridge/command_sources.c LIBS)
target_include_directories(test_command_sources PRIVATE ${PROJECT_SOURCE_DIR}/server/bridge)
shipsim_add_unit_test(test_sensors SOURCES test_sensors.c LIBS shipsim_test_support shipsim_core)
shipsim_add_unit_test(test_dp_allocation SOURCES test_dp_allocation.c LIBS shipsim_dp shipsim_config)
shipsim_add_unit_test(test_dp_modules SOURCES test_dp_modules.c LIBS shipsim_dp shipsim_config)
shipsim_add_unit_test(test_dp_closed_loop SOURCES test_dp_closed_loop.c LIBS shipsim_dp_sim)
shipsim_add_unit_test(test_config_sensors SOURCES test_config_sensors.c LIBS shipsim_config shipsim_core)
