#include "core/search/agent_util.h"

#include <cmath>
#include <limits>

#include "core/util/rng.h"

namespace proreff {

int nearestUnvisited(const NavGraph& graph, int current, const std::vector<char>& visited) {
    const std::vector<double>& d = graph.distanceRow(current);
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int n = 0; n < graph.nodeCount(); ++n)
        if (!visited[size_t(n)] && d[size_t(n)] < bestDistance)
            best = n, bestDistance = d[size_t(n)];
    return best;
}

Decision towardNearestUnvisited(Decision out, const NavGraph& graph, int current,
                                const std::vector<char>& visited) {
    out.target = nearestUnvisited(graph, current, visited);
    out.info.mode = out.target >= 0 ? "explore" : "stop";
    out.stop = out.target < 0;
    return out;
}

uint64_t agentRandomSeed(uint64_t episodeSeed, uint64_t paramsSeed) {
    return mix64(episodeSeed ^ mix64(paramsSeed + 0x51ED5EEDull));
}

}  // namespace proreff
