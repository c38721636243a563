#pragma once
// Screen marks that must not overlap: each mark is a box (a circle of `radius` with a label
// under it); marks are placed in priority order, each at its own position when that box is free,
// else moved up in steps of one box height until it is. GL-free (the human study's neighbour
// markers, app/studio/human_screens.cpp).
#include <Eigen/Core>
#include <vector>

namespace proreff {

/// Where to draw each mark (pixels, y down): `at[order[0]]` keeps its place, each next one moves
/// up (smaller y) by whole box heights (2 radius + labelHeight + gap) until its box meets no box
/// placed before it. `order` lists indices into `at` (every index once; empty: input order).
std::vector<Eigen::Vector2f> spreadMarks(const std::vector<Eigen::Vector2f>& at, float radius,
                                         float labelHeight, const std::vector<int>& order = {},
                                         float gap = 2.f);

}  // namespace proreff
