// The TorchScript encoder against small modules built and saved here: a stride-P convolution
// "patch embedding" with known weights, checked against the same convolution computed by hand.
#include <ATen/Parallel.h>
#include <gtest/gtest.h>
#include <torch/script.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>
#include <thread>

#include "core/errors.h"
#include "core/torch/torch_runtime.h"
#include "core/torch/torchscript_encoder.h"
#include "patch_embed_module.h"

namespace proreff {
namespace {

namespace fs = std::filesystem;

constexpr int kGrid = 5;  // N = 25 patches, distinct from E, so [1, E, N] cannot pass for [1, N, E]
constexpr int kPatch = 14;
constexpr float kMean[3] = {0.485f, 0.456f, 0.406f};
constexpr float kStd[3] = {0.229f, 0.224f, 0.225f};

class TempDir {
  public:
    TempDir() {
        std::random_device rd;
        path_ = fs::temp_directory_path() / ("proreff_torch_test_" + std::to_string(rd()));
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    fs::path operator/(const std::string& name) const { return path_ / name; }

  private:
    fs::path path_;
};

const std::string kMap = "    return y\n";
const std::string kCls =
    "    t = y.flatten(2).transpose(1, 2)\n"
    "    return torch.cat([t.mean(1, keepdim=True) * 100.0 + 7.0, t], 1)\n";

/// A side x side RGB image with varied, channel-distinct values.
cv::Mat testImage(int side) {
    cv::Mat img(side, side, CV_8UC3);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            img.at<cv::Vec3b>(y, x) =
                cv::Vec3b(uint8_t((7 * x + 3 * y) % 256), uint8_t((x * y + 11) % 256),
                          uint8_t((255 - 5 * x + 2 * y * y) % 256));
    return img;
}

/// The patch embedding computed by hand from an image already grid * patch pixels square.
std::vector<float> referencePatches(const cv::Mat& img, const PatchEmbed& pe, int grid, int patch,
                                    const float mean[3], const float stdv[3]) {
    auto w = pe.weight.accessor<float, 4>();
    auto b = pe.bias.accessor<float, 1>();
    std::vector<float> out(size_t(grid) * grid * kDim);
    for (int r = 0; r < grid; ++r)
        for (int c = 0; c < grid; ++c) {
            float* v = out.data() + (size_t(r) * grid + c) * kDim;
            double sq = 0.0;
            for (int e = 0; e < kDim; ++e) {
                double s = b[e];
                for (int ch = 0; ch < 3; ++ch)
                    for (int ky = 0; ky < patch; ++ky)
                        for (int kx = 0; kx < patch; ++kx) {
                            const auto px = img.at<cv::Vec3b>(r * patch + ky, c * patch + kx);
                            s += w[e][ch][ky][kx] * ((px[ch] / 255.0 - mean[ch]) / stdv[ch]);
                        }
                v[e] = float(s);
                sq += s * s;
            }
            for (int e = 0; e < kDim; ++e) v[e] = float(v[e] / std::sqrt(sq));
        }
    return out;
}

TorchScriptEncoderOptions smallOptions() {
    TorchScriptEncoderOptions o;
    o.grid = kGrid;
    return o;
}

void expectUnitPatches(const PatchGrid& g) {
    ASSERT_EQ(g.data.size(), size_t(g.rows) * g.cols * g.dim);
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            double sq = 0.0;
            for (int e = 0; e < g.dim; ++e) sq += double(g.patch(r, c)[e]) * g.patch(r, c)[e];
            EXPECT_NEAR(sq, 1.0, 1e-5) << "patch " << r << "," << c;
        }
}

void expectPatchesNear(const PatchGrid& g, const std::vector<float>& ref) {
    ASSERT_EQ(g.data.size(), ref.size());
    for (size_t i = 0; i < ref.size(); ++i) ASSERT_NEAR(g.data[i], ref[i], 2e-5) << "value " << i;
}

EncoderInput rgbInput(const cv::Mat& rgb) {
    EncoderInput in;
    in.rgb = rgb;
    return in;
}

template <class F>
DataError expectDataError(F&& f) {
    try {
        f();
    } catch (const DataError& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected a DataError, got: " << e.what();
        return DataError("", "");
    }
    ADD_FAILURE() << "expected a DataError, nothing was thrown";
    return DataError("", "");
}

TEST(TorchScriptEncoder, TokenLayoutMatchesHandComputedConvolution) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const fs::path file = saveModule(dir / "tokens.pt", pe, kPatch, kTokens);
    const auto enc = loadTorchScriptEncoder(file, smallOptions());
    EXPECT_EQ(enc->dim(), kDim);
    EXPECT_EQ(enc->gridRows(), kGrid);
    EXPECT_EQ(enc->gridCols(), kGrid);
    EXPECT_EQ(enc->name(), "torchscript:" + file.string());

