// The human-baseline session store (append, fsync, read back, partial and corrupt lines, the
// lock, resume), challenge assignment, the HumanAgent in the simulator, and the export.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <ctime>
#include <fstream>
#include <set>

#include "core/errors.h"
#include "core/search/episode_io.h"
#include "core/search/human_agent.h"
#include "core/search/human_assign.h"
#include "core/search/human_export.h"
#include "core/search/human_session.h"
#include "core/search/human_study.h"
#include "core/search/human_summary.h"
#include "core/search/move_gate.h"
#include "core/search/search_world.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

/// start, challenge c0 from v0, two moves.
void fourActions(HumanSession& s) {
    s.start("p7", 3, {"c0", "c1"});
    s.beginChallenge("c0", "v0");
    s.move("v0", "v1");
    s.move("v1", "v2");
}

}  // namespace

TEST(HumanSession, AppendsFsyncedLinesAndReadsThemBack) {
    TempDir dir;
    const fs::path file = dir.path() / "sessions" / "p7.jsonl";
    {
        HumanSession s(file);
        EXPECT_FALSE(s.progress().started());
        fourActions(s);
        // Written through before the call returned: another reader sees all four lines now.
        EXPECT_EQ(readHumanSession(file).actions.size(), 4u);
        s.giveUp();
        s.done(false);
    }
    const HumanSessionFile f = readHumanSession(file);
    ASSERT_EQ(f.actions.size(), 6u);
    EXPECT_FALSE(f.badLastLine);
    EXPECT_EQ(f.actions[0].participant, "p7");
    EXPECT_EQ(f.actions[0].seed, 3u);
    EXPECT_EQ(f.actions[0].challenges, (std::vector<std::string>{"c0", "c1"}));
    EXPECT_EQ(f.actions[1].challenge, "c0");
    EXPECT_EQ(f.actions[3].from, "v1");
    EXPECT_EQ(f.actions[3].to, "v2");
    EXPECT_EQ(f.actions[4].type, "give_up");
    EXPECT_FALSE(f.actions[5].success);
    for (const HumanAction& a : f.actions) {
        ASSERT_EQ(a.time.size(), 24u) << a.time;  // 2026-12-13T21:20:05.123Z
        EXPECT_EQ(a.time[10], 'T');
        EXPECT_EQ(a.time.back(), 'Z');
    }
    const HumanProgress p = replayHumanSession(f.actions);
    EXPECT_EQ(p.completed, 1);
    EXPECT_FALSE(p.inChallenge);
    EXPECT_EQ(p.nextChallenge(), "c1");
    EXPECT_FALSE(p.finished());
}

TEST(HumanSession, ResumesAtTheLastCompleteActionAfterAPartialLine) {
    TempDir dir;
    const fs::path file = dir.path() / "p.jsonl";
    {
        HumanSession s(file);
        fourActions(s);
    }
    const std::string good = slurp(file);
    writeText(file, good + R"({"type":"move","t":"2026-12-13T2)");  // killed mid-write
    const HumanSessionFile f = readHumanSession(file);
    EXPECT_TRUE(f.badLastLine);
    EXPECT_NE(f.lastLineProblem.find("line 5"), std::string::npos) << f.lastLineProblem;
    EXPECT_EQ(f.actions.size(), 4u);
    {
        HumanSession s(file);
        EXPECT_NE(s.repairedProblem().find("line 5"), std::string::npos);
        EXPECT_EQ(slurp(file), good);  // cut back to the good lines
        const HumanProgress& p = s.progress();
        EXPECT_TRUE(p.inChallenge);
        EXPECT_EQ(p.challenge, "c0");
        EXPECT_EQ(p.current, "v2");
        EXPECT_EQ(p.steps, 2);
        s.move("v2", "v3");
    }
    HumanSession s(file);
    EXPECT_TRUE(s.repairedProblem().empty());
    EXPECT_EQ(s.actions().size(), 5u);
    EXPECT_EQ(s.progress().current, "v3");
    EXPECT_EQ(s.progress().steps, 3);
}

