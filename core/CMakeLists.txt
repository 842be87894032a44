# libpendular: the engine core (interfaces, registry, parameters, configuration,
# logging, the GSL and SUNDIALS wrappers). A shared library, so that the program and
# plugin libraries loaded at run time share one registry.
#
# Its files lie in five wings, each with its own include root holding pendular/*.hpp,
# so that every header is still included as "pendular/xxx.hpp" (plugins and
# examples/plugin find them unchanged, and the install tree is one include/pendular).
# From the bottom up; a wing includes only from the wings below it (the test
# CoreLayering, tests/check_core_layering.cmake, fails the build's tests otherwise):
#   foundation     errors, units, parameter tables, the registry and plugin loading,
#                  logging, tensors, atomic files, the GSL and SUNDIALS wrappers;
#   engine         particles, material, walls, neighbour lists, the force loop and the
#                  plugin interfaces (contact laws, bridges, integrators, stages,
#                  statistics modules), the measures of a state;
#   output_state   what a run writes and reads back: checkpoints, the time series,
#                  snapshots (VTK), summary.json, LAMMPS data files, the output folder;
#   configuration  scene files (base:, --set, model slots), the scene built from one,
#                  study files;
#   running        the run driver (`pendular run`), its schedules, checkpoint policy
#                  and signals, the study runner, its collation and MPI.
set(PENDULAR_CORE_WINGS foundation engine output_state configuration running)
set(PENDULAR_CORE_WINGS ${PENDULAR_CORE_WINGS} PARENT_SCOPE)
add_library(pendular SHARED
  foundation/units.cpp
  foundation/parameters.cpp
  foundation/node_origins.cpp
  foundation/registry.cpp
  foundation/plugin_loader.cpp
  foundation/logging.cpp
  foundation/tensor.cpp
  foundation/atomic_file.cpp
  foundation/path_kind.cpp
  foundation/gsl_solvers.cpp
  foundation/cvode.cpp
  engine/material.cpp
  engine/particles.cpp
  engine/deep_overlaps.cpp
  engine/walls.cpp
  engine/neighbor_list.cpp
  engine/simd.cpp
  engine/contact_scatter.cpp
  engine/pair_geometry.cpp
  engine/thread_team.cpp
  engine/simulation.cpp
  engine/bridge_model_checks.cpp
  engine/measurements.cpp
  engine/interaction_state.cpp
  engine/internal_stress.cpp
  engine/statistics_set.cpp
  engine/packing_generator.cpp
  output_state/checkpoint.cpp
  output_state/lammps_data.cpp
  output_state/output_directory.cpp
  output_state/timeseries_writer.cpp
  output_state/snapshot_writer.cpp
  output_state/vtk_output.cpp
  output_state/run_summary.cpp
  configuration/scene_file.cpp
  configuration/scene.cpp
  configuration/study_file.cpp
  configuration/resolved_changes.cpp
  running/runner.cpp
  running/sample_schedule.cpp
  running/run_signals.cpp
  running/study_collation.cpp
  running/study_runner.cpp
  running/mpi_world.cpp
)
add_library(Pendular::pendular ALIAS pendular)
foreach(wing IN LISTS PENDULAR_CORE_WINGS)
  target_include_directories(pendular PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${wing}>)
endforeach()
target_include_directories(pendular PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pendular
  PUBLIC yaml-cpp OpenMP::OpenMP_CXX
  PRIVATE spdlog::spdlog GSL::gsl pendular_sundials nlohmann_json::nlohmann_json Eigen3::Eigen hwy::hwy ${CMAKE_DL_LIBS})
# The vector kernels give the scalar loops' bits: no contraction into fused multiply-adds
# where an instruction set has them.
set_source_files_properties(engine/contact_scatter.cpp engine/pair_geometry.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_source_files_properties(engine/simulation.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
set_target_properties(pendular PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(MPI_C_FOUND)
  target_link_libraries(pendular PRIVATE MPI::MPI_C)
  set_source_files_properties(running/mpi_world.cpp PROPERTIES COMPILE_DEFINITIONS PENDULAR_HAVE_MPI)
endif()
