// proreff: the ProReFF Studio command line. Verbs register themselves from cmd_*.cpp.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>

#include "app/commands.h"
#ifdef PROREFF_HAS_TORCH
#include "core/torch/torchscript_encoder.h"
#endif

namespace proreff::app {

std::vector<std::pair<std::string, VerbSetup>>& registeredVerbs() {
    static std::vector<std::pair<std::string, VerbSetup>> verbs;
    return verbs;
}

}  // namespace proreff::app

int main(int argc, char** argv) {
    CLI::App root{
        "ProReFF Studio: probabilistic relative feature fields for robotic object search"};
    root.require_subcommand(1);
#ifdef PROREFF_HAS_TORCH
    proreff::registerTorchScriptEncoder();
#endif
    auto verbs = proreff::app::registeredVerbs();
    std::sort(verbs.begin(), verbs.end());
    for (const auto& [name, setup] : verbs) setup(root);
    try {
        root.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a verb's own status (field-info: 3 when a field misfits)
    } catch (const CLI::ParseError& e) {
        // --help exits 0; every usage error exits 1, as the README says (not CLI11's 105-114).
        return root.exit(e) == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "proreff: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
