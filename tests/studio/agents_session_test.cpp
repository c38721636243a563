// The agents session alone (no GL, no ImGui, no Studio) on the tiny SynthHouse world: live agents
// stepped on the calling thread and on the worker, the timeline over their logs, a `proreff
// search` run folder replayed without an agent and run live again with the run's seed, and bad
// input refused with the session left as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

#include "app/studio/agents_session.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/episode_replay.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// What the session asks its host for, and the notices it gets.
struct Host {
    AgentsInputs in;
    std::vector<std::string> notices;

    bool noticed(const std::string& part) const {
        return std::any_of(notices.begin(), notices.end(),
                           [&](const std::string& n) { return n.find(part) != std::string::npos; });
    }
};

class AgentsSessionTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("agents_session");
        const fs::path data = dir_->path / "data";
        makeTinyWorld(data, dir_->path);
        if (HasFatalFailure()) return;
        makeTinyChallenges(data, dir_->path / "c.json", dir_->path);
        if (HasFatalFailure()) return;
        ChallengeSet one = readChallenges(dir_->path / "c.json");
        const std::string id = longChallenge();
        std::erase_if(one.challenges, [&](const Challenge& c) { return c.id != id; });
        writeChallenges(dir_->path / "one.json", one);
        const CliResult r = runCli(
            "search --data " + quoted(data) + " --challenges " + quoted(dir_->path / "one.json") +
                " --agents random,bfs,qf-dino --seed 7 --out " + quoted(dir_->path / "runs"),
            dir_->path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }

    /// The first challenge on another floor (several decisions for qf-dino), else the last.
    static std::string longChallenge() {
        const ChallengeSet set = readChallenges(dir_->path / "c.json");
        for (const Challenge& c : set.challenges)
            if (c.multiFloor) return c.id;
        return set.challenges.back().id;
    }

    /// A session of host_ on the tiny world's drawn DINO cloud.
    std::unique_ptr<AgentsSession> makeSession() {
        host_.in.data = dir_->path / "data";
        host_.in.encoder = kDinoRole;
        return std::make_unique<AgentsSession>(
            [this] { return host_.in; },
            [this](const std::string& m) { host_.notices.push_back(m); });
    }

    /// A live session of `agents` (seed 0) with challenge `id` open, its world built.
    std::unique_ptr<AgentsSession> openLive(const std::vector<std::string>& agents,
                                            const std::string& id) {
        auto s = makeSession();
        AgentsSource source;
        source.challenges = dir_->path / "c.json";
        source.agents = agents;
        s->open(source);
        const size_t i = s->findChallenge(id);
        host_.in.scan = s->challenges()[i].scan;
        s->openChallenge(i);
        s->wait();
        return s;
    }

    static std::vector<Episode> logged() {
        return readEpisodeFile(dir_->path / "runs" / "episodes.jsonl").episodes;
    }

    static TempDir* dir_;
    Host host_;
};

TempDir* AgentsSessionTest::dir_ = nullptr;

std::vector<std::string> toOf(const Episode& e) {
    std::vector<std::string> out;
    for (const StepRecord& d : e.decisions) out.push_back(d.to);
    return out;
}

}  // namespace

