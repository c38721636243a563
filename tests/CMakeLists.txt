# Test binaries, one per layer; every .cpp in a folder joins that folder's binary.
include(GoogleTest)
set(PROREFF_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

# Tests of a binary are discovered one by one (labelled with the binary's name, so that
# `ctest -L proreff_core_tests` runs one binary's); WHOLE runs the binary as one CTest test (for
# binaries whose start-up is expensive, like LibTorch's ~3 s).
function(proreff_test_binary name dir)
  cmake_parse_arguments(T "WHOLE" "" "" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${T_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  add_dependencies(${name} proreff)  # tests may run the command line
  target_compile_definitions(${name} PRIVATE
    PROREFF_SHARED_DATA="${PROREFF_SHARED_DATA}"
    PROREFF_TEST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    PROREFF_BINARY="$<TARGET_FILE:proreff>")
  if(T_WHOLE)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${name})
  endif()
endfunction()

proreff_test_binary(proreff_core_tests core proreff_core)
proreff_test_binary(proreff_renderer_tests renderer proreff_renderer)
proreff_test_binary(proreff_app_tests app proreff_core)
# The studio in-process (its state and rendered pixels), on tests/app's hand-made world.
proreff_test_binary(proreff_studio_tests studio proreff_studio)
target_include_directories(proreff_studio_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app)
# The command line in-process (runCli in forked children): every verb's options walked from
# CLI11's own metadata, each tried with bad values.
proreff_test_binary(proreff_cli_tests cli proreff_cli)
if(TARGET proreff_torch)
  proreff_test_binary(proreff_torch_tests torch WHOLE proreff_torch)
  # Every verb on a Matterport3D-layout folder with TorchScript encoders made by the test.
  proreff_test_binary(proreff_matterport_tests matterport WHOLE proreff_torch proreff_core)
  target_include_directories(proreff_matterport_tests PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/app ${CMAKE_CURRENT_SOURCE_DIR}/torch)
endif()
# The PCD / PLY export, read back with PCL's own io (PCL's headers only in tests/pcl/).
proreff_test_binary(proreff_pcl_tests pcl proreff_pcl ${PCL_LIBRARIES})
target_include_directories(proreff_pcl_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# The fuzz targets in every build, each driven for a few seconds of random mutations of its seed
# corpus by tests/fuzz/smoke_driver.cpp (PROREFF_FUZZ_SECONDS, default 20): a regression that
# crashes a parser fails CTest. PROREFF_FUZZ below builds them for libFuzzer instead.
set(PROREFF_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz smoke test runs")
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
add_custom_target(fuzz_smokes)  # every smoke driver (scripts/sanitize.sh builds only these)
foreach(spec "npy_fuzz|corpus/npy|-" "safetensors_fuzz|corpus/safetensors|-"
             "house_fuzz|corpus/house|house.dict" "conf_fuzz|corpus/conf|conf.dict"
             "connectivity_fuzz|connectivity_corpus|connectivity.dict"
             "search_files_fuzz|corpus/search_files|search_files.dict"
             "cloud_contents_fuzz|corpus/cloud_contents|cloud_contents.dict")
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 n)
  list(GET parts 1 corpus)
  list(GET parts 2 dict)
  string(REPLACE "_fuzz" "_smoke" smoke ${n})
  add_executable(${smoke} ${fuzz_dir}/${n}.cpp ${fuzz_dir}/smoke_driver.cpp)
  target_link_libraries(${smoke} PRIVATE proreff_core)
  add_dependencies(fuzz_smokes ${smoke})
  if(NOT dict STREQUAL "-")
    set(dict ${fuzz_dir}/${dict})
  endif()
  add_test(NAME fuzz_smoke_${n} COMMAND ${smoke} ${fuzz_dir}/${corpus} ${dict}
           ${PROREFF_FUZZ_SECONDS} 1 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz_smoke_${n} PROPERTIES LABELS fuzz_smoke)
endforeach()

if(PROREFF_FUZZ)
  file(GLOB fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
  foreach(f ${fuzzers})
    get_filename_component(n ${f} NAME_WE)
    add_executable(${n} ${f})
    target_link_libraries(${n} PRIVATE proreff_core)
    target_compile_options(${n} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${n} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

# Dear ImGui's OpenGL3 backend on our loader: it must draw in an OSMesa context and (under a
# display, e.g. xvfb-run) in a GLFW window. Proves the app's ImGui build works headless.
include(${PROJECT_SOURCE_DIR}/cmake/ImGuiBackend.cmake)
file(GLOB IMGUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/renderer/imgui/*.cpp)
add_executable(proreff_imgui_backend_tests ${IMGUI_TEST_SOURCES})
target_link_libraries(proreff_imgui_backend_tests PRIVATE proreff_imgui_backend
                      GTest::gtest GTest::gtest_main)
gtest_discover_tests(proreff_imgui_backend_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_test(NAME Layering.IncludesGoOneWay
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludeDirection.cmake)
# Every file a verb writes goes through the output policy's writers (issue 26): a raw ofstream,
# imwrite, fopen or rename outside core/io fails here.
add_test(NAME OutputPolicy.NoWritesAroundTheWriters
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckWritesThroughPolicy.cmake)
add_test(NAME RendererLinkage.NoDirectGlCalls
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                 "-DFILES=$<TARGET_FILE:proreff_renderer>;$<TARGET_FILE:proreff_imgui_backend>"
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckNoDirectGl.cmake)
