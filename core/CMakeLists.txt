file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shader/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tune/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/check/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)

find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)  # aolab tune's local search

add_library(aolab_core SHARED ${core_sources} $<TARGET_OBJECTS:aolab_glad>)
add_library(aolab::core ALIAS aolab_core)
target_include_directories(aolab_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
         $<BUILD_INTERFACE:${GLAD_OUT}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aolab_core
  PUBLIC glm::glm
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json glfw PkgConfig::OSMESA PkgConfig::EGL PkgConfig::STB TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader embree PkgConfig::NLOPT Threads::Threads ${CMAKE_DL_LIBS})
# io/install_layout.cpp: a build-tree library knows its trees; an installed one finds the rest of the
# install relative to its own folder.
file(RELATIVE_PATH lib_to_plugins /${CMAKE_INSTALL_LIBDIR} /${AOLAB_PLUGIN_INSTALL_DIR})
file(RELATIVE_PATH lib_to_data /${CMAKE_INSTALL_LIBDIR} /${AOLAB_DATA_INSTALL_DIR})
target_compile_definitions(aolab_core PRIVATE
  AOLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AOLAB_BUILD_CORE_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  AOLAB_BUILD_PLUGIN_DIR="${AOLAB_PLUGIN_OUTPUT_DIR}"
  AOLAB_LIB_TO_PLUGINS="${lib_to_plugins}"
  AOLAB_LIB_TO_DATA="${lib_to_data}")
target_compile_features(aolab_core PUBLIC cxx_std_20)
set_target_properties(aolab_core PROPERTIES OUTPUT_NAME aolab_core EXPORT_NAME core)  # aolab::core, installed too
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
target_link_libraries(aolab PRIVATE aolab_core aolab_viewer yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11)
# An installed aolab finds its libaolab_core beside it, wherever the prefix is copied.
file(RELATIVE_PATH bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(aolab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  INSTALL_RPATH "$ORIGIN/${bin_to_lib}")
aolab_warnings(aolab)

install(TARGETS aolab)
install(TARGETS aolab_core EXPORT aolabTargets)
install(DIRECTORY include/aolab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
