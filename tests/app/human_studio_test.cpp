// The human-baseline mode end to end on the tiny world (one building per split, merged into one
// challenge file so that three buildings can be assigned): a scripted headless session of three
// challenges exported by `proreff human-export` and scored by `proreff report`, a studio killed
// with SIGKILL mid-session that resumes with every completed action, and the study in a real
// window. The mode's state (the practice's building, the resumed view, zoom, the last
// challenge's line) is tested in-process in tests/studio/human_inprocess_test.cpp.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <thread>

#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/human_agent.h"
#include "core/search/human_assign.h"
#include "core/search/human_export.h"
#include "core/search/human_study.h"
#include "core/search/search_world.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class HumanStudio : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("human_studio");
        const fs::path data = dir_->path / "data";
        makeTinyWorld(data, dir_->path);
        if (HasFatalFailure()) return;
        CliResult r;
        ChallengeSet all;
        for (const char* split : {"train", "val", "test"}) {
            const fs::path c = dir_->path / (std::string(split) + ".json");
            r = runCli("challenges --data " + quoted(data) + " --split " + split +
                           " --seed 2 --out " + quoted(c),
                       dir_->path);
            ASSERT_EQ(r.exitCode, 0) << r.err;
            for (const Challenge& ch : readChallenges(c).challenges) all.challenges.push_back(ch);
        }
        writeChallenges(dir_->path / "c.json", all);
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }
    static fs::path data() { return dir_->path / "data"; }
    static fs::path challenges() { return dir_->path / "c.json"; }
    static fs::path scratch() { return dir_->path; }
    static std::string viewArgs(const std::string& participant, const fs::path& sessions) {
        return "view --human --data " + quoted(data()) + " --challenges " + quoted(challenges()) +
               " --participant " + participant + " --sessions " + quoted(sessions) +
               " --count 3 --seed 4 --size 320x240";
    }
    static TempDir* dir_;
};

TempDir* HumanStudio::dir_ = nullptr;

/// The script the studio gets, and the episodes the simulator gives for it: challenge 1 along
/// the shortest path to a goal and "I found it", 2 one move then give up, 3 give up at once.
std::string playScript(const fs::path& data, const std::vector<Challenge>& played,
                       std::vector<Episode>& expected, const fs::path& shot) {
    SearchWorldOptions options;
    options.encoders = {"synth-dino"};
    options.goals = false;
    EpisodeOptions episodeOptions;
    episodeOptions.seed = 4;
    std::string script = "begin-study\nframes 2\nscreenshot " + shot.string() + "\n";
    for (size_t k = 0; k < played.size(); ++k) {
        const Challenge& c = played[k];
        const SearchWorld world(data, c.scan, options);
        const NavGraph& g = world.graph();
        HumanTrial trial(world, c, episodeOptions);
        if (k == 0) {
            const std::vector<int> path = g.shortestPath(g.nodeOf(c.start), g.nodeOf(c.goals[0]));
            for (size_t i = 1; i < path.size() && !trial.scored(); ++i) {
                script += "move-to " + g.id(path[i]) + "\n";
                trial.moveTo(path[i]);
            }
            script += "look 120 5\nfound 30 -10\n";  // scored on arrival, then declared
            trial.declareFound(30, -10);
        } else if (k == 1 && !trial.done()) {
            script += "move-neighbour 0\n";
            trial.moveTo(g.neighbours(trial.current()).front().node);
        }
        if (!trial.done()) {
            script += "give-up\n";
            trial.giveUp();
        }
        expected.push_back(trial.episode());
    }
    return script;
}

}  // namespace

