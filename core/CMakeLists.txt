file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shader/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)

find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(aolab_core SHARED ${core_sources} $<TARGET_OBJECTS:aolab_glad>)
add_library(aolab::core ALIAS aolab_core)
target_include_directories(aolab_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
         $<BUILD_INTERFACE:${GLAD_OUT}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aolab_core
  PUBLIC glm::glm
  PRIVATE yaml-cpp glfw PkgConfig::OSMESA PkgConfig::EGL PkgConfig::STB TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader embree Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(aolab_core PRIVATE
  AOLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AOLAB_BUILD_PLUGIN_DIR="${AOLAB_PLUGIN_OUTPUT_DIR}"
  AOLAB_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${AOLAB_PLUGIN_INSTALL_DIR}"
  AOLAB_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${AOLAB_DATA_INSTALL_DIR}")
set_target_properties(aolab_core PROPERTIES OUTPUT_NAME aolab_core)
aolab_warnings(aolab_core)

# The viewer: the window, Dear ImGui and its panels. Only the aolab command (and the tests) link it,
# so plugins and the SDK never depend on ImGui.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_library(aolab_viewer STATIC ${viewer_sources})
target_include_directories(aolab_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aolab_viewer PUBLIC aolab_core PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
aolab_warnings(aolab_viewer)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(aolab ${cli_sources})
target_include_directories(aolab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aolab PRIVATE aolab_core aolab_viewer yaml-cpp)
set_target_properties(aolab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
aolab_warnings(aolab)

install(TARGETS aolab aolab_core)
install(DIRECTORY include/aolab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
