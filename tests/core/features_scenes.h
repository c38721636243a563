#pragma once
// Hand-made instance images for the encoder and calibration tests.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/features/encoder.h"
#include "core/features/synth_encoder.h"

namespace proreff::test {

// A 370 x 370 kitchen view (10-pixel cells on a 37 x 37 grid):
//   id 1 kitchen wall (background)     id 2 big kettle  x,y in [20, 125): 100 full cells,
//   id 3 pot (look-alike)  [150,260)x[20,120)   21 half / quarter cells on its edges
//   id 4 kitchen counter   y in [250, 300)      id 5 small kettle in the corner of a cell (36%)
//   id 6 bathroom wall     y >= 300, x < 183    id 7 living-room floor y >= 300, x >= 183
struct KitchenScene {
    cv::Mat instance;
    std::vector<InstanceInfo> infos;
};

inline KitchenScene kitchenScene(uint32_t variant) {
    KitchenScene s;
    s.instance = cv::Mat(370, 370, CV_16UC1, cv::Scalar(1));
    s.instance(cv::Rect(20, 20, 105, 105)).setTo(2);
    s.instance(cv::Rect(150, 20, 110, 100)).setTo(3);
    s.instance(cv::Rect(0, 250, 370, 50)).setTo(4);
    s.instance(cv::Rect(204, 204, 6, 6)).setTo(5);
    s.instance(cv::Rect(0, 300, 183, 70)).setTo(6);
    s.instance(cv::Rect(183, 300, 187, 70)).setTo(7);
    const uint32_t v = variant * 100;
    s.infos = {{"", "", 0},          {"wall", "k", v + 1},    {"kettle", "k", v + 2},
               {"pot", "k", v + 3},  {"counter", "k", v + 4}, {"kettle", "k", v + 5},
               {"wall", "b", v + 6}, {"floor", "l", v + 7}};
    return s;
}

/// The encoder input of a scene under one view seed.
inline EncoderInput inputOf(const KitchenScene& s, uint64_t viewSeed) {
    EncoderInput in;
    in.instance = s.instance;
    in.instances = &s.infos;
    in.viewSeed = viewSeed;
    return in;
}

inline CategoryRooms kitchenPrior() {
    return {{"kettle", {{"k", 1.0f}}}, {"pot", {{"k", 0.9f}, {"l", 0.1f}}}};
}

}  // namespace proreff::test