TEST_F(HumanStudio, ScriptedSessionOfThreeChallengesIsScoredByReport) {
    const ChallengeSet set = readChallenges(challenges());
    const std::vector<Challenge> played = assignChallenges(set.challenges, "p1", 3, 4);
    ASSERT_EQ(played.size(), 3u);
    std::vector<Episode> expected;
    const fs::path shot = scratch() / "human.png";
    const fs::path script = scratch() / "human.script";
    std::ofstream(script) << playScript(data(), played, expected, shot);
    EXPECT_TRUE(expected[0].success);
    const fs::path sessions = scratch() / "sessions1";
    CliResult r = runCli(viewArgs("p1", sessions) + " --script " + quoted(script), scratch());
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("finished (3 challenges)"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(shot));
    const fs::path session = sessions / "p1.jsonl";
    EXPECT_TRUE(readHumanSession(session).actions.back().type == "done");

    const fs::path episodes = scratch() / "human1" / "episodes.jsonl";
    r = runCli("human-export " + quoted(session) + " --data " + quoted(data()) + " --challenges " +
                   quoted(challenges()) + " --out " + quoted(episodes),
               scratch());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const EpisodeFile file = readEpisodeFile(episodes);
    ASSERT_EQ(file.episodes.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
        const Episode& e = file.episodes[k];
        EXPECT_EQ(e.agent, "human");
        EXPECT_EQ(e.challenge, played[k].id);
        EXPECT_EQ(e.success, expected[k].success);
        EXPECT_EQ(e.stopReason, expected[k].stopReason);
        EXPECT_EQ(e.steps, expected[k].steps);
        EXPECT_EQ(e.path, expected[k].path);
        EXPECT_NEAR(e.spl, expected[k].spl, 1e-9);
    }
    r = runCli("report " + quoted(episodes.parent_path()) + " --data " + quoted(data()), scratch());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("| Human Participants |"), std::string::npos) << r.out;
    // The export records its challenge file; runs of another challenge file are not merged.
    const std::string sidecar = slurpFile(episodes.string() + ".run.json");
    EXPECT_NE(sidecar.find("\"challenges_hash\""), std::string::npos) << sidecar;
    const fs::path foreign = scratch() / "foreign_run";
    fs::create_directories(foreign);
    fs::copy_file(episodes, foreign / "episodes.jsonl");
    std::ofstream(foreign / "run.json") << "{\"challenges_hash\": \"0123456789abcdef\"}\n";
    r = runCli("report " + quoted(episodes.parent_path()) + " " + quoted(foreign), scratch());
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("record different challenge files"), std::string::npos) << r.err;

    // The session is finished: opening it again moves nothing, a move is an error.
    std::ofstream(script) << "move-neighbour 0\n";
    r = runCli(viewArgs("p1", sessions) + " --script " + quoted(script), scratch());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("finished"), std::string::npos) << r.err;

    // A session naming a challenge that is not in the file: an error naming the session.
    ChallengeSet other = set;
    std::erase_if(other.challenges, [&](const Challenge& c) { return c.id == played[0].id; });
    writeChallenges(scratch() / "other.json", other);
    r = runCli("human-export " + quoted(session) + " --data " + quoted(data()) + " --challenges " +
                   quoted(scratch() / "other.json") + " --out " + quoted(scratch() / "x.jsonl"),
               scratch());
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("p1.jsonl"), std::string::npos) << r.err;
}

