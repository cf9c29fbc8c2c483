
# ---- shipsim-monitor and the shipsim_dynamic library --------------------------------
# monitor_probe_publisher publishes MonitorProbe (a type only the tests know), VesselState
# and MonitorProbeBoundedKey (a type 0.10.2 cannot build from discovery);
# monitor_probe_library reads the first two in-process through the library;
# monitor_probe_driver runs the publisher and shipsim-monitor as processes (--list,
# --list --json, --topic, exit codes, Ctrl-C) and checks what the monitor prints.
idlc_generate(TARGET monitor_probe_idl FILES monitor_probe.idl
  WARNINGS no-implicit-extensibility)
add_library(monitor_probe_types STATIC)  # generated code: compiler defaults, no -Werror
target_link_libraries(monitor_probe_types PUBLIC CycloneDDS::ddsc PRIVATE monitor_probe_idl)
target_include_directories(monitor_probe_types PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR})
foreach(program monitor_probe_publisher monitor_probe_library monitor_probe_driver)
  add_executable(${program} ${program}.c)
  target_link_libraries(${program} PRIVATE monitor_probe_types shipsim_client shipsim_dynamic
                        shipsim_warnings ${MATH_LIBRARY})
  set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endforeach()

shipsim_next_domain(MONITOR_LIBRARY_DOMAIN)
add_test(NAME monitor_library
  COMMAND monitor_probe_library --domain ${MONITOR_LIBRARY_DOMAIN})
shipsim_next_domain(MONITOR_CLI_DOMAIN)
add_test(NAME monitor_cli
  COMMAND monitor_probe_driver --domain ${MONITOR_CLI_DOMAIN}
          --monitor $<TARGET_FILE:shipsim-monitor>
          --publisher $<TARGET_FILE:monitor_probe_publisher>)
set_tests_properties(monitor_library monitor_cli PROPERTIES
  LABELS integration TIMEOUT 120
  ENVIRONMENT "CYCLONEDDS_URI=${SHIPSIM_TEST_CYCLONEDDS_URI}")

