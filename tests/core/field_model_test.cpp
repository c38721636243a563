#include <gtest/gtest.h>

#include <random>

#include "core/field/field_model.h"
#include "field_reference.h"

using namespace proreff;

namespace {

Eigen::VectorXf randomUnit(int n, std::mt19937& rng) {
    std::normal_distribution<float> g(0, 1);
    Eigen::VectorXf v(n);
    for (int i = 0; i < n; ++i) v(i) = g(rng);
    return v.normalized();
}

}  // namespace

TEST(FieldModel, ForwardMatchesDoubleReference) {
    const int E = 12;
    FieldModel f(E, 3);
    std::mt19937 rng(4);
    const Eigen::VectorXf q = randomUnit(E, rng);
    const Eigen::Vector3f v(0.3f, -1.2f, 0.5f);
    Eigen::VectorXf mu;
    const float var = f.forward(q.data(), v, mu);
    Eigen::VectorXd muRef;
    const double varRef = test::fieldForward(E, test::toDouble(f.parameters()), q.cast<double>(),
                                             v.cast<double>(), muRef);
    EXPECT_NEAR(var, varRef, 1e-5 * (1 + varRef));
    EXPECT_LT((mu.cast<double>() - muRef).norm(), 1e-5);
    EXPECT_NEAR(mu.norm(), 1.f, 1e-5f);
}

TEST(FieldModel, SkipFeedsTheInputIntoLayerSix) {
    const int E = 8;
    FieldModel f(E, 5);
    // Silence layers 0..4: h5 = 0, so the input reaches the head only through layer 5's x-part.
    for (int l = 0; l < 5; ++l) {
        f.tensor("layers." + std::to_string(l) + ".weight").setZero();
        f.tensor("layers." + std::to_string(l) + ".bias").setZero();
    }
    std::mt19937 rng(6);
    const Eigen::VectorXf q = randomUnit(E, rng);
    Eigen::VectorXf mu1, mu2, mu3;
    f.forward(q.data(), {1, 0, 0}, mu1);
    f.forward(q.data(), {-1, 0.5f, 0}, mu2);
    EXPECT_GT((mu1 - mu2).norm(), 1e-3f) << "v must reach the output through the skip";
    // Layer 5's weight on v.x (column E) matters; its weight on h5 (column E+3) does not.
    f.tensor("layers.5.weight").col(E + 3).array() += 1.f;
    f.forward(q.data(), {1, 0, 0}, mu3);
    EXPECT_LT((mu3 - mu1).norm(), 1e-7f);
    f.tensor("layers.5.weight").col(E).array() += 1.f;
    f.forward(q.data(), {1, 0, 0}, mu3);
    EXPECT_GT((mu3 - mu1).norm(), 1e-3f);
}

TEST(FieldModel, PredictMatchesPerOffsetForward) {
    const int E = 16;
    FieldModel f(E, 7);
    std::mt19937 rng(8);
    const Eigen::VectorXf q = randomUnit(E, rng);
    Eigen::Matrix3Xf offsets = Eigen::Matrix3Xf::Random(3, 600) * 2.f;  // > one 256 block
    Eigen::MatrixXf mu;
    Eigen::VectorXf var;
    f.predict(q.data(), offsets, mu, var);
    ASSERT_EQ(mu.rows(), E);
    ASSERT_EQ(mu.cols(), 600);
    for (int i = 0; i < 600; i += 37) {
        Eigen::VectorXf m;
        const float v = f.forward(q.data(), offsets.col(i), m);
        EXPECT_NEAR(var(i), v, 1e-5f * (1 + v));
        EXPECT_LT((mu.col(i) - m).norm(), 1e-5f) << i;
    }
    f.predict(q.data(), Eigen::Matrix3Xf(3, 0), mu, var);
    EXPECT_EQ(mu.cols(), 0);
}
