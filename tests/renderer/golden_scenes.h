#pragma once
// The scenes of the golden images (160x128), drawn in whatever context is current.
#include <opencv2/core.hpp>

#include "renderer/point_renderer.h"
#include "renderer/scene_renderer.h"

namespace proreff::test {

// Rasterisers may round a few edge pixels differently; the figures stay tight otherwise.
constexpr int kChannel = 8;
constexpr double kMean = 0.6;
constexpr int kBad = 60;  // of 20480 pixels

/// The box scene's rig images from testCamera().
RigImages renderBoxScene();
/// A sphere of points coloured by height (viridis) seen by an orbit camera, on white.
cv::Mat renderPointCloud(PointPath path);
/// A 4 x 4 graph: edges in two colours, sphere and square markers, on white.
cv::Mat renderGraph();

}  // namespace proreff::test
