#pragma once
// `proreff bench NAME`: each benchmark registers itself with PROREFF_BENCH(name, setupFn); setupFn
// receives the `bench NAME` subcommand to add its options and callback. A benchmark prints one
// JSON line of figures on stdout (progress, if any, goes to stderr).
#include <time.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace proreff::app {

using BenchSetup = void (*)(CLI::App& bench);

std::vector<std::pair<std::string, BenchSetup>>& registeredBenches();

/// CPU seconds used by the whole process so far (all threads): figures that stay fair on a busy
/// machine.
inline double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// Wall seconds since t0.
inline double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct BenchRegistration {
    BenchRegistration(const char* name, BenchSetup setup) {
        registeredBenches().emplace_back(name, setup);
    }
};

}  // namespace proreff::app

#define PROREFF_BENCH(name, setup)                                       \
    static const ::proreff::app::BenchRegistration proreffBench_##name { \
#name, setup                                                     \
    }
