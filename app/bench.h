#pragma once
// `proreff bench NAME`: each benchmark registers itself with PROREFF_BENCH(name, setupFn); setupFn
// receives the `bench NAME` subcommand to add its options and callback. A benchmark prints one
// JSON line of figures on stdout (progress, if any, goes to stderr).
#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

namespace proreff::app {

using BenchSetup = void (*)(CLI::App& bench);

std::vector<std::pair<std::string, BenchSetup>>& registeredBenches();

struct BenchRegistration {
    BenchRegistration(const char* name, BenchSetup setup) {
        registeredBenches().emplace_back(name, setup);
    }
};

}  // namespace proreff::app

#define PROREFF_BENCH(name, setup) \
    static const ::proreff::app::BenchRegistration proreffBench_##name{#name, setup}
