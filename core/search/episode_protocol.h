#pragma once
// The benchmark protocol's stated choices (EpisodeOptions in simulator.h says what each means)
// and their names, the one place they are spelt: `search --step`, `--observe`, `--stop-test` and
// the keys "step", "observe", "stop_test" of run.json.
#include <string>
#include <vector>

namespace proreff {

/// What T (maxSteps) counts.
enum class StepCount { Decision, Edge };
/// Which viewpoints of a move are observed and tested for success.
enum class ObserveRule { Path, Destination };
/// What an observation's similarity to the query is.
enum class StopTest { Patch, Image };

/// The names of E's values in enum order, the default first: "decision", "edge"; "path",
/// "destination"; "patch", "image".
template <class E>
const std::vector<std::string>& protocolNames();
template <>
const std::vector<std::string>& protocolNames<StepCount>();
template <>
const std::vector<std::string>& protocolNames<ObserveRule>();
template <>
const std::vector<std::string>& protocolNames<StopTest>();

/// The name of `value` (protocolNames).
template <class E>
const std::string& protocolName(E value) {
    return protocolNames<E>().at(static_cast<size_t>(value));
}

/// The value named `name`. Throws UsageError quoting it and listing the names.
template <class E>
E parseProtocol(const std::string& name);

}  // namespace proreff
