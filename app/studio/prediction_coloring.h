#pragma once
// The prediction colouring: each loaded field's prediction around the pick against what was
// observed there (core/field/prediction_heatmap.h), one view per field side by side, computed off
// the UI thread. It owns one quantity per field (made once per loaded fields, so a user's range
// stays) and the figures of the shown prediction.
#include <vector>

#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"

namespace proreff::app {

/// A field's prediction around the pick: the mean cosine over the points within the radius (its
/// quantity has its own colour range, so a view never saturates on another's).
struct PredictionStats {
    size_t points = 0;
    double mean = 0;
};

class PredictionColoring : public Coloring {
  public:
    const char* name() const override { return "prediction"; }
    std::string caption() const override { return "cosine of predicted"; }
    std::string caption2() const override { return "and observed embedding"; }
    std::string unavailable(const Studio& s) const override;
    int views(const Studio& s) const override;
    PointQuantity* quantity(Studio& s, int view) override;
    std::string title(const Studio& s, int view) const override;
    void onScene(Studio&) override { clear(); }
    void onFields(Studio&) override;
    /// "prediction_aligned" / "prediction_base" (a suffix when two share a name), per field
    /// with values.
    std::vector<CloudScalar> exportScalars(const Studio& s) const override;

    /// Starts the fields' predictions around the pick within the state's radius; while one
    /// runs, the one that ends starts the next for the pick and radius of then (slider drags
    /// coalesce). Nothing without a pick or a field. Shown (the similarity colouring switches
    /// to this one) when in.
    void request(Studio& s);
    /// Drops the shown values (a new pick).
    void clear();
    /// The shown prediction's figures per field (empty before the first prediction).
    const std::vector<PredictionStats>& stats() const { return stats_; }
    /// Field f's values around the pick (null before they are in).
    const PointQuantity* values(size_t f) const;
    /// The radius the shown values were computed within (0 before any).
    float shownRadius() const { return shownRadius_; }
    /// Predictions started so far (a slider drag's radii coalesce into few).
    int started() const { return started_; }

  private:
    std::vector<PointQuantity> quantities_;  ///< per loaded field
    std::vector<PredictionStats> stats_;
    float shownRadius_ = 0.f;
    int started_ = 0;
};

}  // namespace proreff::app
