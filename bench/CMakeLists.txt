# Benchmarks: report rates and ratios; never run by ctest (machines are shared and noisy).
add_executable(bench_core bench_core.c)
target_link_libraries(bench_core PRIVATE shipsim_config shipsim_core shipsim_warnings)
add_executable(bench_models bench_models.c)
target_link_libraries(bench_models PRIVATE shipsim_validate shipsim_warnings)
# bench_motion: the motion-platform driver's pipeline alone, then shipsim-motion as a
# process: latency from a VesselState sample reaching it to the leg command that uses
# it, output rate and CPU share (docs/motion.md has the figures and the command).
add_executable(bench_motion bench_motion.c)
target_link_libraries(bench_motion PRIVATE shipsim_motion shipsim_client shipsim_warnings)
# helm_latency: helm command -> first VesselState carrying it (bench/helm_latency.sh).
add_executable(helm_latency helm_latency.c)
target_link_libraries(helm_latency PRIVATE shipsim_probe_station ${MATH_LIBRARY} shipsim_warnings)
set_target_properties(helm_latency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
