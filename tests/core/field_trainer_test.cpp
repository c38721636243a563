#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/field/bf16_gemm.h"
#include "core/field/field_kernel.h"
#include "core/field/field_trainer.h"
#include "core/field/rodrigues.h"
#include "field_reference.h"

using namespace proreff;

namespace {

/// An alignment network whose output is large enough to rotate v noticeably (~0.1-1 rad).
AlignModel rotatingAlign(int E, uint32_t seed) {
    AlignModel g(E, seed);
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<float> u(-0.1f, 0.1f);
    auto w = g.tensor("layers.2.weight");
    for (int i = 0; i < w.size(); ++i) w.data()[i] = u(rng);
    g.tensor("layers.2.bias") << 0.2f, -0.1f, 0.3f;
    return g;
}

}  // namespace

/// Trains both on the same 20 fresh batches (E = 768, 3 viewpoints of 16 points each).
static void trainBoth(FieldTrainer& a, FieldTrainer& b, uint32_t seed) {
    std::mt19937 draws(seed);
    for (int s = 0; s < 20; ++s) {
        const TripletBatch next = randomTripletBatch(768, 3, 16, draws);
        a.step(next);
        b.step(next);
    }
}

TEST(TripletBatch, AllPairsOfAViewpoint) {
    Eigen::MatrixXf f = Eigen::MatrixXf::Random(4, 3);
    Eigen::Matrix3Xf p(3, 3);
    p << 0, 1, 2, 0, 0, 0, 0, 0, 5;
    TripletBatch b;
    b.addViewpoint(f, p);
    b.addViewpoint(f, p);
    ASSERT_EQ(b.numTriplets(), 18);
    EXPECT_EQ(b.numPoints(), 6);
    EXPECT_EQ(b.qIndex[5], 1);
    EXPECT_EQ(b.tIndex[5], 2);
    EXPECT_TRUE(b.offsets.col(5).isApprox(Eigen::Vector3f(1, 0, 5)));
    EXPECT_EQ(b.qIndex[9], 3);
    b.validate();
    b.tIndex[4] = 6;
    EXPECT_THROW(b.validate(), UsageError);
    EXPECT_THROW(b.addViewpoint(f, Eigen::Matrix3Xf(3, 2)), UsageError);
}

TEST(TripletBatch, PermutedQueriesKeepTargetsAndOffsets) {
    std::mt19937 rng(5);
    const TripletBatch before = randomTripletBatch(8, 2, 9, rng);
    TripletBatch after = before;
    std::mt19937_64 perm(7);
    after.permuteQueries(perm);
    EXPECT_EQ(after.tIndex, before.tIndex);
    EXPECT_TRUE(after.offsets.isApprox(before.offsets));
    EXPECT_TRUE(after.points.isApprox(before.points));
    // One permutation of the points: the same old query always becomes the same new one, and
    // every point is some triplet's query once more.
    std::vector<int> image(size_t(before.numPoints()), -1);
    for (int t = 0; t < before.numTriplets(); ++t) {
        int& m = image[size_t(before.qIndex[size_t(t)])];
        if (m < 0) m = after.qIndex[size_t(t)];
        EXPECT_EQ(m, after.qIndex[size_t(t)]) << t;
    }
    std::vector<int> sorted = image;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < before.numPoints(); ++i) EXPECT_EQ(sorted[size_t(i)], i);
    EXPECT_NE(after.qIndex, before.qIndex);
    TripletBatch again = before;
    std::mt19937_64 same(7);
    again.permuteQueries(same);
    EXPECT_EQ(again.qIndex, after.qIndex);
}

TEST(FieldTrainer, BatchedForwardMatchesNaivePerTriplet) {
    const int E = 16;
    FieldModel f(E, 11);
    AlignModel g = rotatingAlign(E, 12);
    std::mt19937 rng(13);
    TripletBatch b = randomTripletBatch(E, 3, 9, rng);  // 243 triplets
    TrainerOptions o;
    o.chunk = 50;  // several chunks per thread, a ragged last one
    FieldTrainer trainer(f, &g, o);
    TripletOutputs out;
    const float mean = trainer.evaluate(b, &out);
    double sum = 0;
    for (int t = 0; t < b.numTriplets(); ++t) {
        const float* q = b.points.col(b.qIndex[t]).data();
        const float* tq = b.points.col(b.tIndex[t]).data();
        const Eigen::Vector3f v = b.offsets.col(t);
        const Eigen::Vector3f r = g.forward(q, v, tq);
        EXPECT_LT((out.rotation.col(t) - r).norm(), 1e-5f);
        const Eigen::Vector3f vr = rodriguesMatrix(r) * v;
        Eigen::VectorXf mu;
        const float var = f.forward(q, vr, mu);
        EXPECT_NEAR(out.var(t), var, 1e-5f * (1 + var)) << t;
        EXPECT_LT((out.mu.col(t) - mu).norm(), 1e-4f) << t;
        const float c = b.points.col(b.tIndex[t]).normalized().dot(mu);
        const float loss = (1 - c) * (1 - c) / (2 * var) + 0.5f * std::log(var);
        EXPECT_NEAR(out.loss(t), loss, 1e-4f * (1 + std::abs(loss)));
        sum += loss;
    }
    EXPECT_NEAR(mean, sum / b.numTriplets(), 1e-4);
    EXPECT_GT(out.rotation.colwise().norm().minCoeff(), 0.05f);
}

