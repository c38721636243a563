#pragma once
// The explore mode's colourings of the cloud itself: rgb (the images' colours), pca (of the
// embeddings) and height. Each owns its quantity; rgb and pca compute theirs off the UI thread
// on first use. The query's, the fields' and the cells' colourings have files of their own
// (similarity_coloring.h, prediction_coloring.h, cells_coloring.h).
#include <string>
#include <vector>

#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"

namespace proreff::app {

class PcaColoring : public Coloring {
  public:
    const char* name() const override { return "pca"; }
    std::string unavailable(const Studio& s) const override;
    /// Starts the PCA colours on first use; null until they are in.
    PointQuantity* quantity(Studio& s, int view) override;
    void onScene(Studio&) override { pca_.clear(); }
    const PointQuantity& values() const { return pca_; }

  private:
    PointQuantity pca_{"pca"};
};

/// The images' colours; without colour images, a notice and the PCA colours.
class RgbColoring : public Coloring {
  public:
    explicit RgbColoring(PcaColoring& pca) : pca_(pca) {}
    const char* name() const override { return "rgb"; }
    std::string unavailable(const Studio& s) const override;
    PointQuantity* quantity(Studio& s, int view) override;
    void onScene(Studio&) override { rgb_.clear(); }
    /// The colours read so far (empty before).
    const std::vector<Eigen::Vector3f>& colors() const { return rgb_.colors(); }
    /// Colours read elsewhere for this cloud (the export's), kept unless it has its own.
    void adopt(std::vector<Eigen::Vector3f> colors);

  private:
    PcaColoring& pca_;
    PointQuantity rgb_{"rgb"};
    std::string failedFor_;  ///< the scan without colour images
};

class HeightColoring : public Coloring {
  public:
    const char* name() const override { return "height"; }
    std::string caption() const override { return "height z (m)"; }
    std::string caption2() const override { return "(world frame)"; }
    PointQuantity* quantity(Studio& s, int view) override;
    void onScene(Studio&) override { height_.clear(); }
    const PointQuantity& values() const { return height_; }

  private:
    PointQuantity height_{"height"};
};

/// q with its range fitted to the studio's shown points.
PointQuantity* fittedToShown(Studio& s, PointQuantity& q);

}  // namespace proreff::app