TEST(HumanSession, ACompleteLastLineWithoutNewlineIsKept) {
    TempDir dir;
    const fs::path file = dir.path() / "p.jsonl";
    {
        HumanSession s(file);
        fourActions(s);
    }
    std::string text = slurp(file);
    text.pop_back();
    writeText(file, text);
    HumanSession s(file);
    EXPECT_EQ(s.actions().size(), 4u);
    s.move("v2", "v1");
    EXPECT_EQ(readHumanSession(file).actions.size(), 5u);
}

TEST(HumanSession, ACorruptMiddleLineIsADataErrorNamingFileAndLine) {
    TempDir dir;
    const fs::path file = dir.path() / "p.jsonl";
    {
        HumanSession s(file);
        fourActions(s);
    }
    std::string text = slurp(file);
    const size_t second = text.find('\n') + 1;
    text.replace(second, 3, "#!x");
    writeText(file, text);
    try {
        readHumanSession(file);
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), file.string());
        EXPECT_NE(e.problem().find("line 2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(HumanSession{file}, DataError);
    EXPECT_EQ(slurp(file), text);  // nothing cut: the good lines after it stay
}

TEST(HumanSession, ActionsOutOfOrderAreRefused) {
    TempDir dir;
    const fs::path file = dir.path() / "p.jsonl";
    {
        HumanSession s(file);
        EXPECT_THROW(s.move("v0", "v1"), UsageError);
        fourActions(s);
        EXPECT_THROW(s.move("v0", "v1"), UsageError);  // not from the current viewpoint
        EXPECT_THROW(s.beginChallenge("c1", "v0"), UsageError);
        EXPECT_THROW(s.start("p8", 1, {}), UsageError);
        EXPECT_EQ(s.actions().size(), 4u);
    }
    EXPECT_EQ(readHumanSession(file).actions.size(), 4u);
    // An out-of-order line written by hand names its line.
    std::string text = slurp(file);
    text += R"({"type":"challenge","t":"x","id":"c1","start":"v0"})"
            "\n";
    text += R"({"type":"done","t":"x","success":false})"
            "\n";
    writeText(file, text);
    try {
        readHumanSession(file);
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_NE(e.problem().find("line 5"), std::string::npos) << e.what();
    }
}

TEST(HumanSession, LooksAndFindsCarryTheirDirectionAndCloseTheChallengeToMoves) {
    TempDir dir;
    const fs::path file = dir.path() / "p.jsonl";
    {
        HumanSession s(file);
        fourActions(s);
        s.look(-120.5, 12.25);
        EXPECT_TRUE(s.progress().looked);
        s.found(33, -8.5);
        EXPECT_THROW(s.move("v2", "v3"), UsageError);  // after "found"
        EXPECT_THROW(s.look(0, 0), UsageError);
        EXPECT_THROW(s.giveUp(), UsageError);
        s.done(true);
        EXPECT_THROW(s.look(0, 0), UsageError);  // outside a challenge
    }
    const HumanSessionFile f = readHumanSession(file);
    ASSERT_EQ(f.actions.size(), 7u);
    EXPECT_EQ(f.actions[4].type, "look");
    EXPECT_DOUBLE_EQ(f.actions[4].yaw, -120.5);
    EXPECT_DOUBLE_EQ(f.actions[4].pitch, 12.25);
    EXPECT_EQ(f.actions[5].type, "found");
    EXPECT_DOUBLE_EQ(f.actions[5].yaw, 33);
    EXPECT_THROW(parseHumanAction(R"({"type":"look","t":"x","yaw":"east","pitch":0})"),
                 std::invalid_argument);
    EXPECT_THROW(parseHumanAction(R"({"type":"found","t":"x","yaw":1})"), std::invalid_argument);
}

TEST(HumanSession, IsoSecondsReadsWhatIsoTimestampNowWrites) {
    EXPECT_DOUBLE_EQ(isoSeconds("1970-01-01T00:00:01Z"), 1.0);
    EXPECT_NEAR(isoSeconds("2026-12-13T21:20:05.125Z") - isoSeconds("2026-12-13T21:19:59.000Z"),
                6.125, 1e-9);
    const double now = isoSeconds(isoTimestampNow());
    EXPECT_NEAR(now, double(std::time(nullptr)), 2.0);
    for (const char* bad :
         {"", "x", "2026-12-13 21:20:05Z", "2026-12-13T21:20:05", "2026-12-13T21:20:05.1+01"})
        EXPECT_THROW(isoSeconds(bad), std::invalid_argument) << bad;
}

TEST(HumanSession, TheLockRefusesASecondWriter) {
    TempDir dir;
    const fs::path file = dir.path() / "p.jsonl";
    {
        HumanSession first(file);
        first.start("p", 0, {"c0"});
        try {
            HumanSession second(file);
            FAIL() << "no error";
        } catch (const DataError& e) {
            EXPECT_NE(e.problem().find("another studio"), std::string::npos) << e.what();
        }
        first.beginChallenge("c0", "v0");
    }
    HumanSession again(file);  // released with the first
    EXPECT_EQ(again.actions().size(), 2u);
}

TEST(HumanAssign, NeverRepeatsABuildingAndIsSeeded) {
    std::vector<Challenge> all;
    for (int b = 0; b < 8; ++b)
        for (int k = 0; k < 5; ++k) {
            Challenge c;
            c.scan = "scan" + std::to_string(b);
            c.id = c.scan + "-" + std::to_string(k);
            all.push_back(c);
        }
    const auto ids = [](const std::vector<Challenge>& cs) {
        std::vector<std::string> out;
        for (const Challenge& c : cs) out.push_back(c.id);
        return out;
    };
    const auto a = assignChallenges(all, "alice", 20, 1);
    EXPECT_EQ(a.size(), 8u);  // only 8 buildings
    std::set<std::string> scans;
    for (const Challenge& c : a) EXPECT_TRUE(scans.insert(c.scan).second) << c.scan;
    EXPECT_EQ(ids(assignChallenges(all, "alice", 20, 1)), ids(a));
    EXPECT_NE(ids(assignChallenges(all, "alice", 20, 2)), ids(a));
    EXPECT_NE(ids(assignChallenges(all, "bob", 20, 1)), ids(a));
    const auto three = assignChallenges(all, "alice", 3, 1);
    const std::vector<std::string> all20 = ids(a);
    EXPECT_EQ(ids(three), std::vector<std::string>(all20.begin(), all20.begin() + 3));
    EXPECT_TRUE(assignChallenges({}, "alice").empty());
}

/// A line v0 - v1 - v2 - v3 - v4 (2 m apart) with a kettle beside v4, and a branch v1 - v5.
class HumanTrialTest : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        for (int i = 0; i < 5; ++i) world_->addViewpoint(2.0 * i, 0);
        world_->addViewpoint(2, 3);
        for (int i = 0; i < 4; ++i) world_->link(i, i + 1);
        world_->link(1, 5);
        world_->addObject("kettle", {8.5, 0, 0.9});
        world_->write();
        search_ = std::make_unique<SearchWorld>(world_->root(), "mini");
        challenge_ = world_->challenge("v0", {"v4"});
        set_.challenges = {challenge_};
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> world_;
    std::unique_ptr<SearchWorld> search_;
    Challenge challenge_;
    ChallengeSet set_;
};

