find_package(GTest REQUIRED)
include(GoogleTest)

# Test-only plugins (tests/plugins/<name>/), built into a folder of their own so the real plugin
# folder stays clean; their shaders are found through AOLAB_SHADER_PATH=tests/plugins.
set(AOLAB_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
set(test_plugins wrong_abi depth_only tint tap_count)
foreach(name IN LISTS test_plugins)
  add_library(aolab_test_${name} MODULE plugins/${name}/${name}.cpp)
  target_link_libraries(aolab_test_${name} PRIVATE aolab::core)
  set_target_properties(aolab_test_${name} PROPERTIES PREFIX "" OUTPUT_NAME aolab_${name}
    LIBRARY_OUTPUT_DIRECTORY ${AOLAB_TEST_PLUGIN_DIR} CXX_VISIBILITY_PRESET hidden)
  list(APPEND test_plugin_targets aolab_test_${name})
endforeach()

# The second version of `tint`, under the same file name in a folder of its own: what a rebuild of
# the plugin leaves, for the reload tests.
set(AOLAB_TEST_PLUGIN_V2_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_plugins_v2)
add_library(aolab_test_tint_v2 MODULE plugins/tint/tint.cpp)
target_compile_definitions(aolab_test_tint_v2 PRIVATE TINT_V2)
target_link_libraries(aolab_test_tint_v2 PRIVATE aolab::core)
set_target_properties(aolab_test_tint_v2 PROPERTIES PREFIX "" OUTPUT_NAME aolab_tint
  LIBRARY_OUTPUT_DIRECTORY ${AOLAB_TEST_PLUGIN_V2_DIR} CXX_VISIBILITY_PRESET hidden)
list(APPEND test_plugin_targets aolab_test_tint_v2)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(aolab_tests ${test_sources})
target_include_directories(aolab_tests PRIVATE ${CMAKE_SOURCE_DIR}/core)
target_link_libraries(aolab_tests PRIVATE aolab_core aolab_viewer yaml-cpp nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(aolab_tests PRIVATE
  AOLAB_TEST_PLUGIN_DIR="${AOLAB_TEST_PLUGIN_DIR}"
  AOLAB_TEST_PLUGIN_V2_DIR="${AOLAB_TEST_PLUGIN_V2_DIR}"
  AOLAB_BUILD_PLUGIN_DIR="${AOLAB_PLUGIN_OUTPUT_DIR}"
  AOLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AOLAB_CLI="$<TARGET_FILE:aolab>")
add_dependencies(aolab_tests aolab ${test_plugin_targets})
aolab_warnings(aolab_tests)
gtest_discover_tests(aolab_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# An install copied away from the build renders, and a plugin skeleton builds against it.
add_test(NAME InstallStandsAlone COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(InstallStandsAlone PROPERTIES TIMEOUT 180)

# Every include of core/ runs up the order of the rooms in docs/architecture.md.
add_test(NAME IncludesRunUpTheRooms COMMAND ${CMAKE_SOURCE_DIR}/scripts/include-graph.sh --check ${CMAKE_SOURCE_DIR})

# The viewer in a window, frame by frame (under Xvfb): a process of its own, apart from the OSMesa
# context of aolab_tests.
file(GLOB window_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/window/*.cpp)
add_executable(aolab_window_tests ${window_test_sources} test_support.cpp)
target_include_directories(aolab_window_tests PRIVATE ${CMAKE_SOURCE_DIR}/core ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aolab_window_tests PRIVATE aolab_core aolab_viewer glfw GTest::gtest GTest::gtest_main)
target_compile_definitions(aolab_window_tests PRIVATE
  AOLAB_TEST_PLUGIN_DIR="${AOLAB_TEST_PLUGIN_DIR}"
  AOLAB_BUILD_PLUGIN_DIR="${AOLAB_PLUGIN_OUTPUT_DIR}"
  AOLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AOLAB_CLI="$<TARGET_FILE:aolab>")
add_dependencies(aolab_window_tests aolab)
aolab_warnings(aolab_window_tests)
gtest_discover_tests(aolab_window_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
