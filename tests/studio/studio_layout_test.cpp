// The docked layout (app/studio/studio_layout.h): its geometry alone, then every mode rendered
// in-process at 1280 x 720 with the panels it opens (colour bar, picked point, best cells, agent
// panels, the human study's panorama), checking that no panel rectangle meets a view rectangle
// and that each view's title lies inside its view.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <sstream>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "app/studio/studio_layout.h"
#include "app/studio/studio_script.h"
#include "core/field/field_model.h"
#include "core/search/challenge_io.h"
#include "run_cli.h"
#include "studio_world.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 1280, kHeight = 720;

bool startsWith(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

std::string describe(const UiBox& b) {
    return fmt::format("{} at ({:.0f}, {:.0f}) {:.0f} x {:.0f}", b.name, b.rect.x, b.rect.y,
                       b.rect.w, b.rect.h);
}

/// Renders a frame and checks the last frame's boxes: at least `views` views and `panels`
/// panels (the ones the state should show), no panel over a view (but its host), titles
/// inside their views, everything inside the window. `what` names the state in failures.
void expectNothingCovered(Studio& s, const std::string& what, size_t views,
                          const std::vector<std::string>& panels) {
    s.settle();
    ASSERT_FALSE(s.render().empty()) << what;
    const std::vector<UiBox>& boxes = s.uiBoxes();
    std::ostringstream all;
    for (const UiBox& b : boxes) all << "\n  " << describe(b);
    size_t viewCount = 0;
    const Rect window{0, 0, float(kWidth), float(kHeight)};
    for (const std::string& p : panels) {
        bool found = false;
        for (const UiBox& b : boxes) found |= b.name == "panel: " + p;
        EXPECT_TRUE(found) << what << ": no panel '" << p << "' drawn:" << all.str();
    }
    for (const UiBox& v : boxes) {
        if (!startsWith(v.name, "view: ")) continue;
        ++viewCount;
        EXPECT_GT(v.rect.w, 100.f) << what << ": " << describe(v);
        EXPECT_GT(v.rect.h, 100.f) << what << ": " << describe(v);
        EXPECT_TRUE(window.contains(v.rect)) << what << ": " << describe(v);
        for (const UiBox& p : boxes) {
            if (!startsWith(p.name, "panel: ") || p.name == v.host) continue;
            EXPECT_FALSE(p.rect.overlaps(v.rect))
                << what << ": " << describe(p) << " covers " << describe(v) << all.str();
        }
        for (const UiBox& other : boxes) {
            if (startsWith(other.name, "view: ") && &other != &v) {
                EXPECT_FALSE(other.rect.overlaps(v.rect)) << what << ": " << describe(other);
            }
        }
    }
    EXPECT_GE(viewCount, views) << what << all.str();
    for (const UiBox& t : boxes) {
        if (!startsWith(t.name, "title: ")) continue;
        const std::string view = "view: " + t.name.substr(7);
        bool inside = false;
        for (const UiBox& v : boxes) inside |= v.name == view && v.rect.contains(t.rect);
        EXPECT_TRUE(inside) << what << ": " << describe(t) << " is not inside its view"
                            << all.str();
    }
}

}  // namespace

TEST(StudioLayout, ColumnsStripAndStatusBarLeaveTheViewsTheRest) {
    const StudioLayout l = dockLayout(1280, 720, {316, 300, 210}, 3);
    ASSERT_EQ(l.views.size(), 3u);
    ASSERT_EQ(l.under.size(), 3u);
    EXPECT_FLOAT_EQ(l.left.w, 316);
    EXPECT_FLOAT_EQ(l.right.x, 1280 - 300);
    EXPECT_FLOAT_EQ(l.status.y, 720 - kStatusBarHeight);
    for (size_t i = 0; i < 3; ++i) {
        const Rect& v = l.views[i];
        for (const Rect& panel : {l.left, l.right, l.status, l.under[0], l.under[1], l.under[2]})
            EXPECT_FALSE(panel.overlaps(v)) << i;
        EXPECT_FLOAT_EQ(l.under[i].x, v.x);
        EXPECT_FLOAT_EQ(l.under[i].y, v.bottom());
        EXPECT_FLOAT_EQ(l.under[i].bottom(), l.status.y);
        if (i > 0) {
            EXPECT_FLOAT_EQ(v.x, l.views[i - 1].right() + kViewGap);
        }
    }
    EXPECT_NEAR(l.views[2].right(), l.right.x, 3 * 1.f);
    // A small window: the columns give way, the views keep half the width.
    const StudioLayout small = dockLayout(400, 300, {316, 300, 500}, 1);
    EXPECT_LE(small.left.w, 100);
    EXPECT_LE(small.right.w, 100);
    EXPECT_GE(small.views[0].w, 200);
    EXPECT_GE(small.views[0].h, 0.6f * (300 - kStatusBarHeight) - 1);
    // Without the UI nothing is docked: the views share the whole window.
    const StudioLayout bare = dockLayout(640, 480, {316, 300, 100}, 2, false);
    ASSERT_EQ(bare.views.size(), 2u);
    EXPECT_FLOAT_EQ(bare.views[0].x, 0);
    EXPECT_FLOAT_EQ(bare.views[0].w, 318);
    EXPECT_FLOAT_EQ(bare.views[1].right(), 640);
    EXPECT_FLOAT_EQ(bare.views[1].h, 480);
    EXPECT_TRUE(bare.under.empty());
}

