// Studio: its background work. The studio's own jobs (a building's load, an export) and every
// colouring's are taken in each frame; settle() waits for them all and the mode's.
#include <fmt/core.h>

#include <algorithm>

#include "app/studio/studio.h"

namespace proreff::app {

std::vector<Coloring*> Studio::allColorings() const {
    std::vector<Coloring*> out;
    for (const auto& m : modes_)
        for (Coloring* c : m->colorings()) out.push_back(c);
    return out;
}

std::string Studio::busyWith() const {
    std::string out;
    auto add = [&out](const std::string& what) {
        if (!what.empty()) out += (out.empty() ? "" : ", ") + what;
    };
    for (const Coloring* c : allColorings()) add(c->busyWith());
    add(jobs_.labels());
    add(mode().busyWith());
    return out;
}

void Studio::waitBackground() {
    // Until every colouring is idle: a callback may start another colouring's job (the rgb
    // colouring falls back to the PCA colours), whichever comes first in the list.
    const std::vector<Coloring*> colorings = allColorings();
    while (!std::all_of(colorings.begin(), colorings.end(), [](Coloring* c) { return c->idle(); }))
        for (Coloring* c : colorings) c->settle(true);
    jobs_.wait("export");
}

void Studio::pollBackground() {
    auto guarded = [this](auto&& take) {
        try {
            take();
        } catch (const std::exception& e) {
            notify(e.what());
        }
    };
    guarded([this] { jobs_.poll(); });
    for (Coloring* c : allColorings()) guarded([c] { c->settle(false); });
}

void Studio::settle() {
    jobs_.wait();
    waitBackground();
    mode().settle(*this);
}

}  // namespace proreff::app