/// Goes to the scripted nodes in order, then stops.
class ListAgent : public Agent {
  public:
    explicit ListAgent(std::vector<int> nodes) : nodes_(std::move(nodes)) {}
    std::string name() const override { return "human"; }
    void reset(const EpisodeContext&) override { next_ = 0; }
    void observe(int) override {}
    Decision decide(int) override {
        Decision d;
        if (next_ >= nodes_.size())
            d.stop = true;
        else
            d.target = nodes_[next_++];
        return d;
    }

  private:
    std::vector<int> nodes_;
    size_t next_ = 0;
};

TEST_F(HumanTrialTest, MovesGiveTheSameSuccessAndSplAsRunEpisode) {
    const std::vector<int> moves{1, 5, 1, 2, 4};
    HumanTrial trial(*search_, challenge_, {}, "ann");
    EXPECT_EQ(trial.current(), 0);
    for (int m : moves) {
        EXPECT_FALSE(trial.scored());
        trial.moveTo(m, 2.0 * trial.steps());
    }
    // Scored on arrival (the paper's rule), but the participant walks on until declaring.
    ASSERT_TRUE(trial.scored());
    EXPECT_FALSE(trial.done());
    trial.moveTo(3, 11);
    trial.look(90, -10, 12);
    trial.declareFound(45, -20, 14.5);
    ASSERT_TRUE(trial.done());
    ListAgent list(moves);
    const Episode expected = runEpisode(*search_, challenge_, list);
    const Episode got = trial.episode();
    EXPECT_EQ(got.agent, "human");
    EXPECT_TRUE(got.success);
    EXPECT_EQ(got.stopReason, "goal");
    EXPECT_EQ(got.success, expected.success);
    EXPECT_EQ(got.steps, expected.steps);
    EXPECT_EQ(got.path, expected.path);
    EXPECT_DOUBLE_EQ(got.pathLength, expected.pathLength);
    EXPECT_DOUBLE_EQ(got.spl, expected.spl);
    EXPECT_LT(got.spl, 1.0);
    EXPECT_GT(got.spl, 0.0);
    EXPECT_EQ(got.decisions.front().info.mode, "human");
    ASSERT_TRUE(got.human);
    EXPECT_EQ(got.human->participant, "ann");
    EXPECT_EQ(got.human->declared, "found");
    EXPECT_EQ(got.human->declaredAt, "v3");  // declared after walking past the goal
    EXPECT_EQ(got.human->moves, 6);
    EXPECT_DOUBLE_EQ(got.human->seconds, 14.5);
    ASSERT_EQ(got.human->actions.size(), 8u);
    EXPECT_EQ(got.human->actions[5].to, "v3");
    EXPECT_EQ(got.human->actions[6].type, "look");
    EXPECT_DOUBLE_EQ(got.human->actions[7].yaw, 45);
    EXPECT_DOUBLE_EQ(got.human->actions[7].seconds, 14.5);
    trial.moveTo(2);  // after the challenge: nothing
    EXPECT_EQ(trial.episode().human->moves, 6);
}

