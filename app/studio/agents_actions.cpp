// The agents mode's scripted actions: challenge, agents, step, wait, run, timeline, play,
// reset-agents.
#include <fmt/core.h>

#include <sstream>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"

namespace proreff::app {

namespace {

using Args = std::vector<std::string>;

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

/// The agents mode, entered.
AgentsMode& active(Studio& s) {
    AgentsMode& m = s.agents();
    s.enterMode(m);
    return m;
}

}  // namespace

void addAgentsActions(ActionRegistry& r) {
    r.add("challenge", 1, 1, "ID (agents mode)",
          [](Studio& s, const Args& a) { active(s).selectChallenge(s, a[0]); });
    r.add("agents", 1, 1, "a,b[,c,d] (agents mode)",
          [](Studio& s, const Args& a) { active(s).setAgents(s, splitCommas(a[0])); });
    r.add(
        "step", 0, 2,
        "[N] [background] (agents mode; default 1; background: as the Step "
        "button, on the worker thread, taken in by the frames drawn or `wait`)",
        [](Studio& s, const Args& a) {
            if (a.size() == 2 && a[1] != "background")
                throw UsageError(fmt::format("expected 'background', got '{}'", a[1]));
            active(s).step(s, a.empty() ? 1 : int(scriptInteger(a[0], 1, 100000)), a.size() < 2);
        },
        [](const Args& a) {
            if (!a.empty()) scriptInteger(a[0], 1, 100000);
        });
    r.add("wait", 0, 0, "(agents mode: until the decisions in flight are done)",
          [](Studio& s, const Args&) { active(s).wait(s); });
    r.add("run", 0, 0, "(agents mode: every agent to its end)",
          [](Studio& s, const Args&) { active(s).runAll(s); });
    r.add(
        "timeline", 1, 1, "STEP (agents mode: show the first STEP decisions)",
        [](Studio& s, const Args& a) {
            active(s).setTimeline(s, int(scriptInteger(a[0], 0, 1000000)));
        },
        [](const Args& a) { scriptInteger(a[0], 0, 1000000); });
    r.add("play", 1, 1, "on|off (agents mode)",
          [](Studio& s, const Args& a) { active(s).playing = scriptOnOff(a[0]); });
    r.add(
        "seed", 1, 1, "N (agents mode, live: the run seed of the episodes; restarts them)",
        [](Studio& s, const Args& a) {
            active(s).setSeed(s, uint64_t(scriptInteger(a[0], 0, 1000000000L)));
        },
        [](const Args& a) { scriptInteger(a[0], 0, 1000000000L); });
    r.add("live", 0, 0, "(agents mode: the replayed agents run live with the run's seed)",
          [](Studio& s, const Args&) { active(s).live(s); });
    r.add("reset-agents", 0, 0, "(agents mode: restart the episodes / timeline to 0)",
          [](Studio& s, const Args&) { active(s).reset(s); });
}

}  // namespace proreff::app
