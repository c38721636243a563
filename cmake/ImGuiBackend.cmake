# proreff_imgui_backend: Dear ImGui's OpenGL3 backend compiled from the Debian example sources
# against our own GL loader (renderer/gl_api.h, force-included, IMGUI_IMPL_OPENGL_LOADER_CUSTOM),
# so the same function pointers serve ImGui in a GLFW window and in an OSMesa context. It replaces
# the prebuilt imgui_impl_opengl3.o of libimgui.a (that one cannot load GL on OSMesa); libimgui.a
# still provides the ImGui core and the GLFW platform backend. Include once from the top level
# after add_subdirectory(renderer); link proreff_imgui_backend.
if(TARGET proreff_imgui_backend)
  return()
endif()
set(PROREFF_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Folder holding imgui_impl_opengl3.cpp")
if(NOT EXISTS ${PROREFF_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
  message(FATAL_ERROR "imgui_impl_opengl3.cpp not found in ${PROREFF_IMGUI_BACKENDS_DIR} "
                      "(install libimgui-dev or set PROREFF_IMGUI_BACKENDS_DIR)")
endif()
add_library(proreff_imgui_backend STATIC ${PROREFF_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_compile_definitions(proreff_imgui_backend PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(proreff_imgui_backend PRIVATE
  "SHELL:-include ${PROJECT_SOURCE_DIR}/renderer/gl_api.h" -w)
target_include_directories(proreff_imgui_backend PUBLIC /usr/include/imgui/backends)
target_link_libraries(proreff_imgui_backend PUBLIC proreff_renderer PkgConfig::IMGUI)
