#pragma once
// Each verb of the `proreff` command line lives in its own cmd_<verb>.cpp and registers itself
// with PROREFF_VERB(name, fn): fn adds the subcommand, its options and its callback to the root.
// A callback throws on failure; runCli (app/cli.h) prints the message and exits 1.
#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

namespace proreff::app {

using VerbSetup = void (*)(CLI::App& root);

/// Every registered verb, in registration order (buildCli sorts them by name).
std::vector<std::pair<std::string, VerbSetup>>& registeredVerbs();

struct VerbRegistration {
    VerbRegistration(const char* name, VerbSetup setup) {
        registeredVerbs().emplace_back(name, setup);
    }
};

}  // namespace proreff::app

#define PROREFF_VERB(name, setup)                                      \
    static const ::proreff::app::VerbRegistration proreffVerb_##name { \
#name, setup                                                   \
    }