TEST_F(AgentsSessionTest, LiveStepsAdvanceTheTimelineAndLogEveryAgentsDecisions) {
    auto s = makeSession();
    AgentsSource source;
    source.challenges = dir_->path / "c.json";
    source.agents = {"qf-dino", "bfs"};
    EXPECT_TRUE(s->open(source).empty());
    EXPECT_FALSE(s->opened());
    EXPECT_THROW(s->step(), UsageError);
    const std::string id = longChallenge();
    const size_t i = s->findChallenge(id);
    host_.in.scan = s->challenges()[i].scan;
    s->openChallenge(i);
    // The world builds off the calling thread; the session says so and refuses to step.
    EXPECT_TRUE(s->worldBuilding());
    EXPECT_EQ(s->busyWith(), "opening challenge " + id);
    EXPECT_THROW(s->step(), UsageError);
    s->wait();
    EXPECT_EQ(s->busyWith(), "");
    ASSERT_TRUE(s->opened());
    ASSERT_EQ(s->challenge()->id, id);
    ASSERT_EQ(s->runs().size(), 2u);
    EXPECT_EQ(s->runs()[0].name, "qf-dino");
    EXPECT_EQ(s->runs()[1].name, "bfs");
    EXPECT_FALSE(s->similarity().empty());
    for (const AgentRun& r : s->runs()) {
        ASSERT_NE(r.live, nullptr);
        EXPECT_TRUE(r.episode().decisions.empty());
        EXPECT_EQ(r.episode().path, (std::vector<std::string>{s->challenge()->start}));
    }
    EXPECT_TRUE(host_.noticed("agents: challenge " + id)) << host_.notices.front();
    EXPECT_TRUE(host_.noticed(", seed 0"));

    s->step(1);
    EXPECT_EQ(s->timeline(), 1);
    EXPECT_EQ(s->maxStep(), 1);
    for (const AgentRun& r : s->runs()) {
        ASSERT_EQ(r.episode().decisions.size(), 1u) << r.name;
        EXPECT_EQ(r.episode().decisions[0].at, s->challenge()->start);
    }
    EXPECT_EQ(s->summary().rfind("step 1 of 1: qf-dino path ", 0), 0u) << s->summary();
    s->step(2);
    const int end = s->timeline();
    EXPECT_EQ(end, s->maxStep());
    EXPECT_GE(end, 2) << "qf-dino should take several decisions on " << id;
    EXPECT_LE(end, 3);

    s->setTimeline(0);
    EXPECT_EQ(s->timeline(), 0);
    EXPECT_NE(s->summary().find("qf-dino path 1 visited 1"), std::string::npos) << s->summary();
    s->setTimeline(1000);
    EXPECT_EQ(s->timeline(), end);

    const uint64_t version = s->runsVersion();
    s->reset();
    EXPECT_NE(s->runsVersion(), version);
    EXPECT_EQ(s->timeline(), 0);
    for (const AgentRun& r : s->runs()) EXPECT_TRUE(r.episode().decisions.empty()) << r.name;
}