TEST(StudioLayout, StackedSlotsShareWhatTheFixedOnesLeave) {
    const auto slots = stackRects({10, 20, 100, 400}, {100, 0, 0});
    ASSERT_EQ(slots.size(), 3u);
    EXPECT_FLOAT_EQ(slots[0].h, 100);
    EXPECT_FLOAT_EQ(slots[1].y, 120);
    EXPECT_FLOAT_EQ(slots[1].h, 150);
    EXPECT_FLOAT_EQ(slots[2].bottom(), 420);
    EXPECT_FALSE(slots[0].overlaps(slots[1]));
    EXPECT_FALSE(slots[1].overlaps(slots[2]));
}

TEST(StudioLayout, NoPanelCoversAViewInTheExploreMode) {
    TempDir dir("layout_explore");
    const StudioWorld world = makeStudioWorld(dir.path / "data");
    const fs::path a = dir.path / "a.safetensors", b = dir.path / "b.safetensors";
    writeRandomField(a, 1);
    writeRandomField(b, 2);
    StudioOptions o;
    o.data = world.root;
    o.width = kWidth;
    o.height = kHeight;
    o.model = a;
    o.base = b;
    Studio s(o, true);
    s.settle();
    expectNothingCovered(s, "explore, rgb", 1, {"Scene", "Colour", "##status"});
    runScriptLine(s, "query kettle");
    expectNothingCovered(s, "explore, a query", 1, {"Scene", "Colour", "Colour bar"});
    runScriptLine(s, "pick-point " + std::to_string(world.kettleBegin));
    expectNothingCovered(s, "explore, a pick: two fields side by side", 2,
                         {"Scene", "Colour", "Colour bar", "Picked point"});
    runScriptLine(s, "color cells");
    expectNothingCovered(s, "explore, cells", 1,
                         {"Scene", "Colour", "Colour bar", "Picked point", "Best cells"});
    // Every colour bar is labelled: each colouring that shows scalars has a caption.
    for (Coloring* c : s.mode().colorings()) {
        if (!c->unavailable(s).empty()) continue;
        const PointQuantity* q = c->quantity(s, 0);
        if (!q || q->isColor() || !q->hasValues()) continue;  // no bar: drawColorBar's rule
        EXPECT_FALSE(c->caption().empty()) << c->name() << "'s colour bar has no label";
    }
}

TEST(StudioLayout, NoPanelCoversAViewInTheAgentsMode) {
    TempDir dir("layout_agents");
    makeTinyWorld(dir.path / "data", dir.path);
    if (testing::Test::HasFatalFailure()) return;
    makeTinyChallenges(dir.path / "data", dir.path / "c.json", dir.path);
    for (const std::vector<std::string>& agents :
         {std::vector<std::string>{"qf-dino", "bfs"},
          std::vector<std::string>{"qf-dino", "bfs", "dfs", "random"}}) {
        StudioOptions o;
        o.data = dir.path / "data";
        o.challenges = dir.path / "c.json";
        o.agents = agents;
        o.width = kWidth;
        o.height = kHeight;
        Studio s(o, true);
        s.settle();
        runScriptLine(s, "step 2");
        std::vector<std::string> panels = {"Agents", "Colour bar"};
        for (size_t i = 0; i < agents.size(); ++i)
            panels.push_back(fmt::format("{}##agent{}", s.agents().tracks()[i].name, i));
        expectNothingCovered(s, fmt::format("agents, {} of them", agents.size()), agents.size(),
                             panels);
        for (Coloring* c : s.mode().colorings())
            EXPECT_FALSE(c->caption().empty()) << c->name() << "'s colour bar has no label";
    }
}

TEST(StudioLayout, NoPanelCoversThePanoramaInTheHumanMode) {
    TempDir dir("layout_human");
    const fs::path data = dir.path / "data";
    makeTinyWorld(data, dir.path);
    if (testing::Test::HasFatalFailure()) return;
    for (const char* split : {"val", "test"}) {
        const CliResult r =
            runCli("challenges --data " + quoted(data) + " --split " + split + " --seed 2 --out " +
                       quoted(dir.path / (std::string(split) + ".json")),
                   dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    StudioOptions o;
    o.data = data;
    o.human = true;
    o.challenges = dir.path / "test.json";
    o.practice = dir.path / "val.json";
    o.participant = "layout";
    o.sessions = dir.path / "sessions";
    o.count = 1;
    o.width = kWidth;
    o.height = kHeight;
    Studio s(o, true);
    s.settle();
    runScriptLine(s, "practice");
    expectNothingCovered(s, "human, practice", 1, {"Human baseline", "##status"});
    runScriptLine(s, "give-up");
    runScriptLine(s, "begin-study");
    expectNothingCovered(s, "human, study", 1, {"Human baseline", "##status"});
}
