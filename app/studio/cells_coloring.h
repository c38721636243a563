#pragma once
// The cells colouring: the ProReFF Wasserstein score D of every cell of the loaded cloud for the
// text query, per context level (core/search/cell_score_map.h), scored off the UI thread. The map
// of the cloud and its cell summaries are built once per cloud; a new query or field re-scores
// the cells; a new level only re-colours. It owns the map, the scores, one quantity per level,
// and the chosen field.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"
#include "core/search/agent_params.h"
#include "core/search/cell_score_map.h"

namespace proreff::app {

class SimilarityColoring;

/// The ProReFF parameters the cells colourings score and draw with (the agent's defaults; their
/// radii are the context levels).
const AgentParams& cellParams();
/// Shows context level `level` (0-based into cellParams().radii) in the shown colouring; the
/// notice gives its radius and, once the explore cells are scored, their D range. UsageError
/// naming the valid range.
void setCellLevel(Studio& s, int level);

class CellsColoring : public Coloring {
  public:
    /// Scores for the text query `similarity` holds the embedding of.
    explicit CellsColoring(const SimilarityColoring& similarity);
    ~CellsColoring() override;
    const char* name() const override { return "cells"; }
    std::string unavailable(const Studio& s) const override;
    /// Starts the scoring when the query or the field changed; null until scored.
    PointQuantity* quantity(Studio& s, int view) override;
    std::string title(const Studio& s, int view) const override;
    std::string caption() const override { return "Wasserstein D"; }
    std::string caption2() const override { return "(low = promising)"; }
    void drawControls(Studio& s) override;
    bool hasWindow(const Studio&) const override { return scores_.has_value(); }
    void drawWindow(Studio& s, const Rect& slot) override;
    void onScene(Studio&) override;
    void onFields(Studio&) override;
    /// One "cell_d_r..." scalar per level once scored.
    std::vector<CloudScalar> exportScalars(const Studio&) const override;

    /// The field it scores with (index into Studio::fields(): the chosen one, else the aligned
    /// one, else the last); -1 when none is loaded.
    int field(const Studio& s) const;
    /// Chooses the field (-1: the default of field()). UsageError when out of range.
    void setField(Studio& s, int index);
    /// Flies the camera to the cell of `rank` (1 = the lowest D at the current level, as the
    /// table numbers them). UsageError without scores or for a rank out of range.
    void flyTo(Studio& s, int rank);
    /// The whole-cloud scores of the current query and field; null when there are none (no
    /// field, no text query, or not scored yet).
    const CellLevelScores* scores() const { return scores_ ? &*scores_ : nullptr; }

  private:
    /// Starts scoring when the query or field changed (a notice says why there are none, or how
    /// long they took when they are in).
    void refresh(Studio& s);

    const SimilarityColoring& similarity_;
    int fieldChoice_ = -1;
    std::unique_ptr<CellScoreMap> map_;  ///< of the loaded cloud; built on first use
    std::optional<CellLevelScores> scores_;
    std::string key_;                        ///< the inputs scores_ (or its absence notice) is for
    std::vector<PointQuantity> quantities_;  ///< per level (reversed: the lowest D bright)
};

}  // namespace proreff::app
