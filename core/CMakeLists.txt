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

# The hot kernels are built twice, for AVX2 + FMA and for AVX-512, and chosen at run time
# (core/util/cpu_features.h), so one binary runs on every x86-64 machine with AVX2 and uses
# AVX-512 where the machine has it.
set(PROREFF_AVX2_FLAGS "-mavx2;-mfma;-mf16c")
set(PROREFF_AVX512_FLAGS "${PROREFF_AVX2_FLAGS};-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl")

# The field's hot loops: only these two files get -O3 and OpenMP (each renames Eigen's namespace
# so its wide-vector code never mixes with the rest). Users link the OpenMP runtime.
# -Wno-maybe-uninitialized: GCC 12 false positives inside avx512fintrin.h.
find_package(OpenMP REQUIRED COMPONENTS CXX)
foreach(isa AVX2 AVX512)
  string(TOLOWER ${isa} lower)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/field/field_kernel_${lower}.cpp
                              PROPERTIES COMPILE_OPTIONS
                              "-O3;${PROREFF_${isa}_FLAGS};${OpenMP_CXX_FLAGS};-Wno-maybe-uninitialized")
endforeach()
target_link_libraries(proreff_core PUBLIC ${OpenMP_CXX_LIBRARIES})

# Clustering's GEMM loops (assignment to centroids): -O3 under a renamed Eigen, built twice, for
# AVX2 + FMA and for AVX-512, and chosen at run time (core/util/cpu_features.h), so the binary
# runs on every x86-64 machine with AVX2; without OpenMP (callers parallelise with
# core/util/parallel.h).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_kernel_avx2.cpp PROPERTIES
                            COMPILE_OPTIONS "-O3;${PROREFF_AVX2_FLAGS};-Wno-maybe-uninitialized")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cluster/cluster_kernel_avx512.cpp PROPERTIES
                            COMPILE_OPTIONS "-O3;${PROREFF_AVX512_FLAGS};-Wno-maybe-uninitialized")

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
