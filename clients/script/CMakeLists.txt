# shipsim-script: scripted client tests (docs/script.md).
#
# shipsim_script_core: the script model, its loader and the comparators — no DDS. The
# loader reads its files through the config library's YAML pipeline (read, libyaml parse,
# libcyaml load with file:line:field diagnostics, strict scalars): shipsim/config_yaml.h.
add_library(shipsim_script_core STATIC
  script_load.c
  script_compare.c)
target_include_directories(shipsim_script_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_script_core
  PUBLIC shipsim_config PkgConfig::JANSSON ${MATH_LIBRARY}
  PRIVATE shipsim_warnings)

add_executable(shipsim-script
  script_main.c
  script_run.c
  script_send.c)
target_link_libraries(shipsim-script PRIVATE shipsim_script_core shipsim_dynamic shipsim_client
                      shipsim_protocol shipsim_warnings)

# Unit tests of the model (comparators, the loader's checks); no DDS.
add_executable(test_script test_script.c)
target_link_libraries(test_script PRIVATE shipsim_script_core PkgConfig::CMOCKA shipsim_warnings)
set_target_properties(test_script PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME script_unit COMMAND test_script)
set_tests_properties(script_unit PROPERTIES LABELS "unit;script")
