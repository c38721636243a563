#include "app/studio/coloring.h"

#include <fmt/core.h>

#include <cmath>

#include "app/studio/point_quantity.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/viz/colormap.h"

namespace proreff::app {

namespace {

/// The quantities, refused for colours (no map, no range).
std::vector<PointQuantity*> scalarsOnly(std::vector<PointQuantity*> qs, const char* what) {
    for (const PointQuantity* q : qs)
        if (q->isColor())
            throw UsageError(
                fmt::format("the {} colouring shows colours: it has no {}", q->name(), what));
    return qs;
}

}  // namespace

Coloring& shownColoring(Studio& studio) {
    Coloring* c = studio.coloring();
    if (!c) throw UsageError(fmt::format("the {} mode colours nothing", studio.mode().name()));
    return *c;
}

void refreshShownColoring(Studio& studio) {
    if (!studio.data().hasCloud()) return;
    if (Coloring* c = studio.coloring()) c->quantity(studio, 0);
}

void Coloring::settle(bool wait) {
    if (wait)
        jobs_.wait();
    else
        jobs_.poll();
}

std::vector<PointQuantity*> Coloring::shownQuantities(Studio& studio) {
    std::vector<PointQuantity*> out;
    for (int i = 0; i < views(studio); ++i)
        if (PointQuantity* q = quantity(studio, i)) out.push_back(q);
    return out;
}

void Coloring::setColormap(Studio& studio, const std::string& map) {
    colormapLut(map);  // throws UsageError listing the maps
    for (PointQuantity* q : scalarsOnly(shownQuantities(studio), "colour map")) q->setColormap(map);
}

void Coloring::setRange(Studio& studio, float lo, float hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
        throw UsageError(fmt::format("range needs LO < HI, got {} {}", lo, hi));
    for (PointQuantity* q : scalarsOnly(shownQuantities(studio), "range")) {
        q->setManualRange(lo, hi);
        q->prepare(studio.visibility(), studio.visibilityVersion());
    }
}

void Coloring::setRangeFit(Studio& studio, RangeFit fit, float low, float high) {
    const std::vector<PointQuantity*> qs = scalarsOnly(shownQuantities(studio), "range");
    for (PointQuantity* q : qs) {
        if (fit == RangeFit::Percentile) q->setPercentiles(low, high);
        q->setFit(fit);
        q->prepare(studio.visibility(), studio.visibilityVersion());
    }
    if (!qs.empty())
        studio.notify(fmt::format("{} range {}: {:.3f} to {:.3f}", qs.front()->name(),
                                  rangeFitName(fit), qs.front()->range().lo,
                                  qs.front()->range().hi));
}

}  // namespace proreff::app