    const cv::Mat img = testImage(kGrid * kPatch);
    const PatchGrid g = enc->encode(rgbInput(img));
    EXPECT_EQ(g.rows, kGrid);
    EXPECT_EQ(g.cols, kGrid);
    EXPECT_EQ(g.dim, kDim);
    expectUnitPatches(g);
    expectPatchesNear(g, referencePatches(img, pe, kGrid, kPatch, kMean, kStd));
}

TEST(TorchScriptEncoder, FeatureMapLayoutGivesTheSamePatches) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const auto enc =
        loadTorchScriptEncoder(saveModule(dir / "map.pt", pe, kPatch, kMap), smallOptions());
    EXPECT_EQ(enc->dim(), kDim);
    const cv::Mat img = testImage(kGrid * kPatch);
    expectPatchesNear(enc->encode(rgbInput(img)),
                      referencePatches(img, pe, kGrid, kPatch, kMean, kStd));
}

TEST(TorchScriptEncoder, LeadingClsTokenIsDropped) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const auto enc =
        loadTorchScriptEncoder(saveModule(dir / "cls.pt", pe, kPatch, kCls), smallOptions());
    EXPECT_EQ(enc->dim(), kDim);
    const cv::Mat img = testImage(kGrid * kPatch);
    expectPatchesNear(enc->encode(rgbInput(img)),
                      referencePatches(img, pe, kGrid, kPatch, kMean, kStd));
}

TEST(TorchScriptEncoder, OtherSizesAreStretchedToTheInput) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const auto enc =
        loadTorchScriptEncoder(saveModule(dir / "tokens.pt", pe, kPatch, kTokens), smallOptions());
    const int side = kGrid * kPatch;
    const cv::Mat img = testImage(side);
    const auto ref = referencePatches(img, pe, kGrid, kPatch, kMean, kStd);
    // Every pixel doubled: twice the size in both directions, and twice as wide only.
    cv::Mat big, wide;
    cv::resize(img, big, cv::Size(2 * side, 2 * side), 0, 0, cv::INTER_NEAREST);
    cv::resize(img, wide, cv::Size(2 * side, side), 0, 0, cv::INTER_NEAREST);
    expectPatchesNear(enc->encode(rgbInput(big)), ref);
    expectPatchesNear(enc->encode(rgbInput(wide)), ref);
}

TEST(TorchScriptEncoder, OptionsSetGridPatchSizeAndNormalisation) {
    TempDir dir;
    const int patch = 8, grid = 3;
    const PatchEmbed pe = makePatchEmbed(patch, 3, 99);
    TorchScriptEncoderOptions o;
    o.grid = grid;
    o.patchSize = patch;
    o.mean = {0.5f, 0.25f, 0.0f};
    o.stddev = {0.5f, 2.0f, 1.0f};
    const auto enc = loadTorchScriptEncoder(saveModule(dir / "p8.pt", pe, patch, kTokens), o);
    EXPECT_EQ(enc->gridRows(), grid);
    const float mean[3] = {0.5f, 0.25f, 0.0f}, stdv[3] = {0.5f, 2.0f, 1.0f};
    const cv::Mat img = testImage(grid * patch);
    expectPatchesNear(enc->encode(rgbInput(img)),
                      referencePatches(img, pe, grid, patch, mean, stdv));
}

TEST(TorchScriptEncoder, EmbedDimAttributeIsReadInsteadOfProbing) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const auto ok = loadTorchScriptEncoder(
        saveModule(dir / "ok.pt", pe, kPatch, kTokens, int64_t(kDim)), smallOptions());
    EXPECT_EQ(ok->dim(), kDim);
    // A wrong attribute is believed at load (no probe) and caught at the first encode.
    const fs::path bad = saveModule(dir / "bad.pt", pe, kPatch, kTokens, int64_t(8));
    const auto enc = loadTorchScriptEncoder(bad, smallOptions());
    EXPECT_EQ(enc->dim(), 8);
    const DataError e = expectDataError([&] { enc->encode(rgbInput(testImage(70))); });
    EXPECT_EQ(e.path(), bad.string());
    EXPECT_NE(e.problem().find("embed_dim 8"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("[1, 25, 16]"), std::string::npos) << e.what();

    const fs::path neg = saveModule(dir / "neg.pt", pe, kPatch, kTokens, int64_t(-3));
    EXPECT_EQ(expectDataError([&] { loadTorchScriptEncoder(neg, smallOptions()); }).path(),
              neg.string());
}

