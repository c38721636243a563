#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/features/feature_cloud.h"

namespace proreff {
namespace {

PatchGrid makeGrid(int rows, int cols, int dim) {
    PatchGrid g;
    g.rows = rows;
    g.cols = cols;
    g.dim = dim;
    g.data.resize(size_t(rows) * cols * dim);
    for (size_t i = 0; i < g.data.size(); ++i) g.data[i] = float(i % 97) / 97.f - 0.5f;
    return g;
}

TEST(FeatureCloud, AddImageStoresHalfEmbeddingsWithTheirOrigin) {
    FeatureCloud cloud;
    const PatchGrid g = makeGrid(3, 4, 16);
    const std::vector<PatchPoint> pts = {{0, 0, {1, 2, 3}}, {2, 3, {4, 5, 6}}};
    addImage(cloud, g, pts, 7, 11);
    addImage(cloud, g, {{1, 2, {0, 0, 1}}}, 8, 0);
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud.dim, 16);
    EXPECT_EQ(cloud.embeddings.size(), 3u * 16);
    EXPECT_EQ(cloud.viewpoint, (std::vector<int32_t>{7, 7, 8}));
    EXPECT_EQ(cloud.camera, (std::vector<uint8_t>{11, 11, 0}));
    EXPECT_EQ(cloud.positions[1], Eigen::Vector3f(4, 5, 6));
    const Eigen::VectorXf e = cloud.embedding(1);
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(e[k], g.patch(2, 3)[k], 1e-3f);
    EXPECT_NO_THROW(cloud.checkConsistent("cloud.npy"));
}

TEST(FeatureCloud, MismatchesThrow) {
    FeatureCloud cloud;
    addImage(cloud, makeGrid(2, 2, 8), {{0, 0, {0, 0, 0}}}, 0, 0);
    EXPECT_THROW(addImage(cloud, makeGrid(2, 2, 16), {{0, 0, {0, 0, 0}}}, 0, 0), DataError);
    EXPECT_THROW(addImage(cloud, makeGrid(2, 2, 8), {{2, 0, {0, 0, 0}}}, 0, 0), DataError);
    EXPECT_THROW(addImage(cloud, makeGrid(2, 2, 8), {{0, 0, {0, 0, 0}}}, 0, 300), DataError);
    EXPECT_EQ(cloud.size(), 1u);  // nothing half-appended
    cloud.viewpoint.push_back(3);
    try {
        cloud.checkConsistent("vp_cloud.npy");
        FAIL() << "no throw";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), "vp_cloud.npy");
    }
}

}  // namespace
}  // namespace proreff
