# shipsim-helm: the trainee's helm console (docs/helm.md). helm_orders.c and
# helm_protocol.c are pure (unit-tested without DDS); the console needs ncurses
# (Debian: libncurses-dev).
find_package(Curses REQUIRED)

add_library(helm_core STATIC helm_orders.c helm_protocol.c)
target_include_directories(helm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(helm_core PUBLIC shipsim_text PRIVATE shipsim_math shipsim_warnings)

add_executable(shipsim-helm helm_main.c helm_app.c helm_link.c helm_screen.c)
target_include_directories(shipsim-helm PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(shipsim-helm PRIVATE helm_core shipsim_client ${CURSES_LIBRARIES}
                      ${MATH_LIBRARY} shipsim_warnings)

add_executable(test_helm test_helm.c)
target_link_libraries(test_helm PRIVATE helm_core shipsim_math PkgConfig::CMOCKA shipsim_warnings)
set_target_properties(test_helm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME helm_unit COMMAND test_helm)
set_tests_properties(helm_unit PROPERTIES LABELS unit)
