# The OpenGL 4.5 core loader is generated at configure time by glad 2 (Debian's python3-glad).
# --reproducible uses the specification bundled with glad instead of fetching one.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
if(NOT EXISTS ${GLAD_OUT}/src/gl.c)
  message(STATUS "Generating the OpenGL 4.5 core loader with glad")
  execute_process(
    COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --extensions= --out-path ${GLAD_OUT} c
    RESULT_VARIABLE glad_result OUTPUT_QUIET ERROR_VARIABLE glad_error)
  if(NOT glad_result EQUAL 0 OR NOT EXISTS ${GLAD_OUT}/src/gl.c)
    message(FATAL_ERROR "glad failed to generate the OpenGL loader: ${glad_error}")
  endif()
endif()
add_library(aolab_glad OBJECT ${GLAD_OUT}/src/gl.c)
target_include_directories(aolab_glad PUBLIC $<BUILD_INTERFACE:${GLAD_OUT}/include>)
set_target_properties(aolab_glad PROPERTIES C_VISIBILITY_PRESET default)
