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

option(AOLAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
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

function(aolab_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(AOLAB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)  # libglvnd's libEGL: the vendor (Mesa, NVIDIA) is found at run time
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

include(cmake/Glad.cmake)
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
install(PROGRAMS scripts/report.py DESTINATION ${AOLAB_DATA_INSTALL_DIR}/scripts)

if(AOLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AOLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
