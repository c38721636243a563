// Opening while the studio runs, in-process (the file dialog's open-data / open-field / open-runs
// as script lines): a studio started empty opens a data folder and a field (the hand-made world
// of tests/app/studio_world.h), and on the tiny world a run folder of `search`, whose episodes it
// then shows; the dialog draws headlessly. The errors the command line reports, naming the script
// file and line, stay end to end in tests/app/studio_open_test.cpp.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <fstream>
#include <opencv2/core.hpp>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/search/episode_io.h"
#include "run_cli.h"
#include "studio_world.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class StudioOpenInProcess : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = makeStudioWorld(dir_.path / "data");
        writeRandomField(dir_.path / "field.safetensors");
    }
    void TearDown() override { studio_.reset(); }

    /// A headless studio (480 x 320) with no data folder.
    Studio& openEmpty() {
        studio_.reset();
        StudioOptions o;
        o.width = 480;
        o.height = 320;
        studio_ = std::make_unique<Studio>(o, /*headless=*/true);
        return *studio_;
    }
    void run(const std::string& line) { runScriptLine(*studio_, line); }

    TempDir dir_{"studio_open_inprocess"};
    StudioWorld world_;
    std::unique_ptr<Studio> studio_;
};

TEST_F(StudioOpenInProcess, AnEmptyStudioOpensDataThenAField) {
    Studio& s = openEmpty();
    EXPECT_FALSE(s.hasData());
    run("open-data " + world_.root.string());
    ASSERT_TRUE(s.hasData());
    EXPECT_EQ(s.data().scan, world_.scan);
    EXPECT_EQ(s.data().viewpoints.size(), 2u);
    EXPECT_EQ(s.data().positions.size(), world_.points);
    run("query kettle");
    EXPECT_EQ(s.state().queryText, "kettle");
    EXPECT_EQ(s.state().color, "similarity");
    // Without a field, colouring by prediction is refused; with the field opened it is shown.
    try {
        run("color prediction");
        ADD_FAILURE() << "prediction without a field";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("needs a field"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(s.fields().empty());
    const fs::path field = dir_.path / "field.safetensors";
    run("open-field " + field.string());
    ASSERT_EQ(s.fields().size(), 1u);
    EXPECT_EQ(s.fields()[0].path, field);
    run("color prediction");
    EXPECT_EQ(s.state().color, "prediction");
    EXPECT_EQ(s.data().scan, world_.scan);  // the field did not reopen another building
}

TEST(StudioOpenRunsInProcess, AnEmptyStudioOpensTheDataThenARunFolderOfSearch) {
    TempDir dir("studio_open_runs_inprocess");
    const fs::path data = dir.path / "data", runs = dir.path / "runs";
    makeTinyWorld(data, dir.path);
    if (HasFatalFailure()) return;
    makeTinyChallenges(data, dir.path / "c.json", dir.path);
    if (HasFatalFailure()) return;
    const CliResult c =
        runCli("search --data " + quoted(data) + " --challenges " + quoted(dir.path / "c.json") +
                   " --agents bfs,dfs --seed 1 --out " + quoted(runs),
               dir.path);
    ASSERT_EQ(c.exitCode, 0) << c.err;
    StudioOptions o;
    o.width = 480;
    o.height = 320;
    Studio s(o, /*headless=*/true);
    runScriptLine(s, "open-data " + data.string());
    runScriptLine(s, "open-runs " + runs.string());
    EXPECT_EQ(std::string(s.mode().name()), "agents");
    const AgentsMode& m = s.agents();
    ASSERT_NE(m.challenge(), nullptr);
    EXPECT_EQ(s.data().scan, m.challenge()->scan);
    std::vector<std::string> names;
    for (const auto& t : m.tracks()) names.push_back(t.name);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"bfs", "dfs"}));
    runScriptLine(s, "run");
    EXPECT_GT(m.maxStep(), 0);
    EXPECT_EQ(m.timeline(), m.maxStep());
    // Each track shows the run's episode of that agent on the challenge.
    const EpisodeFile file = readEpisodeFile(runs / "episodes.jsonl");
    for (const auto& t : m.tracks()) {
        const auto e = std::find_if(file.episodes.begin(), file.episodes.end(), [&](auto& x) {
            return x.agent == t.name && x.challenge == m.challenge()->id;
        });
        ASSERT_NE(e, file.episodes.end()) << t.name;
        EXPECT_EQ(t.episode().path, e->path) << t.name;
        EXPECT_EQ(t.episode().success, e->success) << t.name;
        EXPECT_EQ(t.episode().decisions.size(), e->decisions.size()) << t.name;
    }
}

TEST_F(StudioOpenInProcess, TheFileDialogDrawsTheFolderListing) {
    Studio& s = openEmpty();
    const cv::Mat without = s.render().clone();
    run("dialog data " + world_.root.string());
    const cv::Mat with = s.render();
    // The dialog is a modal ImGui window, drawn within the studio's window.
    const ImGuiWindow* dialog = ImGui::FindWindowByName("###open");
    ASSERT_NE(dialog, nullptr) << "no dialog window";
    EXPECT_TRUE(dialog->Active);
    EXPECT_NE(std::string(dialog->Name).find("Open a data folder"), std::string::npos)
        << dialog->Name;
    const cv::Rect inside =
        cv::Rect(int(dialog->Pos.x), int(dialog->Pos.y), int(dialog->Size.x), int(dialog->Size.y)) &
        cv::Rect(0, 0, with.cols, with.rows);
    ASSERT_GT(inside.area(), 10000);
    ASSERT_EQ(with.size(), without.size());
    cv::Mat diff;
    cv::absdiff(with(inside), without(inside), diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 30), 2000) << "the dialog changed few pixels";
}

}  // namespace