TEST(TorchScriptEncoder, DefaultGrid37EncodesA640x480Image) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const auto enc = loadTorchScriptEncoder(saveModule(dir / "tokens.pt", pe, kPatch, kTokens));
    EXPECT_EQ(enc->gridRows(), 37);
    EXPECT_EQ(enc->gridCols(), 37);
    EXPECT_EQ(at::get_num_threads(), 2);
    cv::Mat img(480, 640, CV_8UC3);
    cv::randu(img, 0, 256);
    const PatchGrid first = enc->encode(rgbInput(img));
    EXPECT_EQ(first.rows, 37);
    EXPECT_EQ(first.dim, kDim);
    expectUnitPatches(first);

    // The machine is shared: report the fastest and the median of several runs.
    std::vector<double> ms;
    for (int i = 0; i < 9; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        EXPECT_EQ(enc->encode(rgbInput(img)).data, first.data);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    std::sort(ms.begin(), ms.end());
    std::cout << "encode 640x480 -> 518 px -> 37x37x16 (tiny conv module): min " << ms.front()
              << " ms, median " << ms[ms.size() / 2] << " ms per image\n";
    RecordProperty("encode_median_ms", std::to_string(ms[ms.size() / 2]));
}

TEST(TorchScriptEncoder, ConcurrentEncodesAgree) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    const auto enc =
        loadTorchScriptEncoder(saveModule(dir / "tokens.pt", pe, kPatch, kTokens), smallOptions());
    const cv::Mat img = testImage(kGrid * kPatch);
    const PatchGrid expected = enc->encode(rgbInput(img));
    std::vector<PatchGrid> got(4);
    std::vector<std::thread> threads;
    for (auto& g : got) threads.emplace_back([&] { g = enc->encode(rgbInput(img)); });
    for (auto& t : threads) t.join();
    for (const auto& g : got) EXPECT_EQ(g.data, expected.data);
}

TEST(TorchScriptEncoder, HasNoTextSide) {
    TempDir dir;
    const auto enc = loadTorchScriptEncoder(
        saveModule(dir / "tokens.pt", makePatchEmbed(kPatch), kPatch, kTokens), smallOptions());
    try {
        enc->encodeText("kettle");
        FAIL() << "encodeText returned";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(),
                     "the TorchScript encoder has no text side; pass query embeddings as .npy");
    }
}

TEST(TorchScriptEncoder, RejectsImagesItCannotEncode) {
    TempDir dir;
    const auto enc = loadTorchScriptEncoder(
        saveModule(dir / "tokens.pt", makePatchEmbed(kPatch), kPatch, kTokens), smallOptions());
    EXPECT_THROW(enc->encode(EncoderInput{}), std::invalid_argument);
    EXPECT_THROW(enc->encode(rgbInput(cv::Mat(70, 70, CV_8UC1, cv::Scalar(3)))),
                 std::invalid_argument);
    EXPECT_THROW(enc->encode(rgbInput(cv::Mat(70, 70, CV_32FC3, cv::Scalar(0.5)))),
                 std::invalid_argument);
}

TEST(TorchScriptEncoder, RejectsOptionsOutOfRange) {
    TempDir dir;
    const fs::path file = saveModule(dir / "t.pt", makePatchEmbed(kPatch), kPatch, kTokens);
    TorchScriptEncoderOptions o = smallOptions();
    o.grid = 0;
    EXPECT_THROW(loadTorchScriptEncoder(file, o), UsageError);
    o = smallOptions();
    o.patchSize = -1;
    EXPECT_THROW(loadTorchScriptEncoder(file, o), UsageError);
    o = smallOptions();
    o.stddev[1] = 0.0f;
    EXPECT_THROW(loadTorchScriptEncoder(file, o), UsageError);
}

TEST(TorchScriptEncoder, MissingFileIsADataErrorNamingIt) {
    TempDir dir;
    const fs::path file = dir / "nothing_here.pt";
    const DataError e = expectDataError([&] { loadTorchScriptEncoder(file); });
    EXPECT_EQ(e.path(), file.string());
    EXPECT_NE(e.problem().find("no such file"), std::string::npos) << e.what();
    EXPECT_EQ(expectDataError([&] { loadTorchScriptEncoder(dir / ""); }).path(),
              (dir / "").string());
}

