# shipsim-validate: IMO manoeuvres on the core alone (no DDS). The manoeuvres live in a
# library so that the unit tests run the same code paths as the program.
add_library(shipsim_validate STATIC
  validate_run.c
  validate_turning.c
  validate_zigzag.c
  validate_stopping.c
  validate_spiral.c
  validate_imo.c
  validate_report.c
  validate_plot.c)
target_include_directories(shipsim_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shipsim_validate
  PRIVATE SHIPSIM_SOURCE_CONFIG_DIR="${SHIPSIM_SOURCE_CONFIG_DIR}")
target_link_libraries(shipsim_validate
  PUBLIC shipsim_config shipsim_core PkgConfig::JANSSON
  PRIVATE shipsim_warnings)

add_executable(shipsim-validate validate_main.c)
target_link_libraries(shipsim-validate PRIVATE shipsim_validate shipsim_validate_seakeeping
                      shipsim_warnings)

# shipsim-validate: runs a vessel on the core alone (no DDS) and reports figures.
# shipsim_analysis: record statistics and spectra (pure C), also used by the unit tests.
add_library(shipsim_analysis STATIC spectral_analysis.c)
target_include_directories(shipsim_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_analysis PUBLIC ${MATH_LIBRARY} PRIVATE shipsim_math shipsim_warnings)

# The seakeeping subcommand as a library (the program's dispatch table names its function).
add_library(shipsim_validate_seakeeping STATIC
  validate_seakeeping.c
  seakeeping_run.c
  seakeeping_report.c)
target_include_directories(shipsim_validate_seakeeping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shipsim_validate_seakeeping PRIVATE
  SHIPSIM_SOURCE_CONFIG_DIR="${SHIPSIM_SOURCE_CONFIG_DIR}")
target_link_libraries(shipsim_validate_seakeeping
  PUBLIC shipsim_analysis shipsim_config shipsim_core
  PRIVATE PkgConfig::JANSSON shipsim_warnings)


# The program runs: a short case answers in JSON with the sea it was given; bad usage is
# refused with the reason (exit status 2).
add_test(NAME validate_seakeeping_json
         COMMAND shipsim-validate seakeeping --vessel rescue_tug --spectrum pm --hs 2 --tp 5
                 --wave-dir-deg 45 --speed-kn 6 --duration 300 --json)
set_tests_properties(validate_seakeeping_json PROPERTIES LABELS tool
  ENVIRONMENT "SHIPSIM_CONFIG_DIR=${PROJECT_SOURCE_DIR}/config"
  PASS_REGULAR_EXPRESSION "\"hs_m\": [12]\\.[0-9]+.*\"roll_sig_deg\".*\"accel_sig_m_s2\"")
add_test(NAME validate_seakeeping_bad_usage
         COMMAND shipsim-validate seakeeping --spectrum bretschneider)
set_tests_properties(validate_seakeeping_bad_usage PROPERTIES LABELS tool
  PASS_REGULAR_EXPRESSION "--spectrum is one of pm, ittc, jonswap, torsethaugen, regular")
