#pragma once
// A test agent that follows a script of viewpoint nodes (the simulator and protocol tests).
#include <string>
#include <utility>
#include <vector>

#include "core/search/agent.h"

namespace proreff::test {

/// Goes to the scripted nodes in order, then stops; records what it observed and where it decided.
class ScriptedAgent : public Agent {
  public:
    explicit ScriptedAgent(std::vector<int> script) : script_(std::move(script)) {}
    std::string name() const override { return "scripted"; }
    void reset(const EpisodeContext& context) override {
        context_ = context;
        observed.clear();
        next_ = 0;
    }
    void observe(int node) override { observed.push_back(node); }
    Decision decide(int current) override {
        decisionsAt.push_back(current);
        Decision d;
        if (next_ >= script_.size()) {
            d.stop = true;
            return d;
        }
        d.target = script_[next_++];
        d.info.mode = "traverse";
        return d;
    }
    EpisodeContext context_;
    std::vector<int> observed, decisionsAt;

  private:
    std::vector<int> script_;
    size_t next_ = 0;
};

}  // namespace proreff::test
