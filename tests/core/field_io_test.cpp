// Field files: round trips, the PyTorch state_dict names, bad files named, and a hand-built
// safetensors file (written byte by byte here) whose outputs are checked against a naive forward.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/errors.h"
#include "core/field/field_io.h"
#include "core/field/field_trainer.h"
#include "core/io/float16.h"
#include "core/io/safetensors.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

constexpr int kDim = 6;

class FieldIoTest : public test::ScratchDirTest {
  protected:
    FieldFileInfo sampleInfo() const {
        FieldFileInfo info;
        info.encoder = "synth-dino";
        info.training.epochs = 7;
        info.training.seed = 42;
        info.training.lr = 3e-4f;
        info.training.points = 200;
        info.training.jitter = 0.02f;
        info.training.rotate = true;
        info.training.batchViewpoints = 2;
        info.training.maxViewpoints = 10;
        info.training.data = "/data/world";
        info.training.scans = {"scanA", "scanB"};
        info.epoch = 3;
        info.step = 123;
        return info;
    }

    /// Every tensor of a field (E = kDim) and alignment net, with `skip` left out and `reshape`
    /// written as [1, 2] instead of its own shape.
    fs::path writeEdited(const std::string& skip, const std::string& reshape,
                         const std::string& extra = {}) {
        FieldModel f(kDim, 1);
        AlignModel g(kDim, 2);
        std::vector<NamedTensor> tensors;
        static const std::vector<float> two{0.5f, 0.25f};
        auto add = [&](const std::string& prefix, const std::vector<TensorSpec>& specs,
                       const std::vector<float>& p) {
            for (const auto& s : specs) {
                const std::string name = prefix + s.name;
                if (name == skip) continue;
                if (name == reshape) {
                    tensors.push_back(namedTensor(name, {1, 2}, two));
                    continue;
                }
                tensors.push_back(namedTensor(name, {s.shape.begin(), s.shape.end()},
                                              std::span<const float>(p.data() + s.offset, s.size)));
            }
        };
        add("field.", f.tensors(), f.parameters());
        add("align.", g.tensors(), g.parameters());
        if (!extra.empty()) tensors.push_back(namedTensor(extra, {2}, two));
        const fs::path path = dir_ / "edited.safetensors";
        writeSafeTensors(path, tensors);
        return path;
    }
};

