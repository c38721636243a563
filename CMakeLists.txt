cmake_minimum_required(VERSION 3.22)
project(proreff C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# ccache, when installed, shares compiled objects between build folders (e.g. git worktrees).
find_program(PROREFF_CCACHE ccache)
if(PROREFF_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${PROREFF_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PROREFF_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(PROREFF_WITH_TORCH "Build the TorchScript encoder (LibTorch)" ON)
option(PROREFF_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# AddressSanitizer + UndefinedBehaviorSanitizer on every target (scripts/sanitize.sh builds
# build-asan/ with it, compiled by clang). Any UB report aborts. float-cast-overflow (a NaN or huge
# float cast to an index) is named too: GCC's -fsanitize=undefined leaves it out.
option(PROREFF_SANITIZE "Build with AddressSanitizer and UBSan (scripts/sanitize.sh)" OFF)
if(PROREFF_SANITIZE)
  set(PROREFF_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow
      -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer)
  add_compile_options(${PROREFF_SANITIZE_FLAGS})
  add_link_options(${PROREFF_SANITIZE_FLAGS})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
if(PROREFF_WITH_TORCH)
  find_package(Torch 1.13 REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(renderer)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
