# Installation and the CMake package, so that a plugin built outside this tree can do
#
#   find_package(Pendular REQUIRED)
#   add_library(myplugin MODULE myplugin.cpp)
#   target_link_libraries(myplugin PRIVATE Pendular::pendular)
#
# Installed: libpendular (exported as Pendular::pendular), its public headers
# (core/<wing>/pendular/**.hpp -> include/pendular/), the `pendular` program and
# libpendular_plugins (the built-in plugins the program needs at run time), plus
# lib/cmake/Pendular/{PendularConfig,PendularConfigVersion,PendularTargets}.cmake.
#
# Included at the end of the top-level CMakeLists.txt, once every target exists.
include(CMakePackageConfigHelpers)

set(PENDULAR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/Pendular"
    CACHE STRING "Where PendularConfig.cmake is installed, relative to the prefix")
mark_as_advanced(PENDULAR_INSTALL_CMAKEDIR)

# Relocatable RPATHs: the install tree works wherever `cmake --install --prefix`
# puts it. The program finds lib/ from bin/, libpendular_plugins finds libpendular
# beside itself. The absolute configure-time prefix (CMAKE_INSTALL_RPATH, set at the
# top level) stays as a fallback, and CMAKE_INSTALL_RPATH_USE_LINK_PATH adds the
# directories of dependencies found outside the system paths.
file(RELATIVE_PATH _pendular_bin_to_lib "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(pendular_app PROPERTIES
  INSTALL_RPATH "$ORIGIN/${_pendular_bin_to_lib};${CMAKE_INSTALL_RPATH}")
set_target_properties(pendular pendular_plugins PROPERTIES
  INSTALL_RPATH "$ORIGIN;${CMAKE_INSTALL_RPATH}")
unset(_pendular_bin_to_lib)

install(TARGETS pendular
  EXPORT PendularTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The built-in plugins and the program are not part of the link interface a plugin
# author needs; they are installed, not exported.
install(TARGETS pendular_plugins
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS pendular_app
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every public header, numerics/ included: each wing of core/ has its own include root
# holding pendular/; installed, they make one include/pendular.
foreach(wing IN LISTS PENDULAR_CORE_WINGS)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/${wing}/pendular
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(EXPORT PendularTargets
  NAMESPACE Pendular::
  FILE PendularTargets.cmake
  DESTINATION ${PENDULAR_INSTALL_CMAKEDIR})

set(_pendular_config_in "${PROJECT_BINARY_DIR}/cmake/PendularConfig.cmake.in")
file(WRITE "${_pendular_config_in}" [=[
# PendularConfig.cmake: the Pendular DEM framework, for plugins built outside its tree.
#   find_package(Pendular REQUIRED)
#   target_link_libraries(myplugin PRIVATE Pendular::pendular)
# Pendular::pendular carries the include directory (<pendular/plugin_api.hpp>) and
# the core's public dependency, yaml-cpp. A plugin library must be built with the
# same compiler and C++ standard library as the installed program; the plugin
# interface version is checked when the library is loaded
# (PENDULAR_PLUGIN_ABI_VERSION in <pendular/plugin_api.hpp>).
@PACKAGE_INIT@

include(CMakeFindDependencyMacro)
find_dependency(yaml-cpp)
find_dependency(OpenMP)

include("${CMAKE_CURRENT_LIST_DIR}/PendularTargets.cmake")

set_and_check(Pendular_INCLUDE_DIR "@PACKAGE_CMAKE_INSTALL_INCLUDEDIR@")
# The installed `pendular` program (for tests of a plugin: pendular --plugin lib.so ...).
set(Pendular_EXECUTABLE "@PACKAGE_CMAKE_INSTALL_BINDIR@/pendular")
check_required_components(Pendular)
]=])
configure_package_config_file("${_pendular_config_in}"
  "${PROJECT_BINARY_DIR}/cmake/PendularConfig.cmake"
  INSTALL_DESTINATION ${PENDULAR_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
unset(_pendular_config_in)

# 0.x: a new minor version may change the plugin interface, so only the same
# major.minor satisfies a request (the loader also checks the ABI version).
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/PendularConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)

install(FILES
  "${PROJECT_BINARY_DIR}/cmake/PendularConfig.cmake"
  "${PROJECT_BINARY_DIR}/cmake/PendularConfigVersion.cmake"
  DESTINATION ${PENDULAR_INSTALL_CMAKEDIR})