std::string errorOf(const fs::path& p, int expectedDim = 0) {
    try {
        loadField(p, expectedDim);
    } catch (const DataError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_F(FieldIoTest, RoundTripKeepsWeightsAndMetadata) {
    FieldModel f(kDim, 11);
    AlignModel g(kDim, 12);
    const fs::path path = dir_ / "m.safetensors";
    saveField(path, f, &g, sampleInfo());
    const LoadedField l = loadField(path, kDim);
    EXPECT_EQ(l.field.parameters(), f.parameters());
    ASSERT_TRUE(l.align.has_value());
    EXPECT_EQ(l.align->parameters(), g.parameters());
    const FieldFileInfo want = sampleInfo();
    EXPECT_EQ(l.info.embeddingDim, kDim);
    EXPECT_TRUE(l.info.align);
    EXPECT_EQ(l.info.encoder, "synth-dino");
    EXPECT_EQ(l.info.training.epochs, 7);
    EXPECT_EQ(l.info.training.seed, 42u);
    EXPECT_EQ(l.info.training.lr, want.training.lr);
    EXPECT_EQ(l.info.training.points, 200);
    EXPECT_EQ(l.info.training.jitter, want.training.jitter);
    EXPECT_TRUE(l.info.training.rotate);
    EXPECT_EQ(l.info.training.batchViewpoints, 2);
    EXPECT_EQ(l.info.training.maxViewpoints, 10);
    EXPECT_EQ(l.info.training.data, "/data/world");
    EXPECT_EQ(l.info.training.scans, want.training.scans);
    EXPECT_EQ(l.info.epoch, 3);
    EXPECT_EQ(l.info.step, 123);
}

TEST_F(FieldIoTest, HalfStorageLoadsAsRoundedFloatsAndKeepsProvenance) {
    FieldModel f(kDim, 11);
    AlignModel g(kDim, 12);
    FieldFileInfo info = sampleInfo();
    info.world = "synthhouse:default:1";
    info.worldFingerprint = "0123456789abcdef";
    info.encoderFingerprint = "fedcba9876543210";
    saveField(dir_ / "f32.safetensors", f, &g, info);
    saveField(dir_ / "f16.safetensors", f, &g, info, TensorDType::F16);
    EXPECT_LT(fs::file_size(dir_ / "f16.safetensors"),
              fs::file_size(dir_ / "f32.safetensors") * 6 / 10);
    const SafeTensors file(dir_ / "f16.safetensors");
    EXPECT_EQ(file.tensor("field.layers.0.weight").dtype, TensorDType::F16);
    const LoadedField l = loadField(dir_ / "f16.safetensors", kDim);
    ASSERT_EQ(l.field.parameters().size(), f.parameters().size());
    for (size_t i = 0; i < f.parameters().size(); ++i) {
        const float w = f.parameters()[i];
        ASSERT_EQ(l.field.parameters()[i], halfToFloat(floatToHalf(w))) << i;
    }
    ASSERT_TRUE(l.align.has_value());
    EXPECT_EQ(l.info.world, info.world);
    EXPECT_EQ(l.info.worldFingerprint, info.worldFingerprint);
    EXPECT_EQ(l.info.encoderFingerprint, info.encoderFingerprint);
    EXPECT_THROW(saveField(dir_ / "bad.safetensors", f, &g, info, TensorDType::BF16), UsageError);
}

TEST_F(FieldIoTest, NamesAreThoseOfAPyTorchStateDict) {
    FieldModel f(kDim, 1);
    const fs::path path = dir_ / "base.safetensors";
    saveField(path, f, nullptr, sampleInfo());
    const SafeTensors st(path);
    std::vector<std::string> want;
    for (int l = 0; l < 8; ++l)
        for (const char* k : {"weight", "bias"})
            want.push_back("field.layers." + std::to_string(l) + "." + k);
    want.push_back("field.head.weight");
    want.push_back("field.head.bias");
    std::sort(want.begin(), want.end());
    EXPECT_EQ(st.names(), want);
    auto names = fieldFileTensorNames(kDim, false);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, want);
    const TensorView skip = st.tensor("field.layers.5.weight");
    EXPECT_EQ(skip.dtype, TensorDType::F32);
    EXPECT_EQ(skip.shape, (std::vector<size_t>{256, kDim + 3 + 256}));
    EXPECT_EQ(st.tensor("field.head.weight").shape, (std::vector<size_t>{kDim + 1, 256}));
    EXPECT_EQ(st.metadata().at("format"), "pt");
    const LoadedField l = loadField(path);
    EXPECT_FALSE(l.align.has_value());
    EXPECT_FALSE(l.info.align);
    EXPECT_EQ(fieldFileTensorNames(kDim, true).size(), want.size() + 6);
}

TEST_F(FieldIoTest, MissingTensorIsNamed) {
    const fs::path p = writeEdited("field.layers.3.bias", "");
    const std::string e = errorOf(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find("field.layers.3.bias"), std::string::npos) << e;
    const std::string a = errorOf(writeEdited("align.layers.2.weight", ""));
    EXPECT_NE(a.find("align.layers.2.weight"), std::string::npos) << a;
}

TEST_F(FieldIoTest, WrongShapeIsNamed) {
    const fs::path p = writeEdited("", "field.layers.5.weight");
    const std::string e = errorOf(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find("field.layers.5.weight"), std::string::npos) << e;
    EXPECT_NE(e.find("shape"), std::string::npos) << e;
}

TEST_F(FieldIoTest, UnexpectedTensorIsNamed) {
    const std::string e = errorOf(writeEdited("", "", "field.extra.weight"));
    EXPECT_NE(e.find("unexpected tensor 'field.extra.weight'"), std::string::npos) << e;
}

TEST_F(FieldIoTest, EmbeddingSizeThatDisagreesGivesBoth) {
    FieldModel f(kDim, 1);
    const fs::path path = dir_ / "m.safetensors";
    saveField(path, f, nullptr, sampleInfo());
    const std::string e = errorOf(path, 768);
    EXPECT_NE(e.find("E=6"), std::string::npos) << e;
    EXPECT_NE(e.find("E=768"), std::string::npos) << e;
    EXPECT_NE(e.find(path.string()), std::string::npos) << e;
    EXPECT_NO_THROW(loadField(path, kDim));
}

TEST_F(FieldIoTest, NonFiniteWeightsAndBadMetadataAreRejected) {
    FieldModel f(kDim, 1);
    f.parameters()[17] = std::nanf("");
    const fs::path path = dir_ / "nan.safetensors";
    saveField(path, f, nullptr, sampleInfo());
    EXPECT_NE(errorOf(path).find("NaN"), std::string::npos);

    FieldModel ok(kDim, 1);
    std::vector<NamedTensor> tensors;
    for (const auto& s : ok.tensors())
        tensors.push_back(
            namedTensor("field." + s.name, {s.shape.begin(), s.shape.end()},
                        std::span<const float>(ok.parameters().data() + s.offset, s.size)));
    writeSafeTensors(path, tensors, {{"embedding_dim", "six"}});
    EXPECT_NE(errorOf(path).find("embedding_dim"), std::string::npos);
    writeSafeTensors(path, tensors, {{"embedding_dim", "7"}});
    EXPECT_NE(errorOf(path).find("field.layers.0.weight"), std::string::npos);
    EXPECT_THROW(loadField(dir_ / "absent.safetensors"), DataError);
}

TEST_F(FieldIoTest, CheckpointRoundTripHoldsModelAdamAndPosition) {
    FieldModel f(kDim, 1);
    AlignModel g(kDim, 2);
    FieldTrainer trainer(f, &g);
    std::mt19937 rng(5);
    const TripletBatch batch = randomTripletBatch(kDim, 2, 5, rng);
    trainer.step(batch);
    trainer.step(batch);
    const fs::path model = dir_ / "m.safetensors";
    const fs::path path = checkpointPath(model);
    EXPECT_EQ(path, dir_ / "m.ckpt.safetensors");
    EXPECT_EQ(trainingLogPath(model), dir_ / "m.log.jsonl");
    FieldFileInfo info = sampleInfo();
    info.step = 9;
    TrainingPosition pos;
    pos.epoch = 3;
    pos.batch = 7;
    pos.step = 9;
    pos.lossSum = 0.1 + 0.2;  // not a short decimal: the round trip must be exact
    pos.lossCount = 1234;
    pos.windowSum = -1.0 / 3.0;
    pos.windowCount = 17;
    saveCheckpoint(path, f, &g, info, trainer.fieldOptimizer(), &trainer.alignOptimizer(), pos);

    const LoadedCheckpoint c = loadCheckpoint(path);
    ASSERT_TRUE(c.model.align.has_value());
    EXPECT_EQ(c.model.field.parameters(), f.parameters());
    EXPECT_EQ(c.model.align->parameters(), g.parameters());
    EXPECT_EQ(c.fieldAdam.stepCount(), 2);
    EXPECT_EQ(c.alignAdam.stepCount(), 2);
    EXPECT_EQ(c.fieldAdam.firstMoment(), trainer.fieldOptimizer().firstMoment());
    EXPECT_EQ(c.fieldAdam.secondMoment(), trainer.fieldOptimizer().secondMoment());
    EXPECT_EQ(c.alignAdam.secondMoment(), trainer.alignOptimizer().secondMoment());
    EXPECT_EQ(c.position.epoch, 3);
    EXPECT_EQ(c.position.batch, 7);
    EXPECT_EQ(c.position.step, 9);
    EXPECT_EQ(c.position.lossSum, 0.1 + 0.2);
    EXPECT_EQ(c.position.windowSum, -1.0 / 3.0);
    EXPECT_EQ(c.position.windowCount, 17);
    // A checkpoint holds more than a model (loadField refuses it), and a model file is not a
    // checkpoint.
    EXPECT_THROW(loadField(path), DataError);
    saveField(model, f, &g, info);
    try {
        loadCheckpoint(model);
        ADD_FAILURE() << "a model file loaded as a checkpoint";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("not a training checkpoint"), std::string::npos);
    }
}