# ---- shipsim-script and the scripted tests (tests/scripts/*.yaml) ---------------------
# run_script.sh runs each script against a lockstep shipsim-server of its own, on a domain
# of its own, and checks the outcome the script asks for in its comments (# expect-exit,
# # expect-output; default: exit 0). script_determinism runs mixed_stream.yaml twice and
# mixed_stream_variant.yaml once and compares the final VesselStates; script_no_server
# runs a script with no server on the domain. `ctest -R script` runs them all.
set(SHIPSIM_RUN_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_script.sh)
file(GLOB SHIPSIM_TEST_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scripts/*.yaml)
set(SHIPSIM_SCRIPT_TESTS)
foreach(script_file ${SHIPSIM_TEST_SCRIPTS})
  get_filename_component(script_name ${script_file} NAME_WE)
  shipsim_next_domain(script_domain)
  add_test(NAME script_${script_name}
    COMMAND ${SHIPSIM_RUN_SCRIPT} run $<TARGET_FILE:shipsim-server>
            $<TARGET_FILE:shipsim-script> ${script_domain} ${script_file})
  list(APPEND SHIPSIM_SCRIPT_TESTS script_${script_name})
endforeach()
shipsim_next_domain(script_domain)
add_test(NAME script_determinism
  COMMAND ${SHIPSIM_RUN_SCRIPT} determinism $<TARGET_FILE:shipsim-server>
          $<TARGET_FILE:shipsim-script> ${script_domain}
          ${PROJECT_SOURCE_DIR}/tests/scripts/mixed_stream.yaml
          ${PROJECT_SOURCE_DIR}/tests/scripts/mixed_stream_variant.yaml)
shipsim_next_domain(script_domain)
add_test(NAME script_pause_bit_identical
  COMMAND ${SHIPSIM_RUN_SCRIPT} same $<TARGET_FILE:shipsim-server>
          $<TARGET_FILE:shipsim-script> ${script_domain}
          ${PROJECT_SOURCE_DIR}/tests/scripts/pause_resume.yaml
          ${PROJECT_SOURCE_DIR}/tests/scripts/pause_resume_reference.yaml)
shipsim_next_domain(script_domain)
add_test(NAME script_no_server
  COMMAND ${SHIPSIM_RUN_SCRIPT} no-server $<TARGET_FILE:shipsim-script> ${script_domain}
          ${PROJECT_SOURCE_DIR}/tests/scripts/steering_gear.yaml)
set_tests_properties(${SHIPSIM_SCRIPT_TESTS} script_determinism script_pause_bit_identical
  script_no_server PROPERTIES
  LABELS "integration;script" TIMEOUT 300
  ENVIRONMENT "CYCLONEDDS_URI=${SHIPSIM_TEST_CYCLONEDDS_URI};SHIPSIM_CONFIG_DIR=${PROJECT_SOURCE_DIR}/config;SHIPSIM_SCENARIO_DIR=${PROJECT_SOURCE_DIR}/tests/data/config/scenarios")

# ---- shipsim-server from the command line, with the generic monitor watching ------------
shipsim_next_domain(SERVER_CLI_DOMAIN)
add_test(NAME server_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/server_cli.sh $<TARGET_FILE:shipsim-server>
          $<TARGET_FILE:shipsim-monitor> ${SERVER_CLI_DOMAIN} ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(server_cli PROPERTIES LABELS integration TIMEOUT 120
  ENVIRONMENT "CYCLONEDDS_URI=${SHIPSIM_TEST_CYCLONEDDS_URI}")
# ---- shipsim-motion ---------------------------------------------------------------------
# motion_cli: the command line and its exit statuses (no DDS). motion_e2e: the driver
# against a realtime shipsim-server on a domain of its own: MotionPlatformState at the
# driver's rate, ENGAGED, datagrams that decode, and PARKED when the server is killed.
add_test(NAME motion_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/motion_cli.sh $<TARGET_FILE:shipsim-motion>
          ${PROJECT_SOURCE_DIR}/config/platforms/hexapod-1500.yaml)
add_executable(motion_e2e motion_e2e.c)
target_link_libraries(motion_e2e PRIVATE shipsim_motion shipsim_client shipsim_warnings)
set_target_properties(motion_e2e PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
shipsim_next_domain(MOTION_E2E_DOMAIN)
add_test(NAME motion_e2e
  COMMAND motion_e2e --server $<TARGET_FILE:shipsim-server>
          --motion $<TARGET_FILE:shipsim-motion> --domain ${MOTION_E2E_DOMAIN} --rate 200)
set_tests_properties(motion_cli motion_e2e PROPERTIES
  LABELS integration TIMEOUT 120
  ENVIRONMENT "CYCLONEDDS_URI=${SHIPSIM_TEST_CYCLONEDDS_URI};SHIPSIM_CONFIG_DIR=${PROJECT_SOURCE_DIR}/config")

# ---- shipsim-helm and shipsim-instructor as programs (station_cli.sh) -----------------
# Each against a realtime server of its own: one-shot orders and exit codes, the helm's
# line protocol, a silent server and its return, the ncurses console under script(1); the
# instructor's verbs, refusals, grant/revoke, stations, load, and time scale 4 measured on
# the server's own clocks.
# flood_probe: a station writing HelmCommand at 10 kHz (also used by bench/). It and
# bench/helm_latency join the server through probe_station.c.
add_library(shipsim_probe_station STATIC probe_station.c)
target_include_directories(shipsim_probe_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_probe_station PUBLIC shipsim_client PRIVATE shipsim_warnings)
add_executable(flood_probe flood_probe.c)
target_link_libraries(flood_probe PRIVATE shipsim_probe_station shipsim_warnings)
set_target_properties(flood_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
set(SHIPSIM_STATION_CLI ${CMAKE_CURRENT_SOURCE_DIR}/station_cli.sh)
foreach(program helm instructor flood)
  shipsim_next_domain(cli_domain)
  add_test(NAME ${program}_cli
    COMMAND ${SHIPSIM_STATION_CLI} ${program} ${CMAKE_BINARY_DIR} ${cli_domain})
  set_tests_properties(${program}_cli PROPERTIES LABELS integration TIMEOUT 300
    ENVIRONMENT "CYCLONEDDS_URI=${SHIPSIM_TEST_CYCLONEDDS_URI};SHIPSIM_CONFIG_DIR=${PROJECT_SOURCE_DIR}/config;SHIPSIM_SCENARIO_DIR=${PROJECT_SOURCE_DIR}/tests/data/config/scenarios")
endforeach()

# ---- shipsim-dp end to end: server + DP console + script, all in lockstep (run_dp.sh) ----
file(GLOB SHIPSIM_DP_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/dp/*.yaml)
foreach(script_file ${SHIPSIM_DP_SCRIPTS})
  get_filename_component(script_name ${script_file} NAME_WE)
  shipsim_next_domain(dp_domain)
  add_test(NAME dp_${script_name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_dp.sh $<TARGET_FILE:shipsim-server>
            $<TARGET_FILE:shipsim-dp> $<TARGET_FILE:shipsim-script> ${dp_domain}
            ${PROJECT_SOURCE_DIR}/config/scenarios/dp_osv.yaml ${script_file})
  set_tests_properties(dp_${script_name} PROPERTIES LABELS "integration;dp" TIMEOUT 600
    ENVIRONMENT "CYCLONEDDS_URI=${SHIPSIM_TEST_CYCLONEDDS_URI};SHIPSIM_CONFIG_DIR=${PROJECT_SOURCE_DIR}/config")
endforeach()
