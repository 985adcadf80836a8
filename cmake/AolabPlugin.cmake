# aolab_add_plugin(NAME SOURCES...) builds one plugin, in the aolab tree or in any project that
# found the installed SDK with find_package(aolab): a shared library aolab_<NAME>.so, linked against
# aolab::core, with only its entry point visible, in AOLAB_PLUGIN_OUTPUT_DIR (default
# <build>/plugins). Its shaders are the .vert, .frag and .glsl files beside its first source. The
# host looks for a plugin's shaders in `shaders/` beside the library, so the build links
# <output>/shaders/<NAME> to the plugin's source folder (an edited shader needs no rebuild), and
# `install` puts the library in AOLAB_PLUGIN_INSTALL_DIR (default lib/aolab/plugins: an aolab
# installed to the same prefix finds it) with the shaders in <that folder>/shaders/<NAME>/.
include(${CMAKE_CURRENT_LIST_DIR}/AolabWarnings.cmake)

function(aolab_add_plugin name)
  if(NOT AOLAB_PLUGIN_OUTPUT_DIR)
    set(AOLAB_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
  endif()
  if(NOT AOLAB_PLUGIN_INSTALL_DIR)
    set(AOLAB_PLUGIN_INSTALL_DIR lib/aolab/plugins)
  endif()
  set(target aolab_plugin_${name})
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE aolab::core)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME aolab_${name}
    LIBRARY_OUTPUT_DIRECTORY ${AOLAB_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden)
  aolab_warnings(${target})
  # GCC gives some template statics (std::to_string's digit table) STB_GNU_UNIQUE binding, with
  # which glibc never unloads the library: a plugin replaced by a reload could not be closed.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  if(TARGET aolab)
    add_dependencies(aolab ${target})
  endif()
  set_property(GLOBAL APPEND PROPERTY AOLAB_PLUGIN_TARGETS ${target})  # what the fuzz targets load
  install(TARGETS ${target} LIBRARY DESTINATION ${AOLAB_PLUGIN_INSTALL_DIR})

  list(GET ARGN 0 first_source)
  get_filename_component(folder ${first_source} ABSOLUTE)
  get_filename_component(folder ${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${AOLAB_PLUGIN_OUTPUT_DIR}/shaders)
  file(CREATE_LINK ${folder} ${AOLAB_PLUGIN_OUTPUT_DIR}/shaders/${name} SYMBOLIC)
  file(GLOB shaders ${folder}/*.vert ${folder}/*.frag ${folder}/*.glsl)
  install(FILES ${shaders} DESTINATION ${AOLAB_PLUGIN_INSTALL_DIR}/shaders/${name})
endfunction()

# A plugin folder without a CMakeLists.txt: every .cpp in it is the plugin, named after the folder.
function(aolab_add_plugin_folder dir)
  get_filename_component(name ${dir} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    aolab_add_plugin(${name} ${sources})
  endif()
endfunction()