// --- a safetensors file assembled by hand, as PyTorch would write it, and a naive forward ---

namespace {

struct RawTensor {
    std::string name;
    int out, in;  // in == 0: a bias
    std::vector<float> values;
};

/// Deterministic "known" weights: a fixed integer hash mapped to U(-1, 1), at He scale so the
/// activations stay alive.
std::vector<float> knownValues(int n, int fanIn, int salt) {
    std::vector<float> v(static_cast<size_t>(n));
    const float scale = std::sqrt(3.f / float(std::max(fanIn, 1)));
    for (int i = 0; i < n; ++i) {
        uint32_t h = uint32_t(i) * 2654435761u ^ uint32_t(salt + 1) * 40503u;
        h ^= h >> 15;
        h *= 2246822519u;
        h ^= h >> 13;
        v[size_t(i)] = scale * (float(h % 20001u) / 10000.f - 1.f);
    }
    return v;
}

std::vector<RawTensor> knownField(int e) {
    std::vector<RawTensor> t;
    for (int l = 0; l < 8; ++l) {
        const int in = l == 0 ? e + 3 : l == 5 ? e + 3 + 256 : 256;
        const std::string n = "field.layers." + std::to_string(l);
        t.push_back({n + ".weight", 256, in, knownValues(256 * in, in, 2 * l)});
        auto b = knownValues(256, 1, 2 * l + 1);
        for (float& x : b) x *= 0.05f;
        t.push_back({n + ".bias", 256, 0, b});
    }
    t.push_back({"field.head.weight", e + 1, 256, knownValues((e + 1) * 256, 256, 40)});
    t.push_back({"field.head.bias", e + 1, 0, knownValues(e + 1, 1, 41)});
    return t;
}

/// Header JSON + little-endian float32 data, tensors in the given order, no metadata.
std::string safetensorsBytes(const std::vector<RawTensor>& tensors) {
    std::string header = "{";
    std::string data;
    for (size_t i = 0; i < tensors.size(); ++i) {
        const auto& t = tensors[i];
        const std::string shape =
            t.in ? "[" + std::to_string(t.out) + "," + std::to_string(t.in) + "]"
                 : "[" + std::to_string(t.out) + "]";
        const size_t begin = data.size();
        data.append(reinterpret_cast<const char*>(t.values.data()), t.values.size() * 4);
        header += (i ? "," : "") + std::string("\"") + t.name +
                  "\":{\"dtype\":\"F32\",\"shape\":" + shape + ",\"data_offsets\":[" +
                  std::to_string(begin) + "," + std::to_string(data.size()) + "]}";
    }
    header += "}";
    while (header.size() % 8) header += ' ';
    uint64_t n = header.size();
    std::string bytes(8, '\0');
    std::memcpy(bytes.data(), &n, 8);
    return bytes + header + data;
}

const RawTensor& find(const std::vector<RawTensor>& t, const std::string& name) {
    for (const auto& r : t)
        if (r.name == name) return r;
    throw std::runtime_error(name);
}

/// y = W x + b straight from the [out, in] row-major arrays, in double.
std::vector<double> linear(const std::vector<RawTensor>& t, const std::string& layer,
                           const std::vector<double>& x) {
    const RawTensor& w = find(t, layer + ".weight");
    const RawTensor& b = find(t, layer + ".bias");
    std::vector<double> y(size_t(w.out));
    for (int o = 0; o < w.out; ++o) {
        double s = b.values[size_t(o)];
        for (int i = 0; i < w.in; ++i) s += double(w.values[size_t(o) * w.in + i]) * x[size_t(i)];
        y[size_t(o)] = s;
    }
    return y;
}

/// The PyTorch module's forward: NeRF skip cat([x, h]) before layers[5], softplus variance.
double naiveForward(const std::vector<RawTensor>& t, int e, const std::vector<double>& q,
                    const double v[3], std::vector<double>& mu) {
    std::vector<double> x = q;
    x.insert(x.end(), v, v + 3);
    std::vector<double> h = x;
    for (int l = 0; l < 8; ++l) {
        if (l == 5) {
            std::vector<double> cat = x;
            cat.insert(cat.end(), h.begin(), h.end());
            h = cat;
        }
        h = linear(t, "field.layers." + std::to_string(l), h);
        for (double& a : h) a = std::max(a, 0.0);
    }
    const std::vector<double> o = linear(t, "field.head", h);
    double norm = 0;
    for (int i = 0; i < e; ++i) norm += o[size_t(i)] * o[size_t(i)];
    norm = std::sqrt(norm);
    mu.assign(size_t(e), 0);
    for (int i = 0; i < e; ++i) mu[size_t(i)] = o[size_t(i)] / norm;
    const double s = o[size_t(e)];
    return std::log1p(std::exp(-std::abs(s))) + std::max(s, 0.0) + 1e-4;
}

}  // namespace

