#pragma once
// The similarity colouring: the cosine of every point's embedding to the text query (through the
// cloud's text side, core/data/text_side.h) or to the picked point's embedding, computed off the
// UI thread. It owns the quantity, the text side and the query's embedding.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"
#include "core/data/text_side.h"

namespace proreff::app {

class SimilarityColoring : public Coloring {
  public:
    SimilarityColoring();
    ~SimilarityColoring() override;
    const char* name() const override { return "similarity"; }
    std::string caption() const override { return "cosine similarity"; }
    std::string caption2() const override { return "(to the query)"; }
    std::string unavailable(const Studio& s) const override;
    PointQuantity* quantity(Studio& s, int view) override;
    std::string title(const Studio& s, int view) const override;
    void onScene(Studio&) override;
    /// "similarity" once computed.
    std::vector<CloudScalar> exportScalars(const Studio&) const override;

    /// The embedding of `text` through the loaded cloud's text side (read on the first query);
    /// starts its similarity (a notice names the most similar point when it is in). Throws
    /// UsageError for a word the text side lacks, DataError for a bad text table; nothing
    /// changes then.
    const Eigen::VectorXf& query(Studio& s, const std::string& text);
    /// Starts the similarity to point `index`'s embedding (index checked by the caller).
    void toPoint(Studio& s, size_t index);
    /// The last text query's embedding (empty before one).
    const Eigen::VectorXf& queryVector() const { return queryVector_; }
    const PointQuantity& values() const { return similarity_; }

  private:
    /// Computes the cosine of every point to q off the UI thread; `done(best point, value)`
    /// runs when it is in.
    void compute(Studio& s, Eigen::VectorXf q, std::function<void(size_t, float)> done);

    /// Manual range [0, 0.7] (cosine).
    PointQuantity similarity_{"similarity", RangeFit::Manual, {0.f, 0.7f}};
    std::unique_ptr<TextSide> textSide_;  ///< the loaded cloud's, made on the first query
    Eigen::VectorXf queryVector_;
};

}  // namespace proreff::app
