// Agents over a feature cloud with bad positions: an error naming the cloud, never memory
// indexed by a NaN (issue 26: 300 NaN floats at the start of positions.npy made
// `proreff search --agents qf-dino` crash with SIGSEGV or "corrupted size vs. prev_size").
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/io/npy.h"
#include "core/search/agent_factory.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

/// Sets the first `floats` values of both clouds' positions.npy to `value`.
void overwritePositions(const SearchTestWorld& w, size_t floats, float value) {
    for (const char* encoder : {"synth-dino", "synth-clip"}) {
        const auto file = featureDir(w.root(), w.scan(), encoder) / "positions.npy";
        const NpyArray a = readNpy(file, false);
        std::vector<float> p(a.values<float>().begin(), a.values<float>().end());
        ASSERT_GE(p.size(), floats);
        std::fill(p.begin(), p.begin() + long(floats), value);
        writeNpy(file, a.shape(), p);
    }
}

}  // namespace

TEST(SearchBadCloud, NaNPositionsAreADataErrorForTheAgentsThatOwnPointsByViewpoint) {
    TempDir dir;
    SearchTestWorld w(dir.path() / "data");
    w.addViewpoint(0, 0);
    w.addViewpoint(2, 0);
    w.addViewpoint(4, 0);
    w.link(0, 1);
    w.link(1, 2);
    for (int i = 0; i < 120; ++i)  // 100 of them (300 floats) become NaN
        w.addPoint(i % 3, Eigen::Vector3f(0.02f * float(i), 0.5f, 1.0f), 0.2f);
    w.write(false);
    for (const float bad :
         {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        overwritePositions(w, 300, bad);
        for (const char* name : {"qf-dino", "qf-clip", "cow"}) {
            SCOPED_TRACE(std::string(name) + " with " + std::to_string(bad));
            // The cloud's validator may refuse it on opening; otherwise the agent must.
            try {
                const SearchWorld world(w.root(), w.scan());
                const auto agent = createAgent(name, {});
                runEpisode(world, w.challenge("v0", {"v2"}), *agent);
                ADD_FAILURE() << "a cloud of NaN positions was searched without an error";
            } catch (const DataError& e) {
                EXPECT_NE(std::string(e.what()).find("positions.npy"), std::string::npos)
                    << e.what();
            }
        }
    }
}
