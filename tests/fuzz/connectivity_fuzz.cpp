// libFuzzer target: parseConnectivity must either return viewpoints that satisfy its promises or
// throw DataError; anything else (a crash, another exception, a sanitizer report) is a bug.
// Seeds (from the real 8-viewpoint gZ6f7yhEvPG graph) in tests/fuzz/connectivity_corpus/; run:
//   build-fuzz/tests/connectivity_fuzz -max_total_time=180 -max_len=4096
//       -dict=tests/fuzz/connectivity.dict CORPUS_COPY_DIR
// (build-fuzz configured with -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined so
// that proreff_core is instrumented too).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "core/world/connectivity.h"
#include "core/world/floors.h"
#include "core/world/nav_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<proreff::Viewpoint> viewpoints;
    try {
        viewpoints = proreff::parseConnectivity(text, "fuzz");
    } catch (const proreff::DataError&) {
        return 0;
    }
    for (const auto& v : viewpoints)
        if (v.id.empty() || !v.pose.allFinite() || !std::isfinite(v.height) ||
            v.visible.size() != viewpoints.size() || v.unobstructed.size() != viewpoints.size())
            std::abort();
    const proreff::NavGraph graph(viewpoints);
    if (graph.nodeCount() > 0) (void)graph.shortestPath(0, graph.nodeCount() - 1);
    if (proreff::inferFloors(viewpoints).size() != viewpoints.size()) std::abort();
    // what was read must write and read back (DataError here would escape and be reported)
    if (proreff::parseConnectivity(proreff::formatConnectivity(viewpoints), "again").size() !=
        viewpoints.size())
        std::abort();
    return 0;
}
