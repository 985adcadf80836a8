# aolab_add_plugin(NAME SOURCES...) builds one plugin: a shared library named aolab_<NAME>.so in the
# build's plugin folder, linked against the SDK (aolab_core). Shaders stay in the plugin's folder
# and are found there through the host's shader search path.
function(aolab_add_plugin name)
  set(target aolab_plugin_${name})
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE aolab::core)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME aolab_${name}
    LIBRARY_OUTPUT_DIRECTORY ${AOLAB_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden)
  aolab_warnings(${target})
  add_dependencies(aolab ${target})
  set_property(GLOBAL APPEND PROPERTY AOLAB_PLUGIN_TARGETS ${target})
  install(TARGETS ${target} LIBRARY DESTINATION ${AOLAB_PLUGIN_INSTALL_DIR})
  file(GLOB shaders ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
                    ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
  install(FILES ${shaders} DESTINATION ${AOLAB_DATA_INSTALL_DIR}/plugins/${name})
endfunction()

# A plugin folder without a CMakeLists.txt: every .cpp in it is the plugin.
function(aolab_add_plugin_folder dir)
  get_filename_component(name ${dir} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    aolab_add_plugin(${name} ${sources})
  endif()
endfunction()
