#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/field/align_model.h"
#include "core/field/rodrigues.h"

using namespace proreff;

TEST(Rodrigues, ZeroIsIdentity) {
    EXPECT_TRUE(rodriguesMatrix(Eigen::Vector3f::Zero()).isApprox(Eigen::Matrix3f::Identity()));
}

TEST(Rodrigues, QuarterTurnAboutZMapsXToY) {
    const Eigen::Vector3f y = rodriguesMatrix({0, 0, float(M_PI / 2)}) * Eigen::Vector3f::UnitX();
    EXPECT_NEAR(y.x(), 0, 1e-6);
    EXPECT_NEAR(y.y(), 1, 1e-6);
    EXPECT_NEAR(y.z(), 0, 1e-6);
}

TEST(Rodrigues, MatchesAngleAxisAtAllScales) {
    std::mt19937 rng(1);
    std::normal_distribution<double> g(0, 1);
    for (double scale : {1e-4, 0.05, 0.3, 2.0, 3.1}) {
        Eigen::Vector3d r(g(rng), g(rng), g(rng));
        r = r.normalized() * scale;
        const Eigen::Vector3d v(g(rng), g(rng), g(rng));
        Eigen::Vector3d out;
        rodriguesRotate(r.data(), v.data(), out.data());
        const Eigen::Vector3d want = Eigen::AngleAxisd(scale, r.normalized()) * v;
        EXPECT_LT((out - want).norm(), 1e-12) << scale;
    }
}

TEST(Rodrigues, GradientMatchesFiniteDifferences) {
    std::mt19937 rng(2);
    std::normal_distribution<double> g(0, 1);
    for (double scale : {0.0, 1e-3, 0.09, 0.11, 0.7, 2.5}) {
        Eigen::Vector3d r(g(rng), g(rng), g(rng));
        r = r.normalized() * scale;
        const Eigen::Vector3d v(g(rng), g(rng), g(rng)), up(g(rng), g(rng), g(rng));
        Eigen::Vector3d grad;
        rodriguesRotateBackward(r.data(), v.data(), up.data(), grad.data());
        const double h = 1e-6;
        for (int i = 0; i < 3; ++i) {
            Eigen::Vector3d rp = r, rm = r, op, om;
            rp(i) += h;
            rm(i) -= h;
            rodriguesRotate(rp.data(), v.data(), op.data());
            rodriguesRotate(rm.data(), v.data(), om.data());
            const double fd = up.dot(op - om) / (2 * h);
            EXPECT_NEAR(grad(i), fd, 1e-6 * (1 + std::abs(fd))) << "scale " << scale << " i " << i;
        }
        // The float version agrees with the double one.
        const Eigen::Vector3f rf = r.cast<float>(), vf = v.cast<float>(), uf = up.cast<float>();
        Eigen::Vector3f gf;
        rodriguesRotateBackward(rf.data(), vf.data(), uf.data(), gf.data());
        EXPECT_LT((gf.cast<double>() - grad).norm(), 1e-4 * (1 + grad.norm())) << scale;
    }
}
