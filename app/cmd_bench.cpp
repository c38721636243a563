// proreff bench NAME: runs one benchmark; each prints one JSON line of figures.
#include <algorithm>

#include "app/bench.h"
#include "app/commands.h"

namespace proreff::app {

std::vector<std::pair<std::string, BenchSetup>>& registeredBenches() {
    static std::vector<std::pair<std::string, BenchSetup>> benches;
    return benches;
}

namespace {

void setup(CLI::App& root) {
    auto* bench = root.add_subcommand("bench", "Run a benchmark; prints one JSON line of figures");
    bench->require_subcommand(1);
    auto benches = registeredBenches();
    std::sort(benches.begin(), benches.end());
    for (const auto& [name, fn] : benches) fn(*bench);
}

}  // namespace
PROREFF_VERB(bench, setup);
}  // namespace proreff::app
