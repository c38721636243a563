#pragma once
// Helpers shared by the SynthHouse tests: the generated presets (once per test process) and
// graph utilities computed straight from the unobstructed flags.
#include <vector>

#include "core/synthhouse/generate_building.h"
#include "core/synthhouse/presets.h"

namespace proreff::testing {

inline std::vector<SynthBuilding> generatePreset(const std::string& name, uint64_t seed,
                                                 size_t limit = 1000) {
    std::vector<SynthBuilding> out;
    for (const auto& p : presetPlan(name, seed)) {
        if (out.size() >= limit) break;
        out.push_back(generateBuilding(p.spec, p.seed));
    }
    return out;
}

inline const std::vector<SynthBuilding>& paperBuildings() {
    static const std::vector<SynthBuilding> b = generatePreset("paper", 2024);
    return b;
}

/// Component label per viewpoint over unobstructed links, skipping viewpoints where skip[v].
inline std::vector<int> components(const SynthBuilding& b, const std::vector<bool>& skip = {}) {
    const size_t n = b.viewpoints.size();
    std::vector<int> comp(n, -1);
    int next = 0;
    for (size_t s = 0; s < n; ++s) {
        if (comp[s] >= 0 || (!skip.empty() && skip[s])) continue;
        std::vector<size_t> st{s};
        comp[s] = next;
        while (!st.empty()) {
            const size_t a = st.back();
            st.pop_back();
            for (size_t c = 0; c < n; ++c)
                if (b.viewpoints[a].unobstructed[c] && comp[c] < 0 && (skip.empty() || !skip[c])) {
                    comp[c] = next;
                    st.push_back(c);
                }
        }
        ++next;
    }
    return comp;
}

inline int componentCount(const std::vector<int>& comp) {
    int m = -1;
    for (int c : comp) m = std::max(m, c);
    return m + 1;
}

inline double floorZ(const SynthBuilding& b, int level) {
    return b.house.levels[static_cast<size_t>(level)].boxMin.z();
}

}  // namespace proreff::testing
