add_library(pendular_verification STATIC
  suite.cpp
  groups.cpp
  bridge_checks.cpp
  bridge_stability.cpp
  engine_checks.cpp
  contact_checks.cpp
  local_damping_checks.cpp
  cvode_integrator_checks.cpp
  synthetic_assembly.cpp
  statistics_checks.cpp
  sff_checks.cpp
)
target_include_directories(pendular_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(pendular_verification PUBLIC pendular PRIVATE yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json)
