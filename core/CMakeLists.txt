# libpendular: the engine core (interfaces, registry, parameters, configuration,
# logging, the GSL and SUNDIALS wrappers). A shared library, so that the program and
# plugin libraries loaded at run time share one registry.
add_library(pendular SHARED
  units.cpp
  parameters.cpp
  registry.cpp
  plugin_loader.cpp
  logging.cpp
  gsl_solvers.cpp
  scene_file.cpp
  material.cpp
  particles.cpp
  lammps_data.cpp
  walls.cpp
  neighbor_list.cpp
  simulation.cpp
  runner.cpp
  output_directory.cpp
  timeseries_writer.cpp
  sample_schedule.cpp
  snapshot_writer.cpp
  run_summary.cpp
  run_signals.cpp
  checkpoint.cpp
  vtk_output.cpp
  measurements.cpp
  interaction_state.cpp
  internal_stress.cpp
  tensor.cpp
  statistics_set.cpp
  packing_generator.cpp
  scene.cpp
  cvode.cpp
  study_file.cpp
  study_collation.cpp
  study_runner.cpp
  mpi_world.cpp
)
add_library(Pendular::pendular ALIAS pendular)
target_include_directories(pendular PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pendular
  PUBLIC yaml-cpp OpenMP::OpenMP_CXX
  PRIVATE spdlog::spdlog GSL::gsl pendular_sundials nlohmann_json::nlohmann_json Eigen3::Eigen ${CMAKE_DL_LIBS})
set_target_properties(pendular PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(MPI_C_FOUND)
  target_link_libraries(pendular PRIVATE MPI::MPI_C)
  set_source_files_properties(mpi_world.cpp PROPERTIES COMPILE_DEFINITIONS PENDULAR_HAVE_MPI)
endif()
