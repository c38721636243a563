# renderer: the only layer that touches OpenGL. Every GL call goes through our loader
# (renderer/gl_api.h), so one binary drives both an OSMesa context and a GLFW window.
file(GLOB_RECURSE RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# Shaders: assets/shaders/*.glsl, embedded at build time as raw strings.
file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/shaders/*.glsl)
set(SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/renderer/embedded_shaders.h)
add_custom_command(
  OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/assets/shaders -DOUT=${SHADER_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

add_library(proreff_renderer STATIC ${RENDERER_SOURCES} ${SHADER_HEADER})
target_include_directories(proreff_renderer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(proreff_renderer PUBLIC proreff_core PkgConfig::OSMESA glfw)
