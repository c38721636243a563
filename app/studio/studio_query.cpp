// Studio: heatmaps. A text query or a picked point's embedding gives the similarity scalars; with
// fields loaded, a pick also gives each field's prediction around it. Only the scalar buffers
// are re-uploaded.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/studio/background_job.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/data/text_side.h"
#include "core/errors.h"
#include "core/features/similarity.h"
#include "core/field/prediction_heatmap.h"
#include "core/geometry/picking.h"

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

void Studio::setQuery(const std::string& text) {
    if (!data_.hasCloud()) throw UsageError("no feature cloud loaded: nothing to query");
    if (text.empty()) throw UsageError("empty query");
    if (!textSide_)
        textSide_ = std::make_unique<TextSide>(DataProfile(data_.folder.root), data_.cloud->meta());
    const Eigen::VectorXf q = textSide_->embed(text);
    quantities_.similarity.setScalars(
        cosineToQueryHalf(data_.cloud->embeddings().data(), data_.cloud->size(), q));
    state_.queryText = text;
    state_.similarityOfPick = false;
    queryVector_ = q;
    // In the cells colouring a new query re-scores the cells (its notice comes last).
    if (state_.color != "cells") state_.color = "similarity";
    const auto [at, v] = best(quantities_.similarity.scalars());
    const Eigen::Vector3f& p = data_.positions[at];
    notify(fmt::format("query {}: max similarity {:.4f} at point {} ({:.2f}, {:.2f}, {:.2f})", text,
                       v, at, p.x(), p.y(), p.z()));
    refreshColoring();
}

bool Studio::pickPixel(float x, float y) {
    for (const Viewport& vp : viewports()) {
        const float lx = x - float(vp.x);
        if (lx < 0 || lx >= float(vp.width) || y < 0 || y >= float(vp.height)) continue;
        const Eigen::Matrix4f vpm =
            state_.camera.projection(float(vp.width) / float(vp.height)) * state_.camera.view();
        const auto hit =
            proreff::pickPoint(data_.positions, vpm, vp.width, vp.height, lx, y, 6.f, &visible_);
        if (!hit) {
            notify(fmt::format("pick {:.0f} {:.0f}: no point there", x, y));
            return false;
        }
        pickPoint(*hit);
        return true;
    }
    notify(fmt::format("pick {:.0f} {:.0f}: no view there (the panels' column)", x, y));
    return false;
}

void Studio::pickPoint(size_t index) {
    if (!data_.hasCloud() || index >= data_.positions.size())
        throw UsageError(fmt::format("point {} out of range: the cloud has {} points", index,
                                     data_.positions.size()));
    const StoredFeatureCloud& cloud = *data_.cloud;
    PickedPoint p;
    p.index = index;
    p.position = data_.positions[index];
    p.viewpoint = cloud.meta().viewpoints[size_t(cloud.viewpoints()[index])];
    state_.pick = p;
    state_.similarityOfPick = true;  // the text query stays the cells colouring's
    Eigen::VectorXf q(cloud.dim());
    cloud.embedding(index, q.data());
    quantities_.similarity.setScalars(
        cosineToQueryHalf(cloud.embeddings().data(), cloud.size(), q));
    context_->makeCurrent();
    view_->setPickMarker(p.position);
    refreshOverlays();
    // The similarity now; with fields, their predictions when they are ready (then shown).
    state_.color = "similarity";
    for (PointQuantity& pq : quantities_.prediction) pq.clear();
    predictionStats_.clear();
    requestPrediction();
    std::string pixel = "off screen";
    if (const auto px = pointPixel(index)) pixel = fmt::format("{:.1f} {:.1f}", px->x(), px->y());
    const std::string place = pickPlace(*this);
    notify(fmt::format("picked point {} ({:.2f}, {:.2f}, {:.2f}) viewpoint {} at pixel {}{}", index,
                       p.position.x(), p.position.y(), p.position.z(), p.viewpoint, pixel,
                       place.empty() ? "" : " " + place));
}

void Studio::clearPick() {
    state_.pick.reset();
    context_->makeCurrent();
    view_->setPickMarker(std::nullopt);
    refreshOverlays();
}

