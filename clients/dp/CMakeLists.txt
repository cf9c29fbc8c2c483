# shipsim-dp: the DP console (docs/dp.md).
#
# shipsim_dp: the console's algorithms — vessel model, observer, reference model,
# controller, allocation (NLopt SLSQP), modes, alarms, line protocol — pure, no DDS.
# shipsim_dp_sim: the same console against the core physics and the server's sensor
# models in-process (bench, tune and the closed-loop tests).
add_library(shipsim_dp STATIC
  dp_model.c
  dp_allocation.c
  dp_observer.c
  dp_reference.c
  dp_controller.c
  dp_console.c
  dp_alarms.c
  dp_protocol.c)
target_link_libraries(shipsim_dp PUBLIC shipsim_core PkgConfig::NLOPT ${MATH_LIBRARY}
                      PRIVATE shipsim_warnings)

add_library(shipsim_dp_sim STATIC
  dp_sim.c
  dp_trials.c)
target_include_directories(shipsim_dp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shipsim_dp_sim PRIVATE SHIPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shipsim_dp_sim PUBLIC shipsim_dp shipsim_core shipsim_config
                      PRIVATE shipsim_warnings)

# The program: dp_main.c dispatches; dp_station_main.c is the station (its DDS side),
# dp_view.c the ncurses view, dp_bench.c and dp_tune.c the in-process sub-commands,
# dp_gain_options.c and dp_run_options.c the options they share.
add_executable(shipsim-dp
  dp_main.c
  dp_station_main.c
  dp_view.c
  dp_bench.c
  dp_tune.c
  dp_gain_options.c
  dp_run_options.c)
target_link_libraries(shipsim-dp PRIVATE shipsim_dp_sim shipsim_client PkgConfig::NCURSES
                      shipsim_warnings)
