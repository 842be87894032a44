# Plugin libraries built outside the tree: the loader's refusals (GoogleTest) and the
# whole path through the installed package (a shell script). Self-contained: it needs
# only the `pendular` and `pendular_app` targets of the main build.
find_package(GTest REQUIRED)
include(GoogleTest)

# Plugin libraries for the loader's paths, as an external author would build them
# (linking libpendular only). Kept out of the install.
foreach(lib no_abi_symbol wrong_abi_version minimal_plugin)
  add_library(pendular_test_${lib} SHARED ${lib}.cpp)
  target_link_libraries(pendular_test_${lib} PRIVATE pendular)
  set_target_properties(pendular_test_${lib} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/libs)
endforeach()

# The failures an author's code can make (faulty_plugins.cpp), and two parameter tables
# the loader refuses (one source, two libraries).
add_library(pendular_test_faulty_plugins SHARED faulty_plugins.cpp)
add_library(pendular_test_table_twice SHARED bad_parameter_table.cpp)
target_compile_definitions(pendular_test_table_twice PRIVATE PENDULAR_TEST_TWICE)
add_library(pendular_test_table_default SHARED bad_parameter_table.cpp)
foreach(lib faulty_plugins table_twice table_default)
  target_link_libraries(pendular_test_${lib} PRIVATE pendular)
  set_target_properties(pendular_test_${lib} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/libs)
endforeach()

add_executable(test_plugin_loading test_plugin_loading.cpp)
target_link_libraries(test_plugin_loading PRIVATE pendular GTest::gtest GTest::gtest_main)
target_compile_definitions(test_plugin_loading PRIVATE
  PENDULAR_TEST_NO_ABI_LIB="$<TARGET_FILE:pendular_test_no_abi_symbol>"
  PENDULAR_TEST_WRONG_ABI_LIB="$<TARGET_FILE:pendular_test_wrong_abi_version>"
  PENDULAR_TEST_MINIMAL_LIB="$<TARGET_FILE:pendular_test_minimal_plugin>"
  PENDULAR_TEST_FAULTY_LIB="$<TARGET_FILE:pendular_test_faulty_plugins>"
  PENDULAR_TEST_TABLE_TWICE_LIB="$<TARGET_FILE:pendular_test_table_twice>"
  PENDULAR_TEST_TABLE_DEFAULT_LIB="$<TARGET_FILE:pendular_test_table_default>"
  PENDULAR_BIN="$<TARGET_FILE:pendular_app>" PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_plugin_loading
  pendular_test_no_abi_symbol pendular_test_wrong_abi_version pendular_test_minimal_plugin
  pendular_test_faulty_plugins pendular_test_table_twice pendular_test_table_default pendular_app)
gtest_discover_tests(test_plugin_loading TEST_PREFIX "plugin." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS plugin)

# Install to a temporary prefix, build examples/plugin against it with find_package,
# run the installed program with the plugin. Uses this build's cmake and compiler.
add_test(NAME plugin.external_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/external_plugin_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(plugin.external_package PROPERTIES
  LABELS plugin
  TIMEOUT 600
  ENVIRONMENT "CMAKE=${CMAKE_COMMAND};CXX=${CMAKE_CXX_COMPILER}")
