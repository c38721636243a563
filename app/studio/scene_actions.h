#pragma once
// The scene's actions every mode shares (the UI and scripts call these): floors, layers, the
// ceiling cut, the camera and the point size. Each changes the studio's state (StudioState); the
// studio makes the mask, the mesh and the overlays follow (app/studio/studio_sync.cpp). Each
// throws UsageError on a bad argument and then changes nothing.
#include <Eigen/Core>
#include <optional>
#include <string>

namespace proreff::app {

class Studio;

/// Shows floor `floor` of the scan (-1: all floors). UsageError naming the valid range.
void setFloor(Studio& s, int floor);
/// Turns a layer ("mesh", "points", "graph", "cells", "objects", "labels") on or off.
/// UsageError listing the layers.
void setLayer(Studio& s, const std::string& name, bool on);
/// Hides points higher than `height` (> 0 m) above their floor (on) or shows them all (off).
void setCeilingCut(Studio& s, bool on, float height);
/// Camera angles (radians; pitch clamped to +-1.55) and distance (> 0 m) around its target.
void setCamera(Studio& s, float yaw, float pitch, float distance);
/// Flies the camera to a viewpoint of the scan. UsageError naming the scan without it.
void flyTo(Studio& s, const std::string& viewpoint);
/// Fits the camera to the shown points (or the building's mesh); nothing without either.
void frameAll(Studio& s);
/// Pixel size of the points, clamped to 1 .. 32.
void setPointSize(Studio& s, float pixels);
/// Where point i lands in the window (pixels, y down) in the first viewport; nullopt when it
/// is off screen or not a point of the cloud.
std::optional<Eigen::Vector2f> pointPixel(const Studio& s, size_t index);

}  // namespace proreff::app
