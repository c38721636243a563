#include "app/studio/explore_colorings.h"

#include <fmt/core.h>

#include "app/studio/studio.h"
#include "core/features/pca.h"
#include "core/features/point_image_colors.h"

namespace proreff::app {

namespace {

std::string noCloud(const Studio& s) {
    return s.data().hasCloud() ? "" : "no feature cloud loaded";
}

}  // namespace

PointQuantity* fittedToShown(Studio& s, PointQuantity& q) {
    q.prepare(s.visibility(), s.visibilityVersion());
    return &q;
}

std::string PcaColoring::unavailable(const Studio& s) const {
    return noCloud(s);
}

PointQuantity* PcaColoring::quantity(Studio& s, int) {
    if (!pca_.hasValues() && s.data().hasCloud() && !jobs_.running("pca")) {
        // The cloud stays put while the job runs: whatever replaces it settles first.
        jobs_.start(
            "pca", "computing the PCA colours",
            [cloud = s.data().cloud.get()] {
                return pcaColorsHalf(
                    fitPcaHalf(cloud->embeddings().data(), cloud->size(), cloud->dim()),
                    cloud->embeddings().data(), cloud->size(), cloud->dim());
            },
            [this](std::vector<Eigen::Vector3f> c) { pca_.setColors(std::move(c)); });
    }
    return &pca_;
}

std::string RgbColoring::unavailable(const Studio& s) const {
    return noCloud(s);
}

PointQuantity* RgbColoring::quantity(Studio& s, int view) {
    const std::string scan = (s.data().folder.root / s.data().scan).string();
    if (failedFor_ == scan) return pca_.quantity(s, view);
    if (!rgb_.hasValues() && s.data().hasCloud() && !jobs_.running("rgb")) {
        jobs_.start(
            "rgb", "reading the points' colours from the images",
            [root = s.data().folder.root, name = s.data().scan, cloud = s.data().cloud.get()] {
                return pointColorsFromImages(root, name, *cloud);
            },
            [this](std::vector<Eigen::Vector3f> c) { adopt(std::move(c)); },
            [this, &s, scan](const std::string& why) {
                failedFor_ = scan;
                s.notify(fmt::format("no RGB colours ({}); showing PCA", why));
                if (s.state().color == name()) s.state().color = "pca";
                pca_.quantity(s, 0);
            });
    }
    return &rgb_;
}

void RgbColoring::adopt(std::vector<Eigen::Vector3f> colors) {
    if (!rgb_.hasValues()) rgb_.setColors(std::move(colors));
}

PointQuantity* HeightColoring::quantity(Studio& s, int) {
    const auto& p = s.data().positions;
    if (height_.scalars().size() != p.size()) {
        std::vector<float> z(p.size());
        for (size_t i = 0; i < z.size(); ++i) z[i] = p[i].z();
        height_.setScalars(std::move(z));
    }
    return fittedToShown(s, height_);
}

}  // namespace proreff::app
