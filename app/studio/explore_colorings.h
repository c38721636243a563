#pragma once
// The explore mode's colourings: rgb (the images' colours), pca (of the embeddings), height,
// similarity (to the text query or the pick), prediction (each field's, side by side) and cells
// (the ProReFF score D of every cell of the cloud for the text query, per level).
#include <memory>
#include <vector>

#include "app/studio/coloring.h"

namespace proreff::app {

std::vector<std::unique_ptr<Coloring>> makeExploreColorings();

}  // namespace proreff::app
