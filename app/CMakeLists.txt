# app: the `proreff` command line and the studio. The only layer that touches ImGui.
include(${PROJECT_SOURCE_DIR}/cmake/ImGuiBackend.cmake)

# The studio as a library: `proreff view` runs it, tests/studio drives it in-process (its state
# and the pixels it renders, headless through OSMesa).
file(GLOB STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
add_library(proreff_studio STATIC ${STUDIO_SOURCES})
target_link_libraries(proreff_studio PUBLIC proreff_renderer proreff_pcl proreff_imgui_backend glfw
                      fmt::fmt)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(proreff ${APP_SOURCES})
target_link_libraries(proreff PRIVATE proreff_studio CLI11::CLI11)
if(TARGET proreff_torch)
  target_link_libraries(proreff PRIVATE proreff_torch)
endif()