TEST(TorchScriptEncoder, CorruptFilesAreDataErrorsNamingThem) {
    TempDir dir;
    const fs::path garbage = dir / "garbage.pt";
    std::ofstream(garbage, std::ios::binary) << "this is not a zip archive at all";
    DataError e = expectDataError([&] { loadTorchScriptEncoder(garbage); });
    EXPECT_EQ(e.path(), garbage.string());
    EXPECT_NE(e.problem().find("not a TorchScript archive"), std::string::npos) << e.what();

    // A real archive cut in half.
    const fs::path whole = saveModule(dir / "whole.pt", makePatchEmbed(kPatch), kPatch, kTokens);
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const fs::path cut = dir / "cut.pt";
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    e = expectDataError([&] { loadTorchScriptEncoder(cut); });
    EXPECT_EQ(e.path(), cut.string());
}

TEST(TorchScriptEncoder, WrongOutputShapesAreDataErrorsWithTheShapes) {
    TempDir dir;
    const PatchEmbed pe = makePatchEmbed(kPatch);
    struct Case {
        std::string name, body, shape;
    };
    const std::vector<Case> cases = {
        {"channels_first_tokens", "    return y.flatten(2)\n", "[1, 16, 25]"},
        {"flat", "    return y.flatten(1)\n", "[1, 400]"},
        {"batch2", "    return torch.cat([y, y], 0)\n", "[2, 16, 5, 5]"},
        {"two_extra_tokens",
         "    t = y.flatten(2).transpose(1, 2)\n"
         "    return torch.cat([t[:, :2], t], 1)\n",
         "[1, 27, 16]"},
    };
    for (const auto& c : cases) {
        const fs::path file = saveModule(dir / (c.name + ".pt"), pe, kPatch, c.body);
        const DataError e = expectDataError([&] { loadTorchScriptEncoder(file, smallOptions()); });
        EXPECT_EQ(e.path(), file.string()) << c.name;
        EXPECT_NE(e.problem().find(c.shape), std::string::npos) << c.name << ": " << e.what();
        EXPECT_NE(e.problem().find("[1, 3, 70, 70]"), std::string::npos) << e.what();
    }
    const fs::path ints = saveModule(dir / "int.pt", pe, kPatch, "    return y.int()\n");
    const DataError ie = expectDataError([&] { loadTorchScriptEncoder(ints, smallOptions()); });
    EXPECT_EQ(ie.path(), ints.string());
    EXPECT_NE(ie.problem().find("floating-point"), std::string::npos) << ie.what();

    const fs::path tuple = saveModule(dir / "tuple.pt", pe, kPatch, "    return (y, y)\n");
    const DataError e = expectDataError([&] { loadTorchScriptEncoder(tuple, smallOptions()); });
    EXPECT_EQ(e.path(), tuple.string());
    EXPECT_NE(e.problem().find("expected a tensor"), std::string::npos) << e.what();
}

TEST(TorchScriptEncoder, FailingForwardIsADataErrorNamingTheFile) {
    TempDir dir;
    // Weights for one input channel: the convolution fails on the RGB input.
    const fs::path file = saveModule(dir / "gray.pt", makePatchEmbed(kPatch, 1), kPatch, kTokens);
    const DataError e = expectDataError([&] { loadTorchScriptEncoder(file, smallOptions()); });
    EXPECT_EQ(e.path(), file.string());
    EXPECT_NE(e.problem().find("forward failed on a [1, 3, 70, 70] input"), std::string::npos)
        << e.what();
}

TEST(TorchScriptEncoder, NonFiniteOutputIsADataError) {
    TempDir dir;
    const fs::path file = saveModule(dir / "nan.pt", makePatchEmbed(kPatch), kPatch,
                                     "    return y.flatten(2).transpose(1, 2) / 0.0\n");
    const DataError e = expectDataError([&] { loadTorchScriptEncoder(file, smallOptions()); });
    EXPECT_EQ(e.path(), file.string());
    EXPECT_NE(e.problem().find("non-finite"), std::string::npos) << e.what();
}

TEST(TorchScriptEncoder, SpecFactoryLoadsThePath) {
    TempDir dir;
    const fs::path file = saveModule(dir / "t.pt", makePatchEmbed(kPatch), kPatch, kTokens);
    // The factory uses the default grid 37; this module accepts any multiple of 14.
    const auto enc = makeTorchScriptEncoder(file.string());
    EXPECT_EQ(enc->gridRows(), 37);
    EXPECT_EQ(enc->dim(), kDim);
    EXPECT_THROW(makeTorchScriptEncoder(""), UsageError);
    EXPECT_EQ(expectDataError([&] { makeTorchScriptEncoder((dir / "no.pt").string()); }).path(),
              (dir / "no.pt").string());
}

