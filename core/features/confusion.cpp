#include "core/features/confusion.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/features/look_alikes.h"
#include "core/features/patch_cells.h"

namespace proreff {

namespace {

double share(size_t part, size_t whole) {
    return whole == 0 ? 0.0 : double(part) / double(whole);
}

}  // namespace

double TargetConfusion::offShareTau() const {
    return share(aboveTauOff, aboveTau);
}
double TargetConfusion::offShareStop() const {
    return share(aboveStopOff, aboveStop);
}
double TargetConfusion::stopShare() const {
    return share(stopViewpoints, viewpoints);
}
double TargetConfusion::falseStopShare() const {
    return share(falseStopViewpoints, viewpoints);
}

TargetConfusion& TargetConfusion::operator+=(const TargetConfusion& o) {
    viewpoints += o.viewpoints;
    patches += o.patches;
    aboveTau += o.aboveTau;
    aboveTauOff += o.aboveTauOff;
    aboveTauLookAlike += o.aboveTauLookAlike;
    aboveStop += o.aboveStop;
    aboveStopOff += o.aboveStopOff;
    stopViewpoints += o.stopViewpoints;
    falseStopViewpoints += o.falseStopViewpoints;
    return *this;
}

ConfusionAccumulator::ConfusionAccumulator(const Encoder& encoder, std::vector<std::string> targets,
                                           ConfusionOptions options)
    : options_(options) {
    for (std::string& t : targets) {
        t = normalizeCategoryName(t);
        families_.push_back(lookAlikeFamilyOf(t));
        texts_.push_back(encoder.encodeText(t).normalized());
        results_.push_back(TargetConfusion{t});
    }
}

void ConfusionAccumulator::addSpin(const std::vector<EncoderInput>& inputs,
                                   const std::vector<PatchGrid>& grids,
                                   const std::vector<bool>& present, const std::string& source) {
    const size_t nt = results_.size();
    if (inputs.size() != grids.size() || present.size() != nt)
        throw DataError(source, "spin inputs, grids and target flags disagree in size");
    // Per target: whether the spin passes the stop test on and off the target.
    std::vector<char> stopOn(nt, 0), stopOff(nt, 0);
    std::vector<CellCount> counts;
    std::vector<char> onTarget(nt), onLookAlike(nt);
    for (size_t i = 0; i < inputs.size(); ++i) {
        const EncoderInput& in = inputs[i];
        const PatchGrid& g = grids[i];
        if (!in.instances || in.instance.type() != CV_16UC1 || in.instance.rows < g.rows ||
            in.instance.cols < g.cols || g.rows <= 0 || g.cols <= 0)
            throw DataError(source,
                            fmt::format("image {} does not fit its {}x{} grid", i, g.cols, g.rows));
        if (nt > 0 && g.dim != texts_[0].size())
            throw DataError(source, fmt::format("patch dim {} differs from the encoder's {}", g.dim,
                                                texts_[0].size()));
        const std::vector<InstanceInfo>& infos = *in.instances;
        // Per instance id, resolved once per image: the target it is, the targets it resembles.
        std::vector<int> targetOf(infos.size(), -1);
        std::vector<std::vector<size_t>> lookAlikeOf(infos.size());
        for (size_t id = 1; id < infos.size(); ++id) {
            const std::string name = normalizeCategoryName(infos[id].category);
            const std::string& family = lookAlikeFamilyOf(name);
            for (size_t t = 0; t < nt; ++t) {
                if (name == results_[t].target)
                    targetOf[id] = int(t);
                else if (!family.empty() && family == families_[t])
                    lookAlikeOf[id].push_back(t);
            }
        }
        for (int r = 0; r < g.rows; ++r) {
            for (int c = 0; c < g.cols; ++c) {
                countCellInstances(in.instance, g.rows, g.cols, r, c, counts);
                std::fill(onTarget.begin(), onTarget.end(), 0);
                std::fill(onLookAlike.begin(), onLookAlike.end(), 0);
                for (const CellCount& e : counts) {
                    if (e.id == 0) continue;
                    if (e.id >= infos.size())
                        throw DataError(source,
                                        fmt::format("instance id {} has no InstanceInfo", e.id));
                    if (targetOf[e.id] >= 0) onTarget[size_t(targetOf[e.id])] = 1;
                    for (size_t t : lookAlikeOf[e.id]) onLookAlike[t] = 1;
                }
                const Eigen::Map<const Eigen::VectorXf> patch(g.patch(r, c), g.dim);
                for (size_t t = 0; t < nt; ++t) {
                    if (!present[t]) continue;
                    TargetConfusion& out = results_[t];
                    ++out.patches;
                    const float s = patch.dot(texts_[t]);
                    if (s <= options_.tau) continue;
                    ++out.aboveTau;
                    if (!onTarget[t]) {
                        ++out.aboveTauOff;
                        if (onLookAlike[t]) ++out.aboveTauLookAlike;
                    }
                    if (s <= options_.tauStop) continue;
                    ++out.aboveStop;
                    if (onTarget[t])
                        stopOn[t] = 1;
                    else
                        ++out.aboveStopOff, stopOff[t] = 1;
                }
            }
        }
    }
    for (size_t t = 0; t < nt; ++t) {
        if (!present[t]) continue;
        TargetConfusion& out = results_[t];
        ++out.viewpoints;
        if (stopOn[t] || stopOff[t]) ++out.stopViewpoints;
        if (stopOff[t] && !stopOn[t]) ++out.falseStopViewpoints;
    }
}

}  // namespace proreff
