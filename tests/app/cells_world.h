#pragma once
// The cells colouring's test world (tests/app/studio_cells_test.cpp end to end,
// tests/studio/cells_inprocess_test.cpp in-process).
#include <filesystem>
#include <random>
#include <string>

#include "core/features/feature_store.h"
#include "core/field/field_io.h"
#include "core/search/proreff_planner.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace proreff::test {

/// One scan, two viewpoints (cameras 1.5 m above z = 0), a random-weight field and a cloud of
/// 3 m cells: cell (0, 0) holds the field's own predictions for "kettle" at r = 0.1 m, cell
/// (1, 0) those at r = 1.0 m, cells (0, 1) and (1, 1) random directions, and a few points at
/// (8, 8) too few to score.
struct CellsWorld {
    std::filesystem::path root, field;
    std::string scan = "cells0";
    size_t fine = 0, coarse = 0, unscored = 0;  ///< a point of each kind
};

inline CellsWorld makeCellsWorld(const std::filesystem::path& dir) {
    CellsWorld w;
    w.root = dir / "data";
    w.field = dir / "field.safetensors";
    const FieldModel field(768, 3);
    FieldFileInfo info;
    info.encoder = "synth-dino";
    saveField(w.field, field, nullptr, info);
    std::filesystem::create_directories(w.root);
    writeScanList(w.root / "scans.txt", {w.scan});
    std::vector<Viewpoint> vps(2);
    const Eigen::Vector3d at[2] = {{1.5, 1.5, 1.5}, {4.5, 4.5, 1.5}};
    for (int i = 0; i < 2; ++i) {
        vps[size_t(i)].id = "vp" + std::to_string(i);
        vps[size_t(i)].pose.block<3, 1>(0, 3) = at[i];
        vps[size_t(i)].visible = {true, true};
        vps[size_t(i)].unobstructed = {i == 1, i == 0};
    }
    writeConnectivity(connectivityPath(w.root, w.scan), vps);
    const auto encoder = createWorldEncoder("synth-dino");
    FeatureMeta meta;
    meta.encoder = "synth-dino";
    meta.dim = encoder->dim();
    meta.gridRows = encoder->gridRows();
    meta.gridCols = encoder->gridCols();
    meta.viewpoints = {"vp0", "vp1"};
    FeatureCloud cloud;
    cloud.dim = encoder->dim();
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.2f, 2.8f);
    std::normal_distribution<float> g(0.f, 1.f);
    auto place = [&](float x0, float y0) {
        return Eigen::Vector3f(x0 + u(rng), y0 + u(rng), 0.5f);
    };
    const Eigen::VectorXf q = encoder->encodeText("kettle");
    for (double r : {0.1, 1.0}) {
        Eigen::MatrixXf mu;
        Eigen::VectorXf var;
        field.predict(q.data(), fibonacciSphere(600, r), mu, var);
        (r < 0.5 ? w.fine : w.coarse) = cloud.size();
        for (Eigen::Index i = 0; i < mu.cols(); ++i)
            cloud.append(place(r < 0.5 ? 0.f : 3.f, 0.f), mu.col(i).data(), 0, 0);
    }
    auto randomUnit = [&] {
        Eigen::VectorXf v(cloud.dim);
        for (int k = 0; k < cloud.dim; ++k) v[k] = g(rng);
        return Eigen::VectorXf(v.normalized());
    };
    for (float x : {0.f, 3.f})
        for (int i = 0; i < 600; ++i) cloud.append(place(x, 3.f), randomUnit().data(), 1, 0);
    w.unscored = cloud.size();
    for (int i = 0; i < 4; ++i)
        cloud.append(Eigen::Vector3f(7.5f + 0.1f * float(i), 7.5f, 0.5f), randomUnit().data(), 1,
                     0);
    FeatureCloudWriter writer(featureDir(w.root, w.scan, "synth-dino"), meta);
    writer.append(cloud);
    writer.finish();
    return w;
}

}  // namespace proreff::test
