#pragma once
// The `proreff` command line in-process: main() is runCli over its arguments, and tests/cli runs
// it in forked children and walks the app that buildCli makes.
#include <CLI/CLI.hpp>
#include <ostream>

namespace proreff::app {

/// Fills `root` with every registered verb (sorted by name) and their options, exactly as
/// runCli parses with; forgets the options an earlier app declared (checkedOption).
void buildCli(CLI::App& root);

/// Parses argv and runs the verb: 0 on success (and for --help), 1 for a usage error or a failed
/// verb (its message on `err`), or a verb's own status (field-info: 3 when a field misfits).
int runCli(int argc, const char* const* argv, std::ostream& err);

}  // namespace proreff::app
