find_package(benchmark REQUIRED)
add_executable(bench_bridge_models bridge_models.cpp)
target_link_libraries(bench_bridge_models PRIVATE pendular pendular_plugins benchmark::benchmark)
set_target_properties(bench_bridge_models PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(bench_dem_throughput dem_throughput.cpp)
target_link_libraries(bench_dem_throughput PRIVATE pendular pendular_plugins hwy::hwy)
set_target_properties(bench_dem_throughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(bench_contact_kernels contact_kernels.cpp)
target_link_libraries(bench_contact_kernels PRIVATE pendular pendular_plugins benchmark::benchmark hwy::hwy)
set_target_properties(bench_contact_kernels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(bench_core_to_core core_to_core.cpp)
find_package(Threads REQUIRED)
target_link_libraries(bench_core_to_core PRIVATE Threads::Threads)
set_target_properties(bench_core_to_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_executable(bench_host_stalls host_stalls.cpp)
target_link_libraries(bench_host_stalls PRIVATE Threads::Threads)
set_target_properties(bench_host_stalls PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_executable(bench_team_meetings team_meetings.cpp)
target_link_libraries(bench_team_meetings PRIVATE pendular)
set_target_properties(bench_team_meetings PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(PENDULAR_BUILD_TESTS)
  # The probe runs and prints its figure (skipped on a one-CPU machine), and refuses a
  # count that is not one.
  add_test(NAME bench.core_to_core COMMAND bench_core_to_core 2000 1)
  set_tests_properties(bench.core_to_core PROPERTIES PASS_REGULAR_EXPRESSION "core_to_core_round_trip_ns=[0-9]+[.][0-9]"
                       SKIP_RETURN_CODE 77)
  add_test(NAME bench.core_to_core_lines COMMAND bench_core_to_core --lines 2000 1)
  set_tests_properties(bench.core_to_core_lines PROPERTIES PASS_REGULAR_EXPRESSION
                       "lines=480 ns_per_line: remote_read=[0-9]+[.][0-9]+ .* owner_reread_alone=[0-9]+[.][0-9]+"
                       SKIP_RETURN_CODE 77)
  # The stall probe runs both ways and prints its figures (skipped on a one-CPU
  # machine), and refuses a duration that is not one.
  add_test(NAME bench.host_stalls COMMAND bench_host_stalls 0.05)
  set_tests_properties(bench.host_stalls PROPERTIES PASS_REGULAR_EXPRESSION
                       "together either_stalled_percent=[0-9.]+ both_stalled_percent=[0-9.]+\nhost_stalled_percent_alone=[0-9]+[.][0-9]+ host_stalled_percent_either=[0-9]+[.][0-9]+"
                       SKIP_RETURN_CODE 77)
  add_test(NAME bench.host_stalls_bad_seconds COMMAND bench_host_stalls 2s)
  set_tests_properties(bench.host_stalls_bad_seconds PROPERTIES PASS_REGULAR_EXPRESSION
                       "SECONDS = '2s' is not allowed; allowed: a number from 0.01 to 600")
  add_test(NAME bench.team_meetings COMMAND bench_team_meetings 2000 1)
  set_tests_properties(bench.team_meetings PROPERTIES PASS_REGULAR_EXPRESSION "team_step_meetings_ns=[0-9]+"
                       SKIP_RETURN_CODE 77)
  add_test(NAME bench.core_to_core_bad_count COMMAND bench_core_to_core 2000x 1)
  set_tests_properties(bench.core_to_core_bad_count PROPERTIES PASS_REGULAR_EXPRESSION
                       "ROUND_TRIPS = '2000x' is not a count; allowed: an integer from 2 to 100000000")
endif()
