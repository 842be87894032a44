# Every dependency is a Debian package (scripts/install-deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 QUIET)
find_package(nlohmann_json 3 REQUIRED)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED)
# Google Highway (libhwy-dev): the vector force kernels, compiled for each x86 (or
# Arm, ...) instruction set and dispatched at run time to the best one present.
find_package(hwy 1.0 REQUIRED)

# SUNDIALS' own CMake config lists optional back-ends (PETSc, hypre) that Debian's
# -dev package does not install, so locate the two libraries CVODE needs directly.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
find_library(SUNDIALS_CVODE_LIB sundials_cvode REQUIRED)
find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial REQUIRED)
add_library(pendular_sundials INTERFACE)
target_include_directories(pendular_sundials INTERFACE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(pendular_sundials INTERFACE ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB})

if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# MPI (Debian libopenmpi-dev + openmpi-bin) for `pendular study --mpi`: built in when
# found; without it the build is complete and --mpi says it is not built in.
option(PENDULAR_WITH_MPI "Build `pendular study --mpi` when MPI is found" ON)
if(PENDULAR_WITH_MPI)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(MPI_C_FOUND)
  message(STATUS "MPI found (${MPI_C_LIBRARIES}): pendular study --mpi built in; mpiexec: ${MPIEXEC_EXECUTABLE}")
else()
  message(STATUS "MPI not found or disabled: pendular study --mpi is not built in")
endif()