TEST_F(HumanTrialTest, FoundAwayFromTheGoalFailsAsDeclaredWithoutAStep) {
    HumanTrial trial(*search_, challenge_);
    trial.moveTo(1);
    EXPECT_EQ(trial.previous(), 0);
    trial.declareFound(10, 0);
    ASSERT_TRUE(trial.done());
    const Episode e = trial.episode();
    EXPECT_FALSE(e.success);
    EXPECT_EQ(e.stopReason, "declared");
    EXPECT_EQ(e.steps, 1);
    EXPECT_EQ(e.human->declared, "found");
    EXPECT_EQ(e.human->declaredAt, "v1");
}

TEST_F(HumanTrialTest, TheStepLimitEndsTheChallengeWithoutADeclaration) {
    EpisodeOptions o;
    o.maxSteps = 3;
    HumanTrial trial(*search_, challenge_, o);
    trial.moveTo(1);
    trial.moveTo(5);
    EXPECT_FALSE(trial.done());
    trial.moveTo(1);
    ASSERT_TRUE(trial.done());
    EXPECT_EQ(trial.episode().stopReason, "max_steps");
    EXPECT_EQ(trial.episode().human->declared, "");
}

TEST_F(HumanTrialTest, GivingUpFailsWithItsOwnStopReason) {
    HumanTrial trial(*search_, challenge_);
    trial.moveTo(1);
    trial.giveUp();
    ASSERT_TRUE(trial.done());
    EXPECT_FALSE(trial.episode().success);
    EXPECT_EQ(trial.episode().stopReason, "gave_up");
    EXPECT_EQ(trial.episode().spl, 0.0);
    EXPECT_EQ(trial.steps(), 1);  // giving up is not a step
    EXPECT_EQ(trial.episode().steps, 1);
    EXPECT_EQ(trial.episode().human->declared, "gave_up");
    HumanAgent idle;
    EXPECT_THROW(idle.decide(0), std::logic_error);
}