TEST(FieldTrainer, WithoutAlignmentOffsetsAreUnrotated) {
    const int E = 8;
    FieldModel f(E, 1);
    std::mt19937 rng(2);
    TripletBatch b = randomTripletBatch(E, 1, 5, rng);
    FieldTrainer trainer(f, nullptr);
    TripletOutputs out;
    trainer.evaluate(b, &out);
    EXPECT_EQ(out.rotation.cwiseAbs().maxCoeff(), 0.f);
    Eigen::VectorXf mu;
    f.forward(b.points.col(b.qIndex[7]).data(), b.offsets.col(7), mu);
    EXPECT_LT((out.mu.col(7) - mu).norm(), 1e-5f);
}

TEST(FieldTrainer, GradientsMatchCentralFiniteDifferences) {
    const int E = 8;
    FieldModel f(E, 21);
    AlignModel g = rotatingAlign(E, 22);
    std::mt19937 rng(23);
    TripletBatch b = randomTripletBatch(E, 2, 2, rng);  // 8 triplets
    TrainerOptions o;
    o.chunk = 16;
    FieldTrainer trainer(f, &g, o);
    const float loss = trainer.computeGradients(b);
    auto fp = test::toDouble(f.parameters());
    auto gp = test::toDouble(g.parameters());
    EXPECT_NEAR(loss, test::batchLoss(b, fp, gp), 1e-4);

    double maxAbs = 0;
    for (float x : trainer.fieldGradient()) maxAbs = std::max(maxAbs, double(std::abs(x)));
    for (float x : trainer.alignGradient()) maxAbs = std::max(maxAbs, double(std::abs(x)));
    ASSERT_GT(maxAbs, 0);
    auto check = [&](std::vector<double>& params, const std::vector<float>& grad,
                     const std::vector<TensorSpec>& specs, bool isField) {
        std::mt19937 pick(isField ? 1 : 2);
        int checked = 0, nonTrivial = 0;
        for (const auto& s : specs) {  // every tensor, 6 random entries each
            std::uniform_int_distribution<std::size_t> u(0, s.size - 1);
            for (int k = 0; k < 6; ++k) {
                const std::size_t i = s.offset + u(pick);
                const double h = 1e-5, keep = params[i];
                params[i] = keep + h;
                const double lp =
                    isField ? test::batchLoss(b, params, gp) : test::batchLoss(b, fp, params);
                params[i] = keep - h;
                const double lm =
                    isField ? test::batchLoss(b, params, gp) : test::batchLoss(b, fp, params);
                params[i] = keep;
                const double fd = (lp - lm) / (2 * h);
                const double an = grad[i];
                const double scale = std::max({std::abs(fd), std::abs(an), 1e-3 * maxAbs});
                EXPECT_LT(std::abs(fd - an) / scale, 1e-2)
                    << s.name << "[" << i - s.offset << "] fd " << fd << " analytic " << an;
                ++checked;
                if (std::abs(fd) > 1e-3 * maxAbs) ++nonTrivial;
            }
        }
        EXPECT_GT(nonTrivial, checked / 3) << (isField ? "field" : "align");
    };
    check(fp, trainer.fieldGradient(), f.tensors(), true);
    check(gp, trainer.alignGradient(), g.tensors(), false);
}

TEST(FieldTrainer, GradientDoesNotDependOnChunkingOrThreads) {
    const int E = 8;
    FieldModel f(E, 31);
    AlignModel g = rotatingAlign(E, 32);
    std::mt19937 rng(33);
    TripletBatch b = randomTripletBatch(E, 2, 12, rng);  // 288 triplets
    TrainerOptions one;
    one.threads = 1;
    one.chunk = 1024;
    TrainerOptions many;
    many.threads = 2;
    many.chunk = 40;
    FieldTrainer a(f, &g, one), c(f, &g, many);
    EXPECT_NEAR(a.computeGradients(b), c.computeGradients(b), 1e-5);
    auto close = [](const std::vector<float>& x, const std::vector<float>& y) {
        double d = 0, n = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            d += double(x[i] - y[i]) * (x[i] - y[i]);
            n += double(x[i]) * x[i];
        }
        return std::sqrt(d / n);
    };
    EXPECT_LT(close(a.fieldGradient(), c.fieldGradient()), 1e-4);
    EXPECT_LT(close(a.alignGradient(), c.alignGradient()), 1e-4);
}

