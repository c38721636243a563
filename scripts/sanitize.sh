#!/usr/bin/env bash
# Memory-checked tests: builds build-asan/ with AddressSanitizer and UndefinedBehaviorSanitizer
# (PROREFF_SANITIZE=ON, clang -O1 -g1, without LibTorch) and runs under them
#   proreff_core_tests   every core test;
#   proreff_app_tests    the command-line tests, which run the sanitized `proreff` binary, except
#                        the studio's (Studio*, HumanStudio: OpenGL through OSMesa or a window,
#                        tested by scripts/test.sh), BenchRender and BenchStudio (GL benchmarks);
#                        ShippedFieldTest is left out too: the shipped fields' world fingerprint
#                        is GCC's (the generator draws random numbers in function arguments,
#                        whose order of evaluation clang does not share);
#   fuzz_smoke_*         every fuzz target's smoke driver, SANITIZE_FUZZ_SECONDS each (default 5).
# The studio, renderer, PCL, LibTorch and ImGui test binaries are not built here.
# Any report fails the step: reports abort the process, and every report is also written under
# build-asan/sanitizer-logs/, which must stay empty, so that a report in a child `proreff` whose
# exit status a test does not look at fails too. Leak suppressions: tests/sanitizer/lsan.supp.
# CI runs it after scripts/test.sh (.ci/run); on its own:  bash scripts/sanitize.sh
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
dir=build-asan
fuzz_seconds=${SANITIZE_FUZZ_SECONDS:-5}
bash scripts/setup.sh

logs=$root/$dir/sanitizer-logs
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:\
check_initialization_order=1:detect_stack_use_after_return=1:log_path=$logs/report"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1:log_path=$logs/report"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"

if [ ! -f $dir/build.ninja ]; then
  # clang: GCC 12 at -O1 drops the float-cast-overflow check of a (int64_t)floor(x), the very
  # cast that turns a NaN or huge coordinate into a bad index.
  CC=clang CXX=clang++ cmake -S . -B $dir -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DPROREFF_SANITIZE=ON -DPROREFF_WITH_TORCH=OFF -DPROREFF_FUZZ_SECONDS="$fuzz_seconds"
fi
cmake -S . -B $dir -DPROREFF_FUZZ_SECONDS="$fuzz_seconds" >/dev/null
rm -rf "$logs"
mkdir -p "$logs"
# Wall and CPU time of each phase (CPU time is what a shared machine does not inflate).
TIMEFORMAT="sanitize: %0R s wall, %0U s user + %0S s sys CPU"
# The test discovery (gtest --gtest_list_tests) runs each binary under the sanitizers already.
echo "sanitize: building proreff_core_tests, proreff_app_tests (and proreff), the fuzz smokes"
time cmake --build $dir -j"$(nproc)" --target proreff_core_tests proreff_app_tests fuzz_smokes

status=0
echo "sanitize: running them"
time ctest --test-dir $dir --output-on-failure -j"$(nproc)" \
  -L '^(proreff_core_tests|proreff_app_tests|fuzz_smoke)$' \
  -E '^(Studio[A-Za-z]*|HumanStudio|BenchRender|BenchStudio|ShippedFieldTest)\.' || status=$?

reports=$(find "$logs" -type f | sort)
if [ -n "$reports" ]; then
  echo "sanitize: $(echo "$reports" | wc -l) sanitizer report(s):"
  for f in $reports; do
    echo "---- $f"
    head -c 20000 "$f"
  done
  status=1
fi
if [ $status -eq 0 ]; then
  echo "sanitize: every test passed, no sanitizer report"
else
  echo "sanitize: FAILED (a failing test or a sanitizer report above)"
fi
exit $status
