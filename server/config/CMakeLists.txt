# shipsim_config: vessel and scenario YAML -> core structs (libcyaml schemas, libyaml
# for locating the line of a field that fails a semantic check).
add_library(shipsim_config STATIC
  config_rao.c
  config_vessel.c
  config_sensors.c
  config_scenario.c
  config_file.c
  config_locate.c
  config_log.c
  config_scalars.c
  config_yaml.c)
target_include_directories(shipsim_config PUBLIC ${PROJECT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shipsim_config PRIVATE
  SHIPSIM_SOURCE_CONFIG_DIR="${SHIPSIM_SOURCE_CONFIG_DIR}")
# PUBLIC libcyaml: shipsim/config_yaml.h takes a libcyaml schema.
target_link_libraries(shipsim_config
  PUBLIC shipsim_core PkgConfig::CYAML
  PRIVATE PkgConfig::LIBYAML shipsim_warnings)