TEST_F(HumanTrialTest, ExportReplaysEndedChallengesThroughTheSimulator) {
    const fs::path file = dir_.path() / "p.jsonl";
    Challenge second = challenge_;
    second.id = "mini-1";
    second.start = "v5";
    set_.challenges.push_back(second);
    {
        HumanSession s(file);
        s.start("p", 9, {"mini-0", "mini-1"});
        s.beginChallenge("mini-0", "v0");
        s.move("v0", "v1");
        s.move("v1", "v4");  // along the line: reaches the goal
        s.look(0, 5);
        s.found(10, -30);
        s.done(true);
        s.beginChallenge("mini-1", "v5");
        s.move("v5", "v1");  // still in progress: not exported
    }
    const WorldLoader loader = [&](const std::string&) -> const SearchWorld& { return *search_; };
    const std::vector<Episode> episodes = exportEpisodes(file, set_, loader);
    ASSERT_EQ(episodes.size(), 1u);
    EXPECT_EQ(episodes[0].agent, "human");
    EXPECT_EQ(episodes[0].challenge, "mini-0");
    EXPECT_TRUE(episodes[0].success);
    EXPECT_DOUBLE_EQ(episodes[0].spl, 1.0);
    EXPECT_EQ(episodes[0].seed, episodeSeed(9, "mini-0", "human"));
    ASSERT_TRUE(episodes[0].human);
    EXPECT_EQ(episodes[0].human->participant, "p");
    EXPECT_EQ(episodes[0].human->declared, "found");
    ASSERT_EQ(episodes[0].human->actions.size(), 4u);  // 2 moves, a look, the find
    const std::vector<HumanAction> written = readHumanSession(file).actions;
    for (size_t k = 0; k < 4; ++k)  // wall-clock seconds since the challenge's own line
        EXPECT_NEAR(episodes[0].human->actions[k].seconds,
                    isoSeconds(written[k + 2].time) - isoSeconds(written[1].time), 1e-9);
    const Episode back = parseEpisode(formatEpisode(episodes[0]));
    ASSERT_TRUE(back.human);
    EXPECT_EQ(formatEpisode(back), formatEpisode(episodes[0]));
    ListAgent agent({4});
    EXPECT_FALSE(parseEpisode(formatEpisode(runEpisode(*search_, challenge_, agent))).human);

    // A recorded result the simulator disagrees with is an error naming the session.
    std::vector<HumanAction> actions = readHumanSession(file).actions;
    actions[6].success = false;
    try {
        exportEpisodes(actions, set_, loader, "sess.jsonl");
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), "sess.jsonl");
        EXPECT_NE(e.problem().find("simulator"), std::string::npos) << e.what();
    }
    actions = readHumanSession(file).actions;
    actions[2].to = "nowhere";
    EXPECT_THROW(exportEpisodes(actions, set_, loader, "sess.jsonl"), DataError);
    set_.challenges.erase(set_.challenges.begin());
    EXPECT_THROW(exportEpisodes(file, set_, loader), DataError);
}