// patchSize 0 finds the patch from the module's output on a probe image; --grid then sets the
// input size (grid x patch), so a 16 x 16 grid of a patch-14 module reads 224 px.
TEST(TorchScriptEncoder, PatchSizeIsFoundFromTheModuleAndTheGridSetsTheInput) {
    TempDir dir;
    for (const int patch : {8, 14, 16}) {
        const PatchEmbed pe = makePatchEmbed(patch, 3, 40 + patch);
        const fs::path file = saveModule(dir / ("p" + std::to_string(patch) + ".pt"), pe, patch,
                                         patch == 16 ? kCls : kTokens);
        TorchScriptEncoderOptions o;
        o.grid = 3;
        o.patchSize = 0;
        const auto enc = loadTorchScriptEncoder(file, o);
        EXPECT_EQ(enc->gridRows(), 3) << patch;
        const cv::Mat img = testImage(3 * patch);
        const PatchGrid g = enc->encode(rgbInput(img));
        if (patch != 16)  // (the CLS layout's first token is not a patch; its grid is checked)
            expectPatchesNear(g, referencePatches(img, pe, 3, patch, kMean, kStd));
        EXPECT_NE(enc->fingerprint().find("patch " + std::to_string(patch)), std::string::npos)
            << enc->fingerprint();
    }
    // The spec factory probes too: 16 x 16 of a patch-14 module.
    const fs::path file = saveModule(dir / "f.pt", makePatchEmbed(kPatch), kPatch, kTokens);
    const auto enc = makeTorchScriptEncoder(file.string(), 16);
    EXPECT_EQ(enc->gridRows(), 16);
    EXPECT_EQ(enc->gridCols(), 16);
    EXPECT_NE(enc->fingerprint().find("16x16 patch 14"), std::string::npos) << enc->fingerprint();
}

TEST(TorchScriptEncoder, AModuleWithNoPatchGridIsADataErrorGivingItsOutputs) {
    TempDir dir;
    // Stride 10 divides neither 224 nor 518 into a whole grid.
    const fs::path file = saveModule(dir / "p10.pt", makePatchEmbed(10), 10, kTokens);
    TorchScriptEncoderOptions o;
    o.patchSize = 0;
    const DataError e = expectDataError([&] { loadTorchScriptEncoder(file, o); });
    EXPECT_EQ(e.path(), file.string());
    EXPECT_NE(e.problem().find("patch size"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("[1, 484, 16]"), std::string::npos) << e.what();
}

// The fingerprint names the weights: another module, another fingerprint; the same file, the same.
TEST(TorchScriptEncoder, FingerprintChangesWithTheWeights) {
    TempDir dir;
    const fs::path a = saveModule(dir / "a.pt", makePatchEmbed(kPatch, 3, 1), kPatch, kTokens);
    const fs::path b = saveModule(dir / "b.pt", makePatchEmbed(kPatch, 3, 2), kPatch, kTokens);
    const std::string fa = loadTorchScriptEncoder(a, smallOptions())->fingerprint();
    EXPECT_EQ(fa, loadTorchScriptEncoder(a, smallOptions())->fingerprint());
    EXPECT_NE(fa, loadTorchScriptEncoder(b, smallOptions())->fingerprint());
    TorchScriptEncoderOptions other = smallOptions();
    other.grid = 4;
    EXPECT_NE(fa, loadTorchScriptEncoder(a, other)->fingerprint());
}

TEST(TorchRuntime, ConfiguresThreads) {
    configureTorchRuntime(3);
    EXPECT_EQ(at::get_num_threads(), 3);
    configureTorchRuntime(0);
    EXPECT_EQ(at::get_num_threads(), 1);

    TempDir dir;
    const fs::path file = saveModule(dir / "t.pt", makePatchEmbed(kPatch), kPatch, kTokens);
    TorchScriptEncoderOptions keep = smallOptions();
    keep.threads = 0;
    loadTorchScriptEncoder(file, keep);
    EXPECT_EQ(at::get_num_threads(), 1);
    loadTorchScriptEncoder(file, smallOptions());
    EXPECT_EQ(at::get_num_threads(), 2);
}

}  // namespace
}  // namespace proreff
