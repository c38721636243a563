#include "app/studio/prediction_coloring.h"

#include <fmt/core.h>

#include <cmath>

#include "app/studio/explore_colorings.h"
#include "app/studio/studio.h"
#include "core/field/prediction_heatmap.h"

namespace proreff::app {

std::string PredictionColoring::unavailable(const Studio& s) const {
    return s.fields().empty() ? "colouring by prediction needs a field (--model)" : "";
}

int PredictionColoring::views(const Studio& s) const {
    return std::max<int>(1, int(s.fields().size()));
}

PointQuantity* PredictionColoring::quantity(Studio& s, int view) {
    const size_t i = size_t(view);
    return i < quantities_.size() && i < stats_.size() ? fittedToShown(s, quantities_[i]) : nullptr;
}

const PointQuantity* PredictionColoring::values(size_t f) const {
    return f < quantities_.size() && f < stats_.size() ? &quantities_[f] : nullptr;
}

std::string PredictionColoring::title(const Studio& s, int view) const {
    const size_t i = size_t(view);
    if (i >= s.fields().size()) return "";
    const std::string head = fmt::format("{}: predicted vs observed within {:.1f} m",
                                         s.fields()[i].label, s.state().radius);
    const PointQuantity* q = values(i);
    if (!q) return head + " (computing)";
    const PredictionStats& p = stats_[i];
    return fmt::format("{}: mean cos {:.3f} over {} points; colours {:.2f} to {:.2f}", head, p.mean,
                       p.points, q->range().lo, q->range().hi);
}

void PredictionColoring::clear() {
    for (PointQuantity& q : quantities_) q.clear();
    stats_.clear();
    shownRadius_ = 0.f;
}

void PredictionColoring::onFields(Studio&) {
    quantities_.clear();
    stats_.clear();
}

std::vector<CloudScalar> PredictionColoring::exportScalars(const Studio& s) const {
    std::vector<CloudScalar> out;
    for (size_t f = 0; f < s.fields().size(); ++f) {
        const PointQuantity* q = values(f);
        if (!q || !q->hasValues()) continue;
        std::string name =
            s.fields()[f].loaded.info.align ? "prediction_aligned" : "prediction_base";
        for (const CloudScalar& c : out)
            if (c.name == name) name += "_" + std::to_string(f);
        out.push_back({name, q->scalars()});
    }
    return out;
}

void PredictionColoring::request(Studio& s) {
    const StudioState& st = s.state();
    if (!st.pick || s.fields().empty() || jobs_.running("prediction")) return;
    const StoredFeatureCloud& cloud = *s.data().cloud;
    Eigen::VectorXf q(cloud.dim());
    cloud.embedding(st.pick->index, q.data());
    std::vector<const FieldModel*> fields;
    for (const StudioField& f : s.fields()) fields.push_back(&f.loaded.field);
    const size_t pick = st.pick->index;
    const float radius = st.radius;
    ++started_;
    // The cloud and the fields stay put while the job runs: whatever replaces them settles first.
    jobs_.start(
        "prediction", "computing the fields' predictions",
        [fields, q, at = st.pick->position, positions = &s.data().positions, &cloud, radius] {
            std::vector<std::vector<float>> out;
            for (const FieldModel* f : fields)
                out.push_back(
                    predictionAgreement(*f, q, at, *positions, cloud.embeddings().data(), radius));
            return out;
        },
        [this, &s, pick, radius](std::vector<std::vector<float>> result) {
            StudioState& st = s.state();
            if (!st.pick || st.pick->index != pick || st.radius != radius) {
                request(s);  // the pick or the radius moved on meanwhile: the last one counts
                return;
            }
            if (quantities_.size() != s.fields().size()) {  // once per fields: a range stays
                quantities_.clear();
                for (const StudioField& f : s.fields())
                    quantities_.emplace_back("prediction " + f.label, RangeFit::Percentile);
            }
            stats_.assign(s.fields().size(), {});
            shownRadius_ = radius;
            for (size_t f = 0; f < s.fields().size(); ++f) {
                PredictionStats& p = stats_[f];
                double sum = 0;
                for (float v : result[f])
                    if (std::isfinite(v)) ++p.points, sum += v;
                p.mean = p.points == 0 ? 0.0 : sum / double(p.points);
                quantities_[f].setScalars(std::move(result[f]));
                s.notify(fmt::format(
                    "{}: mean predicted-vs-observed cosine {:.4f} over {} points within {:.1f} m",
                    s.fields()[f].label, p.mean, p.points, radius));
            }
            if (st.color == "similarity") st.color = name();
            refreshShownColoring(s);
        });
}

}  // namespace proreff::app
