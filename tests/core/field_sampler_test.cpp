// The triplet sampler: N^2 triplets per viewpoint from that viewpoint's own points, offsets
// p_j - p_i before augmentation, one proper rotation per viewpoint, Gaussian jitter, seeding.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "core/errors.h"
#include "core/features/feature_store.h"
#include "core/field/triplet_sampler.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

constexpr int kDim = 8;

class SamplerTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("proreff_sampler_" + std::to_string(std::random_device{}()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
        // viewpoint 0: 12 points, 1: 3 points, 2: none, 3: 7 points (interleaved on disk)
        FeatureMeta meta{"test-enc", kDim, 1, 1, {"v0", "v1", "v2", "v3"}, 0};
        FeatureCloudWriter w(dir_ / "cloud", meta);
        FeatureCloud chunk;
        chunk.dim = kDim;
        std::mt19937 rng(9);
        std::normal_distribution<float> g(0.f, 1.f);
        const int counts[4] = {12, 3, 0, 7};
        for (int round = 0; round < 12; ++round) {
            for (int v = 0; v < 4; ++v) {
                if (round >= counts[v]) continue;
                Eigen::VectorXf e(kDim);
                for (int d = 0; d < kDim; ++d) e(d) = g(rng);
                e.normalize();
                const Eigen::Vector3f p(g(rng) + 3.f * v, g(rng), g(rng));
                chunk.append(p, e.data(), v, uint8_t(round % 18));
            }
        }
        w.append(chunk);
        w.finish();
        cloud_ = std::make_shared<StoredFeatureCloud>(dir_ / "cloud");
    }
    void TearDown() override { fs::remove_all(dir_); }

    TripletSampler sampler(int points, bool rotate, float jitter, uint64_t seed = 3) const {
        TripletSamplerOptions o;
        o.points = points;
        o.rotate = rotate;
        o.jitter = jitter;
        o.seed = seed;
        return TripletSampler({cloud_}, o);
    }

    Eigen::Vector3f position(size_t p) const {
        const auto pos = cloud_->positions();
        return {pos[3 * p], pos[3 * p + 1], pos[3 * p + 2]};
    }

    fs::path dir_;
    std::shared_ptr<StoredFeatureCloud> cloud_;
};

}  // namespace

TEST_F(SamplerTest, NSquaredTripletsFromTheViewpointsOwnPoints) {
    const TripletSampler s = sampler(5, false, 0.f);
    ASSERT_EQ(s.viewpoints().size(), 3u);  // the empty viewpoint is left out
    EXPECT_EQ(s.viewpoints()[2].viewpoint, 3);
    EXPECT_EQ(s.pointCount(0), 12u);
    EXPECT_EQ(s.tripletCount(0), 25u);
    EXPECT_EQ(s.tripletCount(1), 9u);  // fewer points than N: all of them
    EXPECT_EQ(s.tripletCount(2), 25u);
    TripletBatch batch;
    for (size_t k = 0; k < 3; ++k) {
        const int before = batch.numTriplets();
        const SampledViewpoint d = s.addViewpoint(batch, k, 0);
        EXPECT_EQ(size_t(batch.numTriplets() - before), s.tripletCount(k));
        const std::set<size_t> distinct(d.points.begin(), d.points.end());
        EXPECT_EQ(distinct.size(), d.points.size());
        for (size_t p : d.points) EXPECT_EQ(cloud_->viewpoints()[p], s.viewpoints()[k].viewpoint);
    }
    EXPECT_EQ(batch.numTriplets(), 25 + 9 + 25);
    EXPECT_NO_THROW(batch.validate());
    EXPECT_THROW(s.addViewpoint(batch, 3, 0), UsageError);
}

TEST_F(SamplerTest, OffsetsArePjMinusPiBeforeAugmentation) {
    for (const bool viaFlag : {true, false}) {
        const TripletSampler s = viaFlag ? sampler(6, true, 0.5f) : sampler(6, false, 0.f);
        TripletBatch batch;
        const SampledViewpoint d = s.addViewpoint(batch, 0, 2, /*augment=*/!viaFlag);
        const int n = int(d.points.size());
        ASSERT_EQ(n, 6);
        std::vector<float> e(kDim);
        for (int i = 0; i < n; ++i) {
            cloud_->embedding(d.points[size_t(i)], e.data());
            for (int c = 0; c < kDim; ++c) EXPECT_EQ(batch.points(c, i), e[size_t(c)]);
            for (int j = 0; j < n; ++j) {
                const int t = i * n + j;
                EXPECT_EQ(batch.qIndex[size_t(t)], i);
                EXPECT_EQ(batch.tIndex[size_t(t)], j);
                const Eigen::Vector3f want =
                    position(d.points[size_t(j)]) - position(d.points[size_t(i)]);
                EXPECT_EQ(batch.offsets.col(t), want) << i << "," << j;
            }
        }
    }
}

