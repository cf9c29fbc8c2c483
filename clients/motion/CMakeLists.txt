# shipsim-motion: the motion-platform driver station.
# shipsim_motion is its pure part (no DDS): cue, washout, replication, Stewart
# kinematics, limits, ramps, the driver state machine, the platform file, the UDP
# datagram format and the stdin line protocol; the unit tests link it directly. The
# platform file is read through the config library's YAML pipeline (shipsim/config_yaml.h).
add_library(shipsim_motion STATIC
  cue.c
  motion_math.c
  motion_filter.c
  motion_limits.c
  ramp.c
  washout.c
  replication.c
  stewart.c
  platform_config.c
  platform_check.c
  motion_driver.c
  motion_datagram.c
  motion_console.c)
target_include_directories(shipsim_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipsim_motion PUBLIC shipsim_config ${MATH_LIBRARY}
                      PRIVATE shipsim_warnings)

# The program: options, the stdin line protocol, UDP, the ncurses view and the DDS station.
find_package(Curses REQUIRED)
add_executable(shipsim-motion
  motion_main.c
  motion_options.c
  motion_udp.c
  motion_view.c)
target_include_directories(shipsim-motion PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(shipsim-motion PRIVATE shipsim_motion shipsim_client ${CURSES_LIBRARIES}
                      shipsim_warnings)
