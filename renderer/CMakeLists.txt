# renderer: the only layer that touches OpenGL. OSMesa exports every gl* symbol, so the
# renderer is built with GL_GLEXT_PROTOTYPES and links OSMesa; GLFW provides the window.
file(GLOB_RECURSE RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proreff_renderer STATIC ${RENDERER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
set_target_properties(proreff_renderer PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(proreff_renderer PUBLIC proreff_core PkgConfig::OSMESA glfw)
target_compile_definitions(proreff_renderer PUBLIC GL_GLEXT_PROTOTYPES)
