# libpendular_plugins: the built-in plugins. Each registers itself with one line next
# to its definition; the core never includes them.
add_library(pendular_plugins SHARED
  bridge/none.cpp
  bridge/solution_branch.cpp
  bridge/toroidal_geometry.cpp
  bridge/toroidal.cpp
  bridge/young_laplace.cpp
  bridge/tabulated.cpp
  bridge/tabulated_vector.cpp
  contact/hertz_mindlin.cpp
  contact/hertz_mindlin_vector.cpp
  contact/linear.cpp
  integrator/velocity_verlet.cpp
  integrator/local_damping.cpp
  integrator/cvode_reference.cpp
  stage/radius_expansion.cpp
  stage/isotropic_compression.cpp
  stage/triaxial_compression.cpp
  statistics/directional_statistics.cpp
  statistics/stress_decomposition.cpp
  statistics/coordination.cpp
  statistics/fabric.cpp
  statistics/force_fabric.cpp
  statistics/independence.cpp
  statistics/sff.cpp
  builtin_anchor.cpp
)
target_include_directories(pendular_plugins PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendular_plugins PUBLIC pendular PRIVATE spdlog::spdlog GSL::gsl pendular_sundials hwy::hwy)
# The vector kernels keep the scalar laws' rounding: no fused multiply-adds.
set_source_files_properties(contact/hertz_mindlin_vector.cpp bridge/tabulated_vector.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