TEST(Adam, FirstStepsFollowPyTorchFormula) {
    Adam adam(2, {0.1f, 0.9f, 0.999f, 1e-8f});
    std::vector<float> p = {1.f, -2.f};
    const std::vector<float> g1 = {0.5f, -4.f}, g2 = {-1.f, 2.f};
    adam.step(p.data(), g1.data());
    EXPECT_NEAR(p[0], 0.9f, 1e-6f);  // first step moves by lr * sign(g)
    EXPECT_NEAR(p[1], -1.9f, 1e-6f);
    adam.step(p.data(), g2.data());
    for (int i = 0; i < 2; ++i) {
        const double m = 0.9 * 0.1 * g1[i] + 0.1 * g2[i];
        const double v = 0.999 * 0.001 * g1[i] * g1[i] + 0.001 * g2[i] * g2[i];
        const double mhat = m / (1 - 0.81), vhat = v / (1 - 0.999 * 0.999);
        const double want = (i == 0 ? 0.9 : -1.9) - 0.1 * mhat / (std::sqrt(vhat) + 1e-8);
        EXPECT_NEAR(p[i], want, 1e-5) << i;
    }
    EXPECT_EQ(adam.stepCount(), 2);
}

TEST(FieldTrainer, LearnsADirectionThatDependsOnTheSignOfVx) {
    const int E = 8;
    std::mt19937 rng(41);
    std::normal_distribution<float> gauss(0, 1);
    std::uniform_real_distribution<float> uni(-2, 2);
    TripletBatch b;
    const int queries = 16;
    b.points.resize(E, queries + 2);
    for (int i = 0; i < queries + 2; ++i) {
        for (int e = 0; e < E; ++e) b.points(e, i) = gauss(rng);
        b.points.col(i).normalize();
    }
    const int T = 256;
    b.offsets.resize(3, T);
    for (int t = 0; t < T; ++t) {
        b.offsets.col(t) << uni(rng), uni(rng), uni(rng);
        b.qIndex.push_back(t % queries);
        b.tIndex.push_back(b.offsets(0, t) > 0 ? queries : queries + 1);
    }
    FieldModel f(E, 42);
    TrainerOptions o;
    o.adam.lr = 1e-3f;
    FieldTrainer trainer(f, nullptr, o);
    const float before = trainer.evaluate(b);
    for (int s = 0; s < 120; ++s) trainer.step(b);
    TripletOutputs out;
    const float after = trainer.evaluate(b, &out);
    EXPECT_LT(after, before - 1.5f) << "before " << before << " after " << after;
    double meanCos = 0;
    for (int t = 0; t < T; ++t) meanCos += out.mu.col(t).dot(b.points.col(b.tIndex[t]));
    EXPECT_GT(meanCos / T, 0.9);
}

TEST(FieldTrainer, RejectsMismatchedInput) {
    FieldModel f(8);
    AlignModel g(16);
    EXPECT_THROW(FieldTrainer(f, &g), UsageError);
    FieldTrainer trainer(f, nullptr);
    std::mt19937 rng(1);
    TripletBatch wrongDim = randomTripletBatch(16, 1, 3, rng);
    EXPECT_THROW(trainer.step(wrongDim), UsageError);
    TripletBatch empty;
    empty.points.resize(8, 0);
    EXPECT_EQ(trainer.evaluate(empty), 0.f);
}

