// proreff version: prints the version and the build's optional features.
#include <fmt/core.h>

#include "app/commands.h"

namespace proreff::app {
namespace {

void setup(CLI::App& root) {
    auto* cmd = root.add_subcommand("version", "Print the version and build features");
    cmd->callback([] {
#ifdef PROREFF_HAS_TORCH
        const bool torch = true;
#else
        const bool torch = false;
#endif
        fmt::print("proreff 0.1.0 (torchscript encoder: {})\n", torch ? "yes" : "no");
    });
}

}  // namespace
PROREFF_VERB(version, setup);
}  // namespace proreff::app
