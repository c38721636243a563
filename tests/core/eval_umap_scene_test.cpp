// The UMAP figure's data (core/eval/umap_scene.h): a query scene inside one viewpoint with one
// set per field, and the map of a whole cloud.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/eval/umap_scene.h"
#include "eval_test_util.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;

TEST(UmapScene, QuerySceneHasGroundTruthBaseAndAlignedOnOneMap) {
    constexpr int kDim = 8;
    TempDir dir;
    std::mt19937 rng(4);
    writeCloud(dir.path() / "c", kDim, 3,
               twoRegionScene(kDim, 90, 210, axis(kDim, 0), axis(kDim, 1), rng, 3));
    const StoredFeatureCloud cloud(dir.path() / "c");
    FieldModel base = constantField(axis(kDim, 2));
    FieldModel aligned = constantField(axis(kDim, 3));
    AlignModel align = constantAlign(kDim, Eigen::Vector3f::Zero());
    FieldPredictor predictor(&base, &aligned, &align, 1);
    UmapSceneOptions o;
    o.k = 3;
    o.cap = 50;
    o.threads = 1;
    const UmapScene s = umapQueryScene(cloud, predictor, o);
    ASSERT_EQ(s.sets.size(), 3u);
    EXPECT_EQ(s.sets[0].name, "ground truth");
    EXPECT_EQ(s.sets[1].name, "base");
    EXPECT_EQ(s.sets[2].name, "aligned");
    EXPECT_GE(s.viewpoint, 0);
    for (const UmapSet& set : s.sets) {
        EXPECT_EQ(set.points.rows(), Eigen::Index(set.cluster.size()));
        EXPECT_LE(set.points.rows(), 50);
        EXPECT_TRUE(set.points.allFinite());
        EXPECT_EQ(set.centroids.rows(), 3);
        // Each centroid is drawn at the mean of its cluster's points (on the map, among them).
        for (Eigen::Index j = 0; j < 3; ++j) {
            Eigen::RowVector2f sum(0, 0);
            int n = 0;
            for (size_t i = 0; i < set.cluster.size(); ++i)
                if (set.cluster[i] == j) sum += set.points.row(Eigen::Index(i)), ++n;
            if (n == 0) continue;
            EXPECT_LT((set.centroids.row(j) - sum / float(n)).norm(), 1e-4f) << set.name << j;
        }
    }
    // A constant field predicts one direction: no spread; the ground truth has some.
    EXPECT_NEAR(s.sets[1].meanAngleToCentroid, 0.0, 1e-3);
    EXPECT_GT(s.sets[0].meanAngleToCentroid, 0.01);
    const UmapScene again = umapQueryScene(cloud, predictor, o);
    EXPECT_EQ(again.sets[0].points, s.sets[0].points);  // seeded

    const UmapScene map = umapCloudScene(cloud, o);
    ASSERT_EQ(map.sets.size(), 1u);
    EXPECT_EQ(map.sets[0].points.rows(), 50);

    FieldModel wide = constantField(axis(kDim + 1, 0));
    FieldPredictor other(&wide, nullptr, nullptr, 1);
    EXPECT_THROW(umapQueryScene(cloud, other, o), DataError);
}