TEST(FieldTrainer, TheFactoredHeadIsTheFullHeadUpToRounding) {
    // At the paper's E, with and without alignment: the same loss, outputs and gradient, and the
    // same val loss after equal steps of training.
    const int E = 768;
    std::mt19937 rng(41);
    const TripletBatch b = randomTripletBatch(E, 3, 16, rng);  // 768 triplets
    const TripletBatch val = randomTripletBatch(E, 2, 16, rng);
    for (bool aligned : {false, true}) {
        FieldModel f0(E, 42), f1(E, 42);
        AlignModel g0 = rotatingAlign(E, 43), g1 = rotatingAlign(E, 43);
        TrainerOptions full, factored;
        full.factoredHead = false;
        full.chunk = factored.chunk = 200;  // ragged chunks
        FieldTrainer a(f0, aligned ? &g0 : nullptr, full), c(f1, aligned ? &g1 : nullptr, factored);
        const float la = a.computeGradients(b), lc = c.computeGradients(b);
        EXPECT_NEAR(la, lc, 1e-5 * (1 + std::abs(la))) << aligned;
        const auto& ga = a.fieldGradient();
        const auto& gc = c.fieldGradient();
        double diff = 0, norm = 0;
        for (size_t i = 0; i < ga.size(); ++i) {
            diff += double(ga[i] - gc[i]) * double(ga[i] - gc[i]);
            norm += double(ga[i]) * double(ga[i]);
        }
        ASSERT_GT(norm, 0);
        EXPECT_LT(std::sqrt(diff / norm), 1e-4)
            << "relative gradient difference, aligned " << aligned;
        if (aligned) {
            double ad = 0, an = 0;
            for (size_t i = 0; i < a.alignGradient().size(); ++i) {
                const double x = a.alignGradient()[i], y = c.alignGradient()[i];
                ad += (x - y) * (x - y);
                an += x * x;
            }
            EXPECT_LT(std::sqrt(ad / an), 1e-4);
        }
        // Per-triplet outputs without mu take the factored path too: the same var, loss and
        // rotation as the full head's.
        const TripletBatchView view = kernelView(b);
        std::vector<float> var[2], loss[2], rot[2];
        for (int k = 0; k < 2; ++k) {
            FieldKernel kernel(E, 2, 200);
            kernel.setFactoredHead(k == 1);
            var[k].resize(size_t(b.numTriplets()));
            loss[k].resize(var[k].size());
            rot[k].resize(3 * var[k].size());
            TripletOutputView out;
            out.var = var[k].data();
            out.loss = loss[k].data();
            out.rotation = rot[k].data();
            kernel.run(f0.parameters().data(), aligned ? g0.parameters().data() : nullptr, view,
                       nullptr, nullptr, &out);
        }
        for (size_t t = 0; t < var[0].size(); ++t) {
            EXPECT_NEAR(var[0][t], var[1][t], 1e-5f * (1 + var[0][t])) << t;
            EXPECT_NEAR(loss[0][t], loss[1][t], 1e-4f * (1 + std::abs(loss[0][t]))) << t;
        }
        EXPECT_EQ(rot[0], rot[1]);
        // Training: Adam divides by the gradient's running scale, so rounding differences in
        // near-zero gradient entries become steps of full size and the two runs drift apart
        // like any two summation orders would; their val losses stay within 1%.
        const float before = a.evaluate(val);
        trainBoth(a, c, 44);
        const float va = a.evaluate(val), vc = c.evaluate(val);
        EXPECT_NE(va, before);
        EXPECT_NEAR(va, vc, 1e-2 * std::abs(va)) << "val loss after 20 steps, aligned " << aligned;
    }
}

TEST(FieldTrainer, BfloatProductsTrainToTheSameValLossWithinOnePercent) {
    if (!bf16GemmAvailable())
        GTEST_SKIP() << "this CPU reports no AVX512-BF16: training runs its FP32 products here ("
                     << bf16AutoPrecision() << ")";
    const int E = 768;
    std::mt19937 rng(51);
    const TripletBatch val = randomTripletBatch(E, 2, 16, rng);
    for (bool aligned : {false, true}) {
        FieldModel f0(E, 52), f1(E, 52);
        AlignModel g0 = rotatingAlign(E, 53), g1 = rotatingAlign(E, 53);
        TrainerOptions fp32, bf16;
        bf16.precision = "bf16";
        FieldTrainer a(f0, aligned ? &g0 : nullptr, fp32), c(f1, aligned ? &g1 : nullptr, bf16);
        EXPECT_EQ(a.precision(), "fp32");
        EXPECT_EQ(c.precision(), "bf16");
        const float before = a.evaluate(val);
        EXPECT_NEAR(c.evaluate(val), before, 1e-2 * std::abs(before));
        trainBoth(a, c, 54);
        const float va = a.evaluate(val), vc = c.evaluate(val);
        EXPECT_GT(std::abs(va - before), 10 * std::abs(va - vc)) << "training moved the loss";
        EXPECT_NEAR(va, vc, 1e-2 * std::abs(va)) << "val loss after 20 steps, aligned " << aligned;
    }
    TrainerOptions unknown;
    unknown.precision = "fp8";
    FieldModel f(8, 1);
    EXPECT_THROW(FieldTrainer(f, nullptr, unknown), UsageError);
}

TEST(FieldTrainer, AutoPrecisionIsWhatTheCpuHas) {
    FieldModel f(8, 1);
    TrainerOptions o;
    o.precision = "auto";
    EXPECT_EQ(FieldTrainer(f, nullptr, o).precision(), bf16AutoPrecision());
    o.precision = "bf16";
    if (bf16GemmAvailable())
        EXPECT_EQ(FieldTrainer(f, nullptr, o).precision(), "bf16");
    else
        EXPECT_THROW(FieldTrainer(f, nullptr, o), UsageError);
}
