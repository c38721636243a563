#include "app/cli.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <iostream>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/io/output_policy.h"
#ifdef PROREFF_HAS_TORCH
#include "core/torch/torchscript_encoder.h"
#endif

namespace proreff::app {

std::vector<std::pair<std::string, VerbSetup>>& registeredVerbs() {
    static std::vector<std::pair<std::string, VerbSetup>> verbs;
    return verbs;
}

void buildCli(CLI::App& root) {
    forgetCheckedOptions();
    root.require_subcommand(1);
    auto verbs = registeredVerbs();
    std::sort(verbs.begin(), verbs.end());
    for (const auto& [name, setup] : verbs) setup(root);
}

int runCli(int argc, const char* const* argv, std::ostream& err) {
#ifdef PROREFF_HAS_TORCH
    registerTorchScriptEncoder();
#endif
    CLI::App root{
        "ProReFF Studio: probabilistic relative feature fields for robotic object search"};
    const OutputPolicyScope outputs;  // every file the verb writes is checked against its inputs
    try {
        buildCli(root);
        root.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a verb's own status (field-info: 3 when a field misfits)
    } catch (const CLI::ParseError& e) {
        // --help exits 0; every usage error exits 1, as the README says (not CLI11's 105-114).
        return root.exit(e, std::cout, err) == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        err << fmt::format("proreff: error: {}\n", e.what()) << std::flush;
        return 1;
    }
    return 0;
}

}  // namespace proreff::app
