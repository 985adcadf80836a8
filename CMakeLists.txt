cmake_minimum_required(VERSION 3.25)
project(aolab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(AOLAB_BUILD_TESTS "Build the test suite" ON)
option(AOLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(AOLAB_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; scripts/fuzz.sh)" OFF)

if(AOLAB_SANITIZE)
  # Any UB report aborts, so it fails the test that caused it instead of scrolling past.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AOLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AOLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzzers; they link libFuzzer themselves
endif()

include(GNUInstallDirs)
set(AOLAB_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
set(AOLAB_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/aolab/plugins)
set(AOLAB_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/aolab)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)  # libglvnd's libEGL: the vendor (Mesa, NVIDIA) is found at run time
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

include(cmake/Glad.cmake)
include(cmake/AolabWarnings.cmake)
include(cmake/AolabPlugin.cmake)

add_subdirectory(core)

file(GLOB plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/plugins/*)
foreach(dir IN LISTS plugin_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  elseif(IS_DIRECTORY ${dir})
    aolab_add_plugin_folder(${dir})
  endif()
endforeach()

install(DIRECTORY shaders/ DESTINATION ${AOLAB_DATA_INSTALL_DIR}/shaders)
install(DIRECTORY configs/ DESTINATION ${AOLAB_DATA_INSTALL_DIR}/configs)
install(PROGRAMS scripts/report.py scripts/tune_chart.py DESTINATION ${AOLAB_DATA_INSTALL_DIR}/scripts)
install(FILES scripts/stability_charts.py DESTINATION ${AOLAB_DATA_INSTALL_DIR}/scripts)

# The SDK: find_package(aolab) and pkg-config --cflags --libs aolab.
include(CMakePackageConfigHelpers)
set(AOLAB_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aolab)
install(EXPORT aolabTargets NAMESPACE aolab:: DESTINATION ${AOLAB_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/aolabConfig.cmake.in ${CMAKE_BINARY_DIR}/aolabConfig.cmake
  INSTALL_DESTINATION ${AOLAB_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/aolabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/aolabConfig.cmake ${CMAKE_BINARY_DIR}/aolabConfigVersion.cmake
              cmake/AolabPlugin.cmake cmake/AolabWarnings.cmake
        DESTINATION ${AOLAB_CMAKE_INSTALL_DIR})
file(RELATIVE_PATH PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(cmake/aolab.pc.in ${CMAKE_BINARY_DIR}/aolab.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/aolab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(AOLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AOLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
