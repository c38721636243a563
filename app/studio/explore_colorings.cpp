#include "app/studio/explore_colorings.h"

#include <fmt/core.h>

#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/features/pca.h"
#include "core/features/point_image_colors.h"

namespace proreff::app {

namespace {

/// q with its range fitted to the shown points.
PointQuantity* shown(Studio& s, PointQuantity& q) {
    q.prepare(s.visibility(), s.visibilityVersion());
    return &q;
}

std::string noCloud(const Studio& s) {
    return s.data().hasCloud() ? "" : "no feature cloud loaded";
}

/// The PCA colours of the embeddings, computed off the UI thread on first use.
PointQuantity* pcaQuantity(Studio& s) {
    PointQuantity& q = s.quantities().pca;
    if (!q.hasValues() && s.data().hasCloud()) {
        s.computeColors(q, "computing the PCA colours", [cloud = s.data().cloud.get()] {
            return pcaColorsHalf(
                fitPcaHalf(cloud->embeddings().data(), cloud->size(), cloud->dim()),
                cloud->embeddings().data(), cloud->size(), cloud->dim());
        });
    }
    return &q;
}

class PcaColoring : public Coloring {
  public:
    const char* name() const override { return "pca"; }
    std::string unavailable(const Studio& s) const override { return noCloud(s); }
    PointQuantity* quantity(Studio& s, int) override { return pcaQuantity(s); }
};

/// The images' colours; without colour images, a notice and the PCA colours.
class RgbColoring : public Coloring {
  public:
    const char* name() const override { return "rgb"; }
    std::string unavailable(const Studio& s) const override { return noCloud(s); }
    PointQuantity* quantity(Studio& s, int) override {
        PointQuantity& q = s.quantities().rgb;
        const std::string scan = (s.data().folder.root / s.data().scan).string();
        if (failedFor_ == scan) return pcaQuantity(s);
        if (!q.hasValues() && s.data().hasCloud()) {
            // The images are read off the UI thread; without them, a notice and the PCA colours.
            s.computeColors(
                q, "reading the points' colours from the images",
                [root = s.data().folder.root, name = s.data().scan, cloud = s.data().cloud.get()] {
                    return pointColorsFromImages(root, name, *cloud);
                },
                [this, &s, scan](const std::string& why) {
                    failedFor_ = scan;
                    s.notify(fmt::format("no RGB colours ({}); showing PCA", why));
                    if (s.state().color == name()) s.state().color = "pca";
                    pcaQuantity(s);
                });
        }
        return &q;
    }

  private:
    std::string failedFor_;  ///< the scan without colour images
};

class HeightColoring : public Coloring {
  public:
    const char* name() const override { return "height"; }
    std::string caption() const override { return "height z (m)"; }
    std::string caption2() const override { return "(world frame)"; }
    PointQuantity* quantity(Studio& s, int) override {
        PointQuantity& q = s.quantities().height;
        const auto& p = s.data().positions;
        if (q.scalars().size() != p.size()) {
            std::vector<float> z(p.size());
            for (size_t i = 0; i < z.size(); ++i) z[i] = p[i].z();
            q.setScalars(std::move(z));
        }
        return shown(s, q);
    }
};

class SimilarityColoring : public Coloring {
  public:
    const char* name() const override { return "similarity"; }
    std::string caption() const override { return "cosine similarity"; }
    std::string caption2() const override { return "(to the query)"; }
    std::string unavailable(const Studio& s) const override { return noCloud(s); }
    PointQuantity* quantity(Studio& s, int) override { return shown(s, s.quantities().similarity); }
    std::string title(const Studio& s, int) const override {
        const StudioState& st = s.state();
        if (st.similarityOfPick && st.pick)
            return fmt::format("similarity to point {}", st.pick->index);
        if (!st.queryText.empty()) return fmt::format("similarity to \"{}\"", st.queryText);
        return "";
    }
};

/// Each field's prediction around the pick, one view per field (side by side when two).
class PredictionColoring : public Coloring {
  public:
    const char* name() const override { return "prediction"; }
    std::string caption() const override { return "cosine of predicted"; }
    std::string caption2() const override { return "and observed embedding"; }
    std::string unavailable(const Studio& s) const override {
        return s.fields().empty() ? "colouring by prediction needs a field (--model)" : "";
    }
    int views(const Studio& s) const override { return std::max<int>(1, int(s.fields().size())); }
    PointQuantity* quantity(Studio& s, int view) override {
        auto& p = s.quantities().prediction;
        return size_t(view) < p.size() ? shown(s, p[size_t(view)]) : nullptr;
    }
    std::string title(const Studio& s, int view) const override {
        const size_t i = size_t(view);
        if (i >= s.fields().size()) return "";
        const std::string head = fmt::format("{}: predicted vs observed within {:.1f} m",
                                             s.fields()[i].label, s.state().radius);
        if (i >= s.predictionStats().size() || i >= s.quantities().prediction.size())
            return head + " (computing)";
        const PredictionStats& p = s.predictionStats()[i];
        const ValueRange r = s.quantities().prediction[i].range();
        return fmt::format("{}: mean cos {:.3f} over {} points; colours {:.2f} to {:.2f}", head,
                           p.mean, p.points, r.lo, r.hi);
    }
};

/// The Wasserstein D of each point's cell for the text query at the selected level.
class CellsColoring : public Coloring {
  public:
    const char* name() const override { return "cells"; }
    std::string unavailable(const Studio& s) const override {
        return s.fields().empty()
                   ? "colouring by cells needs a field (--model FIELD.safetensors) and a text query"
                   : "";
    }
    PointQuantity* quantity(Studio& s, int) override {
        s.refreshCellScores();
        auto& cells = s.quantities().cells;
        const size_t l = size_t(s.state().level);
        if (!s.cellScores() || l >= cells.size() || !cells[l].hasValues()) return nullptr;
        return shown(s, cells[l]);
    }
    std::string title(const Studio& s, int) const override {
        const size_t l = size_t(s.state().level);
        if (l >= s.levelRadii().size()) return "";
        const double r = s.levelRadii()[l];
        if (!s.cellScores())
            return fmt::format(
                "cells, r = {:.1f} m: {}", r,
                s.busyWith().find("cells") != std::string::npos ? "scoring..." : "no scores");
        return fmt::format("Wasserstein D of the cells for \"{}\", r = {:.1f} m",
                           s.state().queryText, r);
    }
    std::string caption() const override { return "Wasserstein D"; }
    std::string caption2() const override { return "(low = promising)"; }
    void drawControls(Studio& s) override { drawCellControls(s); }
    bool hasWindow(const Studio& s) const override { return s.cellScores() != nullptr; }
    void drawWindow(Studio& s, const Rect& slot) override { drawCellTable(s, slot); }
};

}  // namespace

std::vector<std::unique_ptr<Coloring>> makeExploreColorings() {
    std::vector<std::unique_ptr<Coloring>> out;
    out.push_back(std::make_unique<RgbColoring>());
    out.push_back(std::make_unique<PcaColoring>());
    out.push_back(std::make_unique<HeightColoring>());
    out.push_back(std::make_unique<SimilarityColoring>());
    out.push_back(std::make_unique<PredictionColoring>());
    out.push_back(std::make_unique<CellsColoring>());
    return out;
}

}  // namespace proreff::app
