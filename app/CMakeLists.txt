# app: the `proreff` command line and the studio. The only layer that touches ImGui.
include(${PROJECT_SOURCE_DIR}/cmake/ImGuiBackend.cmake)
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
add_executable(proreff ${APP_SOURCES})
target_link_libraries(proreff PRIVATE proreff_renderer proreff_pcl proreff_imgui_backend glfw
                      CLI11::CLI11 fmt::fmt)
if(TARGET proreff_torch)
  target_link_libraries(proreff PRIVATE proreff_torch)
endif()
