find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest program per area; each links the core and the built-in plugins.
function(pendular_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pendular pendular_plugins pendular_verification GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json yaml-cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/plugins ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    PENDULAR_BIN="$<TARGET_FILE:pendular_app>"
    PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

pendular_test(test_units test_units.cpp)
pendular_test(test_parameters test_parameters.cpp)
pendular_test(test_input_hardening test_input_hardening.cpp)
add_dependencies(test_input_hardening pendular_app)
pendular_test(test_registry test_registry.cpp)
pendular_test(test_toroidal test_toroidal.cpp)
pendular_test(test_tabulated test_tabulated.cpp)
pendular_test(test_contact_laws test_contact_laws.cpp)
pendular_test(test_scene_file test_scene_file.cpp)
target_compile_definitions(test_scene_file PRIVATE PENDULAR_TEST_MINIMAL_LIB="$<TARGET_FILE:pendular_test_minimal_plugin>")
add_dependencies(test_scene_file pendular_test_minimal_plugin)
pendular_test(test_simulation test_simulation.cpp)
pendular_test(test_thread_team test_thread_team.cpp)
pendular_test(test_resort test_resort.cpp)
pendular_test(test_batched_laws test_batched_laws.cpp)
pendular_test(test_vector_kernels test_vector_kernels.cpp)
target_link_libraries(test_vector_kernels PRIVATE hwy::hwy)
pendular_test(test_scene test_scene.cpp)
pendular_test(test_runner test_runner.cpp)
pendular_test(test_resume_across_builds test_resume_across_builds.cpp)
pendular_test(test_run_summary test_run_summary.cpp)
pendular_test(test_cli test_cli.cpp)
add_dependencies(test_cli pendular_app)
# The bad-input corpus: the cases are files of tests/bad_inputs/, read by the test
# program. A build notices a new or changed case (the glob and OBJECT_DEPENDS relink the
# program), and ctest lists the cases again (PRE_TEST discovery).
file(GLOB bad_input_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/*)
set_source_files_properties(test_bad_inputs.cpp PROPERTIES OBJECT_DEPENDS "${bad_input_files}")
add_executable(test_bad_inputs test_bad_inputs.cpp)
target_link_libraries(test_bad_inputs PRIVATE GTest::gtest GTest::gtest_main)
target_include_directories(test_bad_inputs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_bad_inputs PRIVATE PENDULAR_BIN="$<TARGET_FILE:pendular_app>"
  PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_bad_inputs pendular_app)
gtest_discover_tests(test_bad_inputs DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
pendular_test(test_lammps_data test_lammps_data.cpp)
pendular_test(test_checkpoint test_checkpoint.cpp)
pendular_test(test_run_folder test_run_folder.cpp)
add_dependencies(test_run_folder pendular_app)
pendular_test(test_vtk_output test_vtk_output.cpp)
pendular_test(test_statistics test_statistics.cpp)
pendular_test(test_study test_study.cpp)
pendular_test(test_study_cli test_study_cli.cpp)
add_dependencies(test_study_cli pendular_app)
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_study_cli PRIVATE PENDULAR_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(test_statistics pendular_app)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_young_laplace.cpp)
  pendular_test(test_young_laplace test_young_laplace.cpp)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
  add_subdirectory(plugin)
endif()

# The verification suite at reduced resolution, as a user runs it: every check must pass.
add_test(NAME verify.quick COMMAND pendular_app verify --quick --out ${CMAKE_CURRENT_BINARY_DIR}/verify-quick)
set_tests_properties(verify.quick PROPERTIES LABELS "verify;nosan" TIMEOUT 1200 FIXTURES_SETUP verify_quick_json)
# Its verification.json as a tool reads it (the fields, the counts, passed = the rule).
add_executable(verification_json_test verification_json_test.cpp)
target_link_libraries(verification_json_test PRIVATE nlohmann_json::nlohmann_json)
add_test(NAME verify.quick.json COMMAND verification_json_test ${CMAKE_CURRENT_BINARY_DIR}/verify-quick/verification.json)
set_tests_properties(verify.quick.json PROPERTIES LABELS "verify;nosan" FIXTURES_REQUIRED verify_quick_json)

# The quickstart pair end to end (about 4 minutes on 2 cores): label long, not in the
# default suite. ctest --preset release -L long
add_test(NAME physics.quickstart-pair COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quickstart_physics_test.sh
  $<TARGET_FILE:pendular_app> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/quickstart-pair)
set_tests_properties(physics.quickstart-pair PROPERTIES LABELS "long;nosan" TIMEOUT 1800)

# `pendular run` on a terminal: the progress bar and the log lines apart (a
# pseudo-terminal made by script(1), from bsdutils, which every Debian has).
add_test(NAME cli.terminal_progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/terminal_progress_test.sh
  $<TARGET_FILE:pendular_app> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/terminal-progress)
set_tests_properties(cli.terminal_progress PROPERTIES TIMEOUT 300)

# The layering of core/ (core/CMakeLists.txt): no include from a lower wing up to a
# higher one; and the check itself catches an upward include in a fixture.
add_test(NAME CoreLayering
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core "-DWINGS=${PENDULAR_CORE_WINGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layering.cmake)
add_test(NAME CoreLayeringCatchesAnUpwardInclude
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/layering_violation "-DWINGS=low;high"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layering.cmake)
set_tests_properties(CoreLayeringCatchesAnUpwardInclude PROPERTIES
  PASS_REGULAR_EXPRESSION "a file of 'low' includes pendular/top.hpp of the higher wing 'high'")

pendular_test(test_local_damping test_local_damping.cpp)
pendular_test(test_cvode_integrator test_cvode_integrator.cpp)
add_dependencies(test_local_damping pendular_app)