TEST_F(HumanStudio, KilledMidSessionResumesWithEveryCompletedAction) {
    const fs::path sessions = scratch() / "sessions2";
    const fs::path session = sessions / "p2.jsonl";
    const fs::path script = scratch() / "slow.script";
    {
        std::ofstream out(script);
        out << "begin-study\n";
        for (int i = 0; i < 200; ++i)
            out << "frames 15\nlook " << 30 * i << " 0\nmove-neighbour 0\n";
    }
    const std::string command = "exec " + quoted(PROREFF_BINARY) + " " + viewArgs("p2", sessions) +
                                " --script " + quoted(script) + " > /dev/null 2>&1";
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    const auto lines = [&] {
        const std::string text = slurpFile(session);
        return std::count(text.begin(), text.end(), '\n');
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (lines() < 6 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the studio ended before it was killed";
    ASSERT_GE(lines(), 6);

    // Every complete line is an action; at most a partial last line is lost.
    const HumanSessionFile before = readHumanSession(session);
    ASSERT_GE(before.actions.size(), 6u);
    const HumanProgress at = replayHumanSession(before.actions);
    HumanStudyOptions o;
    o.data = data();
    o.sessions = sessions;
    o.participant = "p2";
    o.count = 3;
    o.seed = 4;
    const ChallengeSet set = readChallenges(challenges());
    {
        HumanStudy study(set, o);  // the lock died with the studio
        const auto& actions = study.session().actions();
        ASSERT_GE(actions.size(), before.actions.size());
        for (size_t k = 0; k < before.actions.size(); ++k) {
            EXPECT_EQ(actions[k].type, before.actions[k].type) << k;
            EXPECT_EQ(actions[k].time, before.actions[k].time) << k;
            EXPECT_EQ(actions[k].to, before.actions[k].to) << k;
        }
        if (at.inChallenge && !at.gaveUp && !study.finished() &&
            study.challenge()->id == at.challenge) {
            EXPECT_EQ(study.viewpoint(), at.current);
            EXPECT_EQ(study.steps(), at.steps);
        }
    }
    // The studio resumes it (the participant typed this time, as a script action): the next move
    // starts where the killed one stopped.
    const size_t count = readHumanSession(session).actions.size();
    const HumanProgress now = replayHumanSession(readHumanSession(session).actions);
    ASSERT_FALSE(now.finished());
    std::ofstream(script) << "participant p2\nmove-neighbour 0\n";
    const std::string args = viewArgs("p2", sessions);
    CliResult r =
        runCli(args.substr(0, args.find(" --participant")) + " --sessions " + quoted(sessions) +
                   " --count 3 --seed 4 --size 320x240 --script " + quoted(script),
               scratch());
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const HumanSessionFile after = readHumanSession(session);
    ASSERT_GT(after.actions.size(), count + 1);
    EXPECT_EQ(after.actions[count].type, "resume");  // the dead time is not the challenge's
    EXPECT_NE(r.out.find("resumed p2's session at challenge"), std::string::npos) << r.out;
    EXPECT_EQ(after.actions[count + 1].type, "move");
    EXPECT_EQ(after.actions[count + 1].from, now.current);
}

TEST_F(HumanStudio, KilledAtThirtyRandomMomentsLosesNoActionAndResumesInPlace) {
    const fs::path sessions = scratch() / "sweep";
    const fs::path script = scratch() / "sweep.script";
    {
        std::ofstream out(script);
        out << "begin-study\n";
        for (int i = 0; i < 300; ++i)
            out << "frames 3\nlook " << 30 * i << " 0\nmove-neighbour 0\n";
    }
    const ChallengeSet set = readChallenges(challenges());
    std::mt19937 rng(17);
    std::uniform_int_distribution<int> delay(100, 4000);  // start-up opens the study first
    const int wanted = killSweepCount(30);
    int participant = 0, kills = 0, grew = 0, resumedInPlace = 0, code = -1;
    const auto name = [&] { return "s" + std::to_string(participant); };
    std::vector<HumanAction> before;
    for (int attempt = 0; attempt < 3 * wanted && kills < wanted; ++attempt) {
        const fs::path session = sessions / (name() + ".jsonl");
        if (!killAfter(
                spawnCli(viewArgs(name(), sessions) + " --script " + quoted(script), scratch()),
                delay(rng), &code)) {
            // It ended first: the script ran out, or the participant finished every challenge
            // (the next move then fails on "finished"), who is replaced by a new one.
            const std::string err = slurpFile(scratch() / "spawn_stderr.txt");
            ASSERT_TRUE(code == 0 || err.find("finished") != std::string::npos) << code << err;
            before = readHumanSession(session).actions;
            if (replayHumanSession(before).finished()) {
                ++participant;
                before.clear();
            }
            continue;
        }
        ++kills;
        if (!fs::exists(session)) continue;  // killed before the session began
        std::vector<HumanAction> now;
        ASSERT_NO_THROW(now = readHumanSession(session).actions) << "kill " << kills;
        // Every action written before this kill is still there, unchanged.
        ASSERT_GE(now.size(), before.size()) << "kill " << kills;
        if (now.size() > before.size()) ++grew;
        for (size_t k = 0; k < before.size(); ++k) {
            EXPECT_EQ(now[k].type, before[k].type) << "kill " << kills << " action " << k;
            EXPECT_EQ(now[k].time, before[k].time) << "kill " << kills << " action " << k;
            EXPECT_EQ(now[k].to, before[k].to) << "kill " << kills << " action " << k;
        }
        // The session resumes where the last written action left the participant.
        const HumanProgress at = replayHumanSession(now);
        HumanStudyOptions o;
        o.data = data();
        o.sessions = sessions;
        o.participant = name();
        o.count = 3;
        o.seed = 4;
        {
            HumanStudy study(set, o);
            if (at.inChallenge && !at.gaveUp && !study.finished() &&
                study.challenge()->id == at.challenge) {
                ++resumedInPlace;
                EXPECT_EQ(study.viewpoint(), at.current) << "kill " << kills;
                EXPECT_EQ(study.steps(), at.steps) << "kill " << kills;
            }
        }
        before = readHumanSession(session).actions;
    }
    EXPECT_EQ(kills, wanted);
    // Most kills land mid-session, after the studio wrote actions (not all during start-up).
    EXPECT_GE(grew, wanted / 2) << grew << " of " << kills << " kills followed new actions";
    EXPECT_GE(resumedInPlace, wanted / 2) << resumedInPlace << " of " << kills;
}

namespace {

/// xdotool on the test's display; false when it fails.
bool xdo(const std::string& args) {
    return std::system(("xdotool " + args + " > /dev/null 2>&1").c_str()) == 0;
}

/// A key held for 150 ms: ImGui samples keys once a frame, so a press and release between two
/// frames would be lost (a person's key press lasts longer than a frame).
void press(const std::string& key) {
    xdo("keydown " + key);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    xdo("keyup " + key);
}

bool waitFor(const std::function<bool()>& done, int seconds = 30) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (!done()) {
        if (std::chrono::steady_clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
}

}  // namespace

// The study in a real window, with the mouse and keyboard only (xdotool): the ID typed, the
// practice played and given up (nothing written), one move, a double click on "Back" (one move
// back, not two), a click on the panorama and F ("I found it" with that direction), then G and
// Enter (a confirmed give-up that is not a step), and the summary.
TEST_F(HumanStudio, ARealWindowPlaysTheStudyWithMouseAndKeys) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
    if (std::system("command -v xdotool > /dev/null 2>&1") != 0) GTEST_SKIP() << "no xdotool";
    const fs::path sessions = scratch() / "window_sessions";
    const fs::path session = sessions / "win1.jsonl";
    const DisplayLock display;
    const pid_t studio = spawnCli("view --human --backend glfw --data " + quoted(data()) +
                                      " --challenges " + quoted(challenges()) + " --sessions " +
                                      quoted(sessions) + " --count 2 --seed 4 --size 1280x720",
                                  scratch());
    struct Closer {
        pid_t pid;
        ~Closer() {
            kill(pid, SIGTERM);
            int status = 0;
            waitpid(pid, &status, 0);
        }
    } closer{studio};
    const auto out = [&] { return slurpFile(scratch() / "spawn_stdout.txt"); };
    const auto lines = [&] { return readHumanSession(session).actions.size(); };
    ASSERT_TRUE(focusWindowOf(studio)) << slurpFile(scratch() / "spawn_stderr.txt");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    xdo("type --delay 100 win1");
    press("Return");
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    press("p");  // the practice
    std::this_thread::sleep_for(std::chrono::seconds(2));
    press("1");
    std::this_thread::sleep_for(std::chrono::seconds(1));
    press("g");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    press("Return");
    ASSERT_TRUE(waitFor([&] { return out().find("practice: ") != std::string::npos; })) << out();
    EXPECT_FALSE(fs::exists(session)) << "the practice wrote to the session";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    press("Return");  // begin the study
    ASSERT_TRUE(waitFor([&] { return fs::exists(session) && lines() >= 2; })) << out();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    press("1");
    ASSERT_TRUE(waitFor([&] { return lines() >= 3; })) << out();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    // "Back" sits at the bottom left of a 1280x720 window; two clicks 100 ms apart.
    xdo("mousemove --sync 30 660 click --repeat 2 --delay 100 1");
    ASSERT_TRUE(waitFor([&] { return lines() >= 4; })) << out();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    xdo("mousemove --sync 640 350 click 1");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    press("f");
    ASSERT_TRUE(waitFor([&] { return lines() >= 7; })) << out();  // found, done, challenge
    std::this_thread::sleep_for(std::chrono::seconds(1));
    press("g");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    press("Return");
    ASSERT_TRUE(waitFor([&] { return out().find("finished (2 challenges)") != std::string::npos; }))
        << out();

    const std::vector<HumanAction> a = readHumanSession(session).actions;
    std::vector<std::string> types;
    for (const HumanAction& x : a) types.push_back(x.type);
    EXPECT_EQ(types, (std::vector<std::string>{"start", "challenge", "move", "move", "found",
                                               "done", "challenge", "give_up", "done"}));
    ASSERT_EQ(a.size(), 9u);
    EXPECT_EQ(a[3].to, a[1].start) << "back to the start, once";
    EXPECT_EQ(a[3].from, a[2].to);
    EXPECT_LE(std::abs(a[4].yaw), 180.0);
    EXPECT_LE(std::abs(a[4].pitch), 90.0);
    const ChallengeSet set = readChallenges(challenges());
    const std::vector<Episode> played =
        exportEpisodes(session, set, [&](const std::string& scan) -> const SearchWorld& {
            static std::map<std::string, std::unique_ptr<SearchWorld>> worlds;
            SearchWorldOptions o;
            o.encoders = {"synth-dino"};
            o.goals = false;
            auto& w = worlds[scan];
            if (!w) w = std::make_unique<SearchWorld>(data(), scan, o);
            return *w;
        });
    ASSERT_EQ(played.size(), 2u);
    EXPECT_EQ(played[0].human->participant, "win1");
    EXPECT_EQ(played[0].human->declared, "found");
    EXPECT_EQ(played[1].human->declared, "gave_up");
    EXPECT_EQ(played[1].steps, 0) << "giving up is not a step";
    EXPECT_GT(played[0].human->seconds, 1.0);
}