// A studio closed mid-challenge and reopened writes "resume": the time between the last action
// before it and the mark is not the challenge's, in the export and in the study's own clock.
TEST_F(HumanTrialTest, TheTimeNoStudioRanIsLeftOutOfTheChallengesSeconds) {
    const auto at = [](int s) {
        return fmt::format("2026-12-24T00:{:02d}:{:02d}.000Z", s / 60, s % 60);
    };
    std::vector<HumanAction> actions(7);
    actions[0].type = "start";
    actions[0].participant = "p";
    actions[0].challenges = {"mini-0"};
    actions[1].type = "challenge";
    actions[1].challenge = "mini-0";
    actions[1].start = "v0";
    actions[2].type = "move";
    actions[2].from = "v0", actions[2].to = "v1";
    actions[3].type = "resume";  // closed for 100 s
    actions[4].type = "move";
    actions[4].from = "v1", actions[4].to = "v4";
    actions[5].type = "found";
    actions[6].type = "done";
    actions[6].success = true;
    const int times[7] = {0, 10, 15, 115, 118, 120, 121};
    for (size_t k = 0; k < 7; ++k) actions[k].time = at(times[k]);
    EXPECT_DOUBLE_EQ(challengeSeconds(actions, 2), 5.0);
    EXPECT_DOUBLE_EQ(challengeSeconds(actions, 3), 5.0);
    EXPECT_DOUBLE_EQ(challengeSeconds(actions, 4), 8.0);
    EXPECT_DOUBLE_EQ(challengeSeconds(actions, 0), 0.0);  // no challenge yet
    EXPECT_EQ(replayHumanSession(actions).completed, 1);
    EXPECT_EQ(parseHumanAction(formatHumanAction(actions[3])).type, "resume");
    const WorldLoader loader = [&](const std::string&) -> const SearchWorld& { return *search_; };
    const std::vector<Episode> episodes = exportEpisodes(actions, set_, loader, "p.jsonl");
    ASSERT_EQ(episodes.size(), 1u);
    ASSERT_TRUE(episodes[0].human);
    ASSERT_EQ(episodes[0].human->actions.size(), 3u);  // two moves and the find
    EXPECT_DOUBLE_EQ(episodes[0].human->actions[0].seconds, 5.0);
    EXPECT_DOUBLE_EQ(episodes[0].human->actions[1].seconds, 8.0);
    EXPECT_DOUBLE_EQ(episodes[0].human->actions[2].seconds, 10.0);
    EXPECT_DOUBLE_EQ(episodes[0].human->seconds, 10.0);
    // Before "start" a resume is out of order.
    actions.insert(actions.begin(), actions[3]);
    EXPECT_THROW(replayHumanSession(actions), std::invalid_argument);

    // The study writes the mark when it reopens an unfinished session, and only then.
    HumanStudyOptions o;
    o.data = world_->root();
    o.sessions = dir_.path() / "resume";
    o.participant = "r";
    {
        HumanStudy study(set_, o);
        EXPECT_FALSE(study.resumed());
    }
    {
        HumanStudy study(set_, o);
        EXPECT_TRUE(study.resumed());
        EXPECT_GE(study.closedSeconds(), 0.0);
        EXPECT_EQ(study.session().actions().back().type, "resume");
        study.moveNeighbour(0);
    }
}

TEST_F(HumanTrialTest, StudyAssignsResumesAndFinishes) {
    HumanStudyOptions o;
    o.data = world_->root();
    o.sessions = dir_.path() / "sessions";
    o.participant = "p-1";
    o.seed = 5;
    {
        HumanStudy study(set_, o);
        ASSERT_NE(study.challenge(), nullptr);
        EXPECT_EQ(study.total(), 1);  // one building
        EXPECT_EQ(study.viewpoint(), "v0");
        EXPECT_EQ(study.neighbours(), std::vector<std::string>{"v1"});
        study.moveNeighbour(0);
        EXPECT_THROW(study.moveNeighbour(7), UsageError);
        EXPECT_THROW(study.moveTo("nowhere"), UsageError);
        EXPECT_EQ(study.steps(), 1);
        EXPECT_THROW(HumanStudy(set_, o), DataError);  // locked
    }
    const fs::path file = o.sessions / "p-1.jsonl";
    EXPECT_EQ(readHumanSession(file).actions.size(), 3u);  // start, challenge, move
    {
        HumanStudy study(set_, o);
        EXPECT_EQ(study.viewpoint(), "v1");
        EXPECT_EQ(study.steps(), 1);
        study.look(-90, 10);
        study.moveTo("v4");
        EXPECT_TRUE(study.scored());
        EXPECT_FALSE(study.finished());
        EXPECT_EQ(study.previous(), "v1");
        study.back();
        EXPECT_EQ(study.viewpoint(), "v1");
        EXPECT_EQ(study.steps(), 3);
        EXPECT_EQ(study.lastLook(), (std::pair{-90.0, 10.0}));
    }
    {
        HumanStudy study(set_, o);  // resumes the view and the unscored walk
        EXPECT_EQ(study.viewpoint(), "v1");
        EXPECT_TRUE(study.scored());
        EXPECT_EQ(study.lastLook(), (std::pair{-90.0, 10.0}));
        study.found(0, -20);
        EXPECT_TRUE(study.finished());
        EXPECT_EQ(study.challenge(), nullptr);
        ASSERT_EQ(study.ended().size(), 1u);
        EXPECT_TRUE(study.ended()[0].success);
        EXPECT_THROW(study.giveUp(), UsageError);
    }
    HumanStudy again(set_, o);
    EXPECT_TRUE(again.finished());
    ASSERT_EQ(again.episodes().size(), 1u);  // from the file: ended in an earlier process
    EXPECT_EQ(again.episodes()[0].human->moves, 3);
    const WorldLoader loader = [&](const std::string&) -> const SearchWorld& { return *search_; };
    const std::vector<Episode> episodes = exportEpisodes(file, set_, loader);
    ASSERT_EQ(episodes.size(), 1u);
    EXPECT_EQ(episodes[0].path, (std::vector<std::string>{"v0", "v1", "v2", "v3", "v4"}));
    EXPECT_EQ(episodes[0].seed, episodeSeed(5, "mini-0", "human"));
    o.participant = "../x";
    EXPECT_THROW(HumanStudy(set_, o), UsageError);
}