TEST_F(FieldIoTest, HandBuiltFileGivesTheOutputsOfANaiveForward) {
    constexpr int e = 5;
    std::vector<RawTensor> tensors = knownField(e);
    std::reverse(tensors.begin(), tensors.end());  // any order on disk
    const fs::path path = dir_ / "torch.safetensors";
    std::ofstream(path, std::ios::binary) << safetensorsBytes(tensors);

    const LoadedField l = loadField(path, e);  // no metadata: E from field.head.bias
    EXPECT_EQ(l.info.embeddingDim, e);
    EXPECT_FALSE(l.align.has_value());
    EXPECT_FLOAT_EQ(l.field.tensor("layers.5.weight")(3, e + 3 + 7),
                    find(tensors, "field.layers.5.weight").values[3 * (e + 3 + 256) + e + 3 + 7]);

    std::vector<double> q{0.3, -0.5, 0.1, 0.7, -0.2};
    const Eigen::VectorXf qf = Eigen::Map<Eigen::VectorXd>(q.data(), e).cast<float>();
    Eigen::Matrix3Xf offsets(3, 4);
    offsets << 0.f, 1.5f, -0.7f, 2.f, 0.f, -0.3f, 0.4f, 1.f, 0.f, 0.9f, -1.2f, -0.5f;
    Eigen::MatrixXf muBatch;
    Eigen::VectorXf varBatch;
    l.field.predict(qf.data(), offsets, muBatch, varBatch);
    double spread = 0;
    for (int k = 0; k < 4; ++k) {
        const double v[3] = {offsets(0, k), offsets(1, k), offsets(2, k)};
        std::vector<double> mu;
        const double var = naiveForward(tensors, e, q, v, mu);
        Eigen::VectorXf muOne;
        const float varOne = l.field.forward(qf.data(), offsets.col(k), muOne);
        EXPECT_NEAR(varOne, var, 1e-4 * var);
        EXPECT_NEAR(varBatch(k), var, 1e-4 * var);
        for (int i = 0; i < e; ++i) {
            EXPECT_NEAR(muOne(i), mu[size_t(i)], 1e-4) << "offset " << k << " dim " << i;
            EXPECT_NEAR(muBatch(i, k), mu[size_t(i)], 1e-4) << "offset " << k << " dim " << i;
        }
        if (k > 0)
            for (int i = 0; i < e; ++i) spread += std::abs(mu[size_t(i)] - muBatch(i, 0));
    }
    EXPECT_GT(spread, 1e-3);  // the offsets matter: the test would notice a dropped v
}
