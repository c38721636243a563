# app: the `proreff` command line and the studio. The only layer that touches ImGui.
include(${PROJECT_SOURCE_DIR}/cmake/ImGuiBackend.cmake)

# The studio as a library: `proreff view` runs it, tests/studio drives it in-process (its state
# and the pixels it renders, headless through OSMesa).
file(GLOB STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
add_library(proreff_studio STATIC ${STUDIO_SOURCES})
target_link_libraries(proreff_studio PUBLIC proreff_renderer proreff_pcl proreff_imgui_backend glfw
                      fmt::fmt)

# The command line without main(): an OBJECT library, so that every verb's static registration
# (PROREFF_VERB, PROREFF_BENCH) links into `proreff` and into tests/cli, which runs the command
# line in-process (runCli, app/cli.h) and walks its options.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(proreff_cli OBJECT ${APP_SOURCES})
target_link_libraries(proreff_cli PUBLIC proreff_studio CLI11::CLI11)
if(TARGET proreff_torch)
  target_link_libraries(proreff_cli PUBLIC proreff_torch)
endif()
add_executable(proreff main.cpp)
target_link_libraries(proreff PRIVATE proreff_cli)
