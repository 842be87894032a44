add_executable(pendular_app main.cpp cmd_run.cpp cmd_plugins.cpp cmd_bridge.cpp cmd_verify.cpp cmd_sff.cpp cmd_study.cpp out_folder.cpp progress.cpp)
set_target_properties(pendular_app PROPERTIES OUTPUT_NAME pendular RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pendular_app PRIVATE pendular pendular_plugins pendular_verification spdlog::spdlog
  CLI11::CLI11 yaml-cpp nlohmann_json::nlohmann_json)
