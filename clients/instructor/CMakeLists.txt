# shipsim-instructor: the instructor's verbs and live status view (docs/instructor.md).
add_library(instructor_verbs STATIC instructor_verbs.c)
target_include_directories(instructor_verbs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(instructor_verbs PUBLIC shipsim_text PRIVATE shipsim_math shipsim_warnings)

add_executable(shipsim-instructor instructor_main.c instructor_watch.c)
target_link_libraries(shipsim-instructor PRIVATE instructor_verbs shipsim_client ${MATH_LIBRARY}
                      shipsim_warnings)

add_executable(test_instructor_verbs test_instructor_verbs.c)
target_link_libraries(test_instructor_verbs PRIVATE instructor_verbs shipsim_math PkgConfig::CMOCKA
                      shipsim_warnings)
set_target_properties(test_instructor_verbs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME instructor_unit COMMAND test_instructor_verbs)
set_tests_properties(instructor_unit PROPERTIES LABELS unit)