void Studio::requestPrediction() {
    if (!state_.pick || fields_.empty() || prediction_) return;  // a running job restarts itself
    const StoredFeatureCloud& cloud = *data_.cloud;
    Eigen::VectorXf q(cloud.dim());
    cloud.embedding(state_.pick->index, q.data());
    std::vector<const FieldModel*> fields;
    for (const StudioField& f : fields_) fields.push_back(&f.loaded.field);
    // The cloud and the fields stay put while the job runs: whatever replaces them settles first.
    PredictionJob job;
    job.pick = state_.pick->index;
    job.radius = state_.radius;
    job.result = std::async(
        std::launch::async, [fields, q, at = state_.pick->position, positions = &data_.positions,
                             &cloud, radius = state_.radius] {
            std::vector<std::vector<float>> out;
            for (const FieldModel* f : fields)
                out.push_back(
                    predictionAgreement(*f, q, at, *positions, cloud.embeddings().data(), radius));
            return out;
        });
    prediction_ = std::move(job);
}

void Studio::finishPrediction(bool wait) {
    std::optional<PredictionJob> job = takeFinished(prediction_, wait);
    if (!job) return;
    std::vector<std::vector<float>> result = job->result.get();
    if (!state_.pick || state_.pick->index != job->pick || state_.radius != job->radius) {
        requestPrediction();  // the pick or the radius moved on meanwhile: the last one counts
        if (wait) finishPrediction(true);
        return;
    }
    auto& quantities = quantities_.prediction;
    if (quantities.size() != fields_.size()) {  // made once per fields: a user's range stays
        quantities.clear();
        for (const StudioField& f : fields_)
            quantities.emplace_back("prediction " + f.label, RangeFit::Percentile);
    }
    predictionStats_.assign(fields_.size(), {});
    for (size_t f = 0; f < fields_.size(); ++f) {
        PredictionStats& st = predictionStats_[f];
        double sum = 0;
        for (float v : result[f])
            if (std::isfinite(v)) ++st.points, sum += v;
        st.mean = st.points == 0 ? 0.0 : sum / double(st.points);
        quantities[f].setScalars(std::move(result[f]));
        notify(
            fmt::format("{}: mean predicted-vs-observed cosine {:.4f} over {} points within "
                        "{:.1f} m",
                        fields_[f].label, st.mean, st.points, state_.radius));
    }
    if (state_.color == "similarity") state_.color = "prediction";
    refreshColoring();
}

std::string Studio::busyWith() const {
    std::string out;
    auto add = [&out](const std::string& what) {
        if (!what.empty()) out += (out.empty() ? "" : ", ") + what;
    };
    if (prediction_) add("computing the fields' predictions");
    if (cellJob_) add("scoring the cells");
    if (loadJob_) add("loading scan " + loadJob_->scan);
    if (colorJob_) add(colorJob_->label);
    if (exportJob_) add("exporting " + exportJob_->file.string());
    add(mode().busyWith());
    return out;
}

void Studio::waitBackground() {
    finishPrediction(true);
    finishCells(true);
    finishColors(true);
    finishExport(true, false);
}

void Studio::computeColors(PointQuantity& q, std::string label,
                           std::function<std::vector<Eigen::Vector3f>()> work,
                           std::function<void(const std::string&)> failed) {
    if (colorJob_ && colorJob_->target == &q) return;
    finishColors(true);
    ColorJob job;
    job.target = &q;
    job.label = std::move(label);
    job.failed = std::move(failed);
    job.result = std::async(std::launch::async, std::move(work));
    colorJob_ = std::move(job);
}

void Studio::finishColors(bool wait) {
    std::optional<ColorJob> job = takeFinished(colorJob_, wait);
    if (!job) return;
    try {
        job->target->setColors(job->result.get());
    } catch (const std::exception& e) {
        if (!job->failed) throw;
        job->failed(e.what());
    }
}

void Studio::settle() {
    finishExport(true, true);
    finishLoad(true);
    waitBackground();
    mode().settle(*this);
}

}  // namespace proreff::app