TEST_F(SamplerTest, OneProperRotationPerViewpoint) {
    const TripletSampler s = sampler(7, true, 0.f);
    TripletBatch plain, rotated;
    std::vector<Eigen::Matrix3f> rotations;
    for (size_t k = 0; k < 3; ++k) {
        s.addViewpoint(plain, k, 1, false);
        rotations.push_back(s.addViewpoint(rotated, k, 1).rotation);
    }
    int first = 0;
    for (size_t k = 0; k < 3; ++k) {
        const int t = int(s.tripletCount(k));
        const Eigen::Matrix3Xf a = plain.offsets.middleCols(first, t);
        const Eigen::Matrix3Xf b = rotated.offsets.middleCols(first, t);
        EXPECT_LT((b - rotations[k] * a).cwiseAbs().maxCoeff(), 1e-4);
        const Eigen::Matrix3f& r = rotations[k];
        if (s.pointCount(k) >= 4) {
            // The one linear map taking every plain offset to its rotated one (least squares).
            const Eigen::Matrix3f fit = (b * a.transpose()) * (a * a.transpose()).inverse();
            EXPECT_LT((fit - r).norm(), 1e-3);
        }
        EXPECT_LT((r.transpose() * r - Eigen::Matrix3f::Identity()).norm(), 1e-4);
        EXPECT_NEAR(r.determinant(), 1.f, 1e-4);
        EXPECT_GT((r - Eigen::Matrix3f::Identity()).norm(), 1e-2);
        first += t;
    }
    EXPECT_GT((rotations[0] - rotations[1]).norm(), 1e-2);
    TripletBatch other;
    EXPECT_GT((s.addViewpoint(other, 0, 2).rotation - rotations[0]).norm(), 1e-2);  // per epoch
}

TEST_F(SamplerTest, RotationsAreUniformOverSO3) {
    std::mt19937_64 rng(1);
    Eigen::Matrix3d mean = Eigen::Matrix3d::Zero();
    double traceSq = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        const Eigen::Matrix3d r = uniformRotation(rng).cast<double>();
        mean += r / n;
        traceSq += r.trace() * r.trace() / n;
    }
    EXPECT_LT(mean.cwiseAbs().maxCoeff(), 0.05);  // Haar measure: E[R] = 0
    EXPECT_NEAR(traceSq, 1.0, 0.1);               // and E[tr(R)^2] = 1
}

TEST_F(SamplerTest, JitterIsGaussianOfTheGivenSigma) {
    const TripletSampler s = sampler(12, false, 0.02f);
    TripletBatch plain, noisy;
    s.addViewpoint(plain, 0, 0, false);
    s.addViewpoint(noisy, 0, 0);
    const Eigen::Matrix3Xf d = noisy.offsets - plain.offsets;
    const double mean = d.mean();
    const double sd = std::sqrt((d.array() - mean).square().mean());
    EXPECT_NEAR(mean, 0.0, 0.004);
    EXPECT_NEAR(sd, 0.02, 0.002);
}

TEST_F(SamplerTest, SeededAndReproducible) {
    const TripletSampler a = sampler(5, true, 0.02f, 3), b = sampler(5, true, 0.02f, 3);
    const TripletSampler c = sampler(5, true, 0.02f, 4);
    TripletBatch x, y, z, w;
    const auto dx = a.addViewpoint(x, 0, 4);
    const auto dy = b.addViewpoint(y, 0, 4);
    EXPECT_EQ(dx.points, dy.points);
    EXPECT_EQ(x.offsets, y.offsets);
    EXPECT_EQ(x.points, y.points);
    EXPECT_NE(c.addViewpoint(z, 0, 4).points, dx.points);
    EXPECT_NE(a.addViewpoint(w, 0, 5).points, dx.points);

    const std::vector<size_t> all{0, 1, 2};
    const auto o1 = a.epochOrder(all, 1);
    EXPECT_EQ(o1, b.epochOrder(all, 1));
    EXPECT_TRUE(std::is_permutation(o1.begin(), o1.end(), all.begin()));
    bool differs = false;
    for (int e = 2; e < 12; ++e) differs |= a.epochOrder(all, e) != o1;
    EXPECT_TRUE(differs);
    EXPECT_EQ(a.subset(0, 1), all);
    const auto two = a.subset(2, 1);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_LT(two[0], two[1]);
    EXPECT_EQ(two, b.subset(2, 1));
}

TEST_F(SamplerTest, BadOptionsAreRejected) {
    EXPECT_THROW(sampler(0, false, 0.f), UsageError);
    EXPECT_THROW(sampler(5, false, -1.f), UsageError);
}
