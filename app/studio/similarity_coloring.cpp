#include "app/studio/similarity_coloring.h"

#include <fmt/core.h>

#include <cmath>

#include "app/studio/explore_colorings.h"
#include "app/studio/studio.h"
#include "core/features/similarity.h"

namespace proreff::app {

namespace {

/// Index and value of the largest finite scalar; value -inf when none.
std::pair<size_t, float> best(const std::vector<float>& s) {
    size_t at = 0;
    float v = -INFINITY;
    for (size_t i = 0; i < s.size(); ++i)
        if (std::isfinite(s[i]) && s[i] > v) v = s[i], at = i;
    return {at, v};
}

}  // namespace

SimilarityColoring::SimilarityColoring() = default;
SimilarityColoring::~SimilarityColoring() = default;

std::string SimilarityColoring::unavailable(const Studio& s) const {
    return s.data().hasCloud() ? "" : "no feature cloud loaded";
}

PointQuantity* SimilarityColoring::quantity(Studio& s, int) {
    return fittedToShown(s, similarity_);
}

std::string SimilarityColoring::title(const Studio& s, int) const {
    const StudioState& st = s.state();
    if (st.similarityOfPick && st.pick)
        return fmt::format("similarity to point {}", st.pick->index);
    if (!st.queryText.empty()) return fmt::format("similarity to \"{}\"", st.queryText);
    return "";
}

void SimilarityColoring::onScene(Studio&) {
    similarity_.clear();
    textSide_.reset();
    queryVector_.resize(0);
}

std::vector<CloudScalar> SimilarityColoring::exportScalars(const Studio&) const {
    if (!similarity_.hasValues()) return {};
    return {{"similarity", similarity_.scalars()}};
}

const Eigen::VectorXf& SimilarityColoring::query(Studio& s, const std::string& text) {
    const SceneData& d = s.data();
    if (!textSide_)
        textSide_ = std::make_unique<TextSide>(DataProfile(d.folder.root), d.cloud->meta());
    queryVector_ = textSide_->embed(text);
    compute(s, queryVector_, [&s, text](size_t at, float v) {
        const Eigen::Vector3f& p = s.data().positions[at];
        s.notify(fmt::format("query {}: max similarity {:.4f} at point {} ({:.2f}, {:.2f}, {:.2f})",
                             text, v, at, p.x(), p.y(), p.z()));
    });
    return queryVector_;
}

void SimilarityColoring::toPoint(Studio& s, size_t index) {
    const StoredFeatureCloud& cloud = *s.data().cloud;
    Eigen::VectorXf q(cloud.dim());
    cloud.embedding(index, q.data());
    compute(s, std::move(q), {});
}

void SimilarityColoring::compute(Studio& s, Eigen::VectorXf q,
                                 std::function<void(size_t, float)> done) {
    // The cloud stays put while the job runs: whatever replaces it settles first.
    jobs_.start(
        "similarity", "computing the similarity",
        [cloud = s.data().cloud.get(), q = std::move(q)] {
            return cosineToQueryHalf(cloud->embeddings().data(), cloud->size(), q);
        },
        [this, &s, done](std::vector<float> values) {
            const auto [at, v] = best(values);
            similarity_.setScalars(std::move(values));
            if (done) done(at, v);
            if (s.state().color == name()) quantity(s, 0);
        });
}

}  // namespace proreff::app