TEST(MoveGate, OneMovePerClickAndNoneWhileOneIsInFlight) {
    MoveGate gate(0.35);
    EXPECT_TRUE(gate.accept(10.0, false));
    EXPECT_FALSE(gate.accept(10.108, false)) << "a double click's second click";
    EXPECT_FALSE(gate.accept(11.0, true)) << "a move is in flight";
    EXPECT_TRUE(gate.accept(11.0, false));
    EXPECT_FALSE(gate.accept(11.2, false));
    EXPECT_TRUE(gate.accept(11.36, false));
    MoveGate first;
    EXPECT_TRUE(first.accept(0.0, false)) << "the first click at time 0 counts";
}

TEST(HumanSummary, PerParticipantRuleBesideDeclaration) {
    const auto episode = [](const std::string& agent, const std::string& who, bool success,
                            const std::string& declared, double spl, double seconds, int moves) {
        Episode e;
        e.agent = agent;
        e.success = success;
        e.spl = spl;
        e.steps = moves;
        if (agent == "human") e.human = HumanRecord{who, declared, "v", seconds, moves, {}};
        return e;
    };
    const std::vector<Episode> episodes{episode("human", "ann", true, "found", 0.8, 30, 4),
                                        episode("random", "", true, "", 1.0, 0, 1),
                                        episode("human", "bob", false, "gave_up", 0, 50, 9),
                                        episode("human", "ann", true, "gave_up", 0.4, 10, 6),
                                        episode("human", "ann", false, "found", 0, 20, 2)};
    const std::vector<ParticipantSummary> rows = summariseParticipants(episodes);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].participant, "ann");
    EXPECT_EQ(rows[0].challenges, 3);
    EXPECT_EQ(rows[0].reached, 2);
    EXPECT_EQ(rows[0].declaredFound, 2);
    EXPECT_EQ(rows[0].declaredAndReached, 1);
    EXPECT_EQ(rows[0].gaveUp, 1);
    EXPECT_NEAR(rows[0].spl, 0.4, 1e-12);
    EXPECT_NEAR(rows[0].meanSeconds, 20, 1e-12);
    EXPECT_NEAR(rows[0].meanMoves, 4, 1e-12);
    EXPECT_EQ(rows[1].participant, "bob");
    EXPECT_EQ(rows[1].gaveUp, 1);
    const std::string md = formatParticipantsMarkdown(rows);
    EXPECT_NE(md.find("| ann | 3 | 2 | 2 | 1 | 1 | 40.0 | 20 | 4.0 |"), std::string::npos) << md;
    EXPECT_EQ(formatParticipantsMarkdown({}), "");
}

// Issue 26, finding 7: an existing session file with no action is said aloud (the studio
// notifies), not taken silently as a new participant.
TEST(HumanSession, AnEmptyExistingFileIsReported) {
    TempDir dir;
    const fs::path file = dir.path() / "p8.jsonl";
    {
        const HumanSession fresh(file);
        EXPECT_FALSE(fresh.openedEmpty()) << "no file before: a new session";
    }
    {
        HumanSession empty(file);  // the first run created the file and wrote nothing
        EXPECT_TRUE(empty.openedEmpty());
        fourActions(empty);
    }
    const HumanSession resumed(file);
    EXPECT_FALSE(resumed.openedEmpty());
    EXPECT_EQ(resumed.actions().size(), 4u);
}