TEST_F(AgentsSessionTest, AWorkerStepFinishesOffTheCallingThreadAndIsTakenIn) {
    const std::string id = longChallenge();
    auto blocking = openLive({"qf-dino", "bfs"}, id);
    blocking->step(2);
    auto s = openLive({"qf-dino", "bfs"}, id);
    const uint64_t version = s->runsVersion();
    s->step(2, false);
    EXPECT_TRUE(s->busy());
    EXPECT_EQ(s->busyWith(), "agents deciding");
    EXPECT_TRUE(host_.noticed("agents: deciding"));
    // Readers see the copies until the decisions are taken in, whatever the worker did so far.
    EXPECT_EQ(s->timeline(), 0);
    for (const AgentRun& r : s->runs()) EXPECT_TRUE(r.episode().decisions.empty()) << r.name;
    s->step(1, false);  // ignored while the others are in flight
    EXPECT_TRUE(host_.noticed("still deciding"));
    for (int k = 0; k < 6000 && s->busy(); ++k) {
        s->poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_FALSE(s->busy()) << "the worker's decisions were never taken in";
    EXPECT_EQ(s->runsVersion(), version);
    EXPECT_EQ(s->timeline(), 2) << "the timeline follows the decisions taken in";
    EXPECT_EQ(s->timeline(), blocking->timeline());
    ASSERT_EQ(s->runs().size(), blocking->runs().size());
    for (size_t i = 0; i < s->runs().size(); ++i) {
        EXPECT_EQ(s->runs()[i].episode().path, blocking->runs()[i].episode().path) << i;
        EXPECT_EQ(toOf(s->runs()[i].episode()), toOf(blocking->runs()[i].episode())) << i;
    }
}

TEST_F(AgentsSessionTest, AReplayNeedsNoAgentAndGoesLiveDecidingTheSame) {
    std::map<std::string, Episode> byAgent;
    for (const Episode& e : logged()) byAgent[e.agent] = e;
    ASSERT_EQ(byAgent.size(), 3u);
    auto s = makeSession();  // no model: the agents' decisions come from the log
    AgentsSource source;
    source.runs = dir_->path / "runs";
    EXPECT_TRUE(s->open(source).empty());
    ASSERT_EQ(s->challenges().size(), 1u);
    host_.in.scan = s->challenges()[0].scan;
    s->selectChallenge(longChallenge());
    s->wait();
    EXPECT_TRUE(s->replaying());
    std::vector<std::string> agents = s->runAgents();
    std::sort(agents.begin(), agents.end());
    EXPECT_EQ(agents, (std::vector<std::string>{"bfs", "qf-dino", "random"}));
    ASSERT_EQ(s->runs().size(), 2u);  // replayOpeningAgents: the run's best two
    int longest = 0;
    for (const AgentRun& r : s->runs()) {
        EXPECT_EQ(r.live, nullptr) << r.name;
        ASSERT_TRUE(byAgent.count(r.name)) << r.name;
        EXPECT_EQ(r.episode().path, byAgent.at(r.name).path);
        longest = std::max(longest, int(r.episode().decisions.size()));
    }
    EXPECT_EQ(s->maxStep(), longest);
    EXPECT_EQ(s->timeline(), 0);
    s->step(1);  // a replay's step moves the timeline
    EXPECT_EQ(s->timeline(), std::min(1, longest));
    s->runAll();
    EXPECT_EQ(s->timeline(), longest);
    EXPECT_THROW(s->setSeed(3), UsageError);

    s->setAgents({"random"});
    ASSERT_EQ(s->runs().size(), 1u);
    EXPECT_THROW(s->live(), UsageError);  // 2 to 4 different agents
    EXPECT_TRUE(s->replaying());
    EXPECT_THROW(s->setAgents({"nobody"}), UsageError);  // not in the run
    ASSERT_EQ(s->runs().size(), 1u);
    EXPECT_EQ(s->runs()[0].name, "random");

    s->setAgents({"random", "qf-dino"});
    s->live();
    EXPECT_FALSE(s->replaying());
    EXPECT_EQ(s->seed(), 7u);
    ASSERT_EQ(s->runs().size(), 2u);
    s->runAll();
    for (const AgentRun& r : s->runs()) {
        ASSERT_NE(r.live, nullptr) << r.name;
        const Episode& before = byAgent.at(r.name);
        EXPECT_TRUE(r.done());
        EXPECT_EQ(r.episode().path, before.path) << r.name;
        EXPECT_EQ(toOf(r.episode()), toOf(before)) << r.name;
        EXPECT_EQ(r.episode().seed, before.seed) << r.name;
        EXPECT_DOUBLE_EQ(r.episode().tau, before.tau) << r.name;
    }
}

TEST_F(AgentsSessionTest, BadInputIsRefusedAndLeavesTheSessionAsItWas) {
    const std::string id = longChallenge();
    auto s = openLive({"qf-dino", "bfs"}, id);
    try {
        s->findChallenge("nope");
        ADD_FAILURE() << "an unknown challenge was found";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown challenge 'nope' (known: "),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(id), std::string::npos) << e.what();
    }
    EXPECT_THROW(s->setAgents({"qf-dino", "nobody"}), UsageError);
    EXPECT_THROW(s->setAgents({"qf-dino"}), UsageError);
    EXPECT_THROW(s->setAgents({"qf-dino", "bfs", "dfs", "random", "cow"}), UsageError);
    ASSERT_EQ(s->runs().size(), 2u);
    EXPECT_EQ(s->runs()[0].name, "qf-dino");
    EXPECT_EQ(s->runs()[1].name, "bfs");
    s->step(1);
    EXPECT_EQ(s->timeline(), 1);

    // A challenge of another building than the one shown: the host must load it first.
    for (size_t j = 0; j < s->challenges().size(); ++j)
        if (s->challenges()[j].scan != host_.in.scan) {
            EXPECT_THROW(s->openChallenge(j), UsageError);
            EXPECT_FALSE(s->opening());
            EXPECT_EQ(s->challenge()->id, id);
            EXPECT_EQ(s->runs().size(), 2u);
            break;
        }
    host_.in.encoder.clear();  // a building without a cloud to draw
    EXPECT_THROW(s->openChallenge(s->findChallenge(id)), UsageError);
    EXPECT_EQ(s->busyWith(), "");

    auto fresh = makeSession();
    AgentsSource both;
    both.challenges = dir_->path / "c.json";
    both.runs = dir_->path / "runs";
    EXPECT_THROW(fresh->open(both), UsageError);
    AgentsSource one;
    one.challenges = dir_->path / "c.json";
    one.agents = {"bfs"};
    EXPECT_THROW(fresh->open(one), UsageError);
    EXPECT_THROW(fresh->open(AgentsSource{}), UsageError);
    EXPECT_THROW(fresh->findChallenge(id), UsageError);  // nothing was opened
    AgentsSource missing;
    missing.runs = dir_->path / "no-such-run";
    EXPECT_THROW(fresh->open(missing), DataError);
}
