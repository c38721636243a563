# core: the method, GL-free. Every .cpp under core/ except core/torch/ and core/pcl/ goes into
# proreff_core.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "/core/(torch|pcl)/")
add_library(proreff_core STATIC ${CORE_SOURCES})
target_include_directories(proreff_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proreff_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
                      ${OpenCV_LIBS} Threads::Threads)
target_compile_definitions(proreff_core PUBLIC PROREFF_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
if(PROREFF_FUZZ)
  # Instrument the parsers themselves, or libFuzzer gets no coverage from them.
  target_compile_options(proreff_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g)
endif()

# The field's hot loops: only this file gets -O3 -march=native and OpenMP (it renames Eigen's
# namespace so its wide-vector code never mixes with the rest). Users link the OpenMP runtime.
# -Wno-maybe-uninitialized: GCC 12 false positives inside avx512fintrin.h.
find_package(OpenMP REQUIRED COMPONENTS CXX)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/field/field_kernel.cpp PROPERTIES
                            COMPILE_OPTIONS
                            "-O3;-march=native;${OpenMP_CXX_FLAGS};-Wno-maybe-uninitialized")
target_link_libraries(proreff_core PUBLIC ${OpenMP_CXX_LIBRARIES})

# Clustering's GEMM loops (assignment to centroids): -O3 -march=native under a renamed Eigen, as
# above, without OpenMP (callers parallelise with core/util/parallel.h).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_kernel.cpp PROPERTIES
                            COMPILE_OPTIONS "-O3;-march=native;-Wno-maybe-uninitialized")

# The bfloat16 product keeps its accumulators in registers only when its block loops unroll: -O3
# (the AVX-512 code is selected by target attributes and a CPU check, so the baseline
# instruction set stays).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/field/bf16_gemm.cpp PROPERTIES
                            COMPILE_OPTIONS "-O3")

# The float16 row check runs on every cloud open and every map observation: -O3 vectorises it
# (7x: 0.19 -> 0.03 s for a 382k x 768 cloud), with the baseline instruction set so the binary
# runs on every x86-64.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/io/half_rows.cpp PROPERTIES
                            COMPILE_OPTIONS "-O3")

# LibTorch is confined to core/torch/ (one slow translation unit per file).
file(GLOB TORCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/torch/*.cpp)
if(PROREFF_WITH_TORCH AND TORCH_SOURCES)
  add_library(proreff_torch STATIC ${TORCH_SOURCES})
  target_link_libraries(proreff_torch PUBLIC proreff_core ${TORCH_LIBRARIES})
  target_compile_options(proreff_torch PRIVATE ${TORCH_CXX_FLAGS})
  target_compile_definitions(proreff_torch PUBLIC PROREFF_HAS_TORCH=1)
endif()

# PCL is confined to core/pcl/ (its io for PCD and PLY files; ~8 s a translation unit).
file(GLOB PCL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pcl/*.cpp)
add_library(proreff_pcl STATIC ${PCL_SOURCES})
target_link_libraries(proreff_pcl PUBLIC proreff_core PRIVATE ${PCL_LIBRARIES})
target_include_directories(proreff_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(proreff_pcl PRIVATE ${PCL_DEFINITIONS})
