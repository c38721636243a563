// The only translation unit that includes the TorchScript headers (~20 s to compile).
#include "core/torch/torchscript_encoder.h"

#include <fmt/format.h>
#include <torch/script.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/errors.h"
#include "core/io/mapped_file.h"
#include "core/torch/torch_runtime.h"
#include "core/util/rng.h"

namespace proreff {
namespace {

std::string shapeText(const at::Tensor& t) {
    std::string s = "[";
    for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
    return s + "]";
}

/// LibTorch messages carry an interpreter traceback; its last non-empty line says what failed.
std::string torchMessage(const std::exception& e) {
    const auto* ce = dynamic_cast<const c10::Error*>(&e);
    std::string m = ce ? ce->what_without_backtrace() : e.what();
    while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back()))) m.pop_back();
    const size_t nl = m.rfind('\n');
    return nl == std::string::npos ? m : m.substr(nl + 1);
}

void checkOptions(const TorchScriptEncoderOptions& o) {
    if (o.grid < 1 || o.patchSize < 0 || int64_t(o.grid) * o.patchSize > 16384)
        throw UsageError(fmt::format("TorchScript encoder: grid {} x patch size {} is out of range",
                                     o.grid, o.patchSize));
    for (float s : o.stddev)
        if (!(s > 0.0f) || !std::isfinite(s))
            throw UsageError("TorchScript encoder: every std must be a positive number");
    for (float m : o.mean)
        if (!std::isfinite(m)) throw UsageError("TorchScript encoder: every mean must be finite");
}

class TorchScriptEncoder final : public Encoder {
  public:
    TorchScriptEncoder(std::string path, const TorchScriptEncoderOptions& options,
                       torch::jit::Module module)
        : path_(std::move(path)), opt_(options), module_(std::move(module)) {
        if (opt_.patchSize == 0) {
            opt_.patchSize = probePatchSize();
            checkOptions(opt_);  // the input side grid x patch, now that the patch is known
        }
        fingerprint_ = fingerprintOf(path_);
        dim_ = readEmbedDim();
        if (dim_ == 0) {
            const int side = opt_.grid * opt_.patchSize;
            dim_ = run(at::zeros({1, 3, side, side}, at::kFloat), 0).dim;
        }
    }

    std::string name() const override { return "torchscript:" + path_; }
    std::string fingerprint() const override { return fingerprint_; }
    int dim() const override { return dim_; }
    int gridRows() const override { return opt_.grid; }
    int gridCols() const override { return opt_.grid; }

    PatchGrid encode(const EncoderInput& input) const override {
        return run(toInput(input.rgb), dim_);
    }

    Eigen::VectorXf encodeText(const std::string&) const override {
        throw UsageError("the TorchScript encoder has no text side; pass query embeddings as .npy");
    }

  private:
    /// E from an int attribute `embed_dim`, 0 when the module has none.
    int readEmbedDim() const {
        if (!module_.hasattr("embed_dim")) return 0;
        const c10::IValue v = module_.attr("embed_dim");
        if (!v.isInt() || v.toInt() < 1 || v.toInt() > (1 << 20))
            throw DataError(path_, "attribute embed_dim must be a positive int, found " +
                                       (v.isInt() ? std::to_string(v.toInt()) : v.tagKind()));
        return int(v.toInt());
    }

    /// [1, 3, side, side] float tensor from an RGB image, resized (stretched) and normalised.
    at::Tensor toInput(const cv::Mat& rgb) const {
        if (rgb.empty()) throw std::invalid_argument("TorchScript encoder: the RGB image is empty");
        if (rgb.type() != CV_8UC3)
            throw std::invalid_argument("TorchScript encoder: the RGB image must be CV_8UC3");
        const int side = opt_.grid * opt_.patchSize;
        cv::Mat sized = rgb;
        if (rgb.cols != side || rgb.rows != side) {
            const bool shrink = rgb.cols >= side && rgb.rows >= side;
            cv::resize(rgb, sized, cv::Size(side, side), 0, 0,
                       shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
        }
        float scale[3], offset[3];
        for (int c = 0; c < 3; ++c) {
            scale[c] = 1.0f / (255.0f * opt_.stddev[c]);
            offset[c] = -opt_.mean[c] / opt_.stddev[c];
        }
        at::Tensor x = at::empty({1, 3, side, side}, at::kFloat);
        float* d = x.data_ptr<float>();
        const size_t plane = size_t(side) * side;
        for (int y = 0; y < side; ++y) {
            const uint8_t* row = sized.ptr<uint8_t>(y);
            float* out = d + size_t(y) * side;
            for (int px = 0; px < side; ++px)
                for (int c = 0; c < 3; ++c)
                    out[c * plane + px] = float(row[3 * px + c]) * scale[c] + offset[c];
        }
        return x;
    }

    /// forward(x), serialised; throws DataError when it fails or returns no tensor.
    at::Tensor forward(const at::Tensor& x) const {
        std::lock_guard<std::mutex> lock(mutex_);
        c10::InferenceMode guard;
        c10::IValue out;
        try {
            out = module_.forward({x});
        } catch (const std::exception& e) {
            throw DataError(path_, fmt::format("forward failed on a {} input: {}", shapeText(x),
                                               torchMessage(e)));
        }
        if (!out.isTensor())
            throw DataError(path_,
                            fmt::format("forward returned a {}, expected a tensor", out.tagKind()));
        return out.toTensor();
    }

    /// Patches per side of forward's output on a side x side input, 0 when it is no square grid.
    static int64_t outputGrid(const at::Tensor& y) {
        if (y.dim() == 4 && y.size(0) == 1 && y.size(2) == y.size(3)) return y.size(2);
        if (y.dim() != 3 || y.size(0) != 1) return 0;
        for (int64_t n : {y.size(1), y.size(1) - 1}) {  // without and with a CLS token
            const auto g = int64_t(std::llround(std::sqrt(double(std::max<int64_t>(n, 0)))));
            if (g > 0 && g * g == n) return g;
        }
        return 0;
    }

    /// The module's patch size: its output grid on a 224 px zero image (then 518 px, the size
    /// of a module traced for 37 x 37 DINOv2) divides the side exactly.
    int probePatchSize() const {
        std::string seen;
        for (const int side : {224, 518}) {
            at::Tensor y;
            try {
                y = forward(at::zeros({1, 3, side, side}, at::kFloat));
            } catch (const DataError& e) {
                seen += fmt::format("; {} px: {}", side, e.problem());
                continue;
            }
            const int64_t g = outputGrid(y);
            if (g > 0 && side % g == 0) return int(side / g);
            seen += fmt::format("; {} px: output {} is no square patch grid dividing the input",
                                side, shapeText(y));
        }
        throw DataError(path_, "cannot find the module's patch size" + seen);
    }

    /// Runs forward and turns its output into a unit-norm patch grid; expectDim 0 takes any E.
    PatchGrid run(const at::Tensor& x, int expectDim) const {
        const at::Tensor y = forward(x);
        const int g = opt_.grid;
        const int64_t n = int64_t(g) * g;
        at::Tensor m;  // [n, E]
        if (y.dim() == 3 && y.size(0) == 1 && (y.size(1) == n || y.size(1) == n + 1) &&
            y.size(2) > 0)
            m = y[0].slice(0, y.size(1) - n);
        else if (y.dim() == 4 && y.size(0) == 1 && y.size(1) > 0 && y.size(2) == g &&
                 y.size(3) == g)
            m = y[0].reshape({y.size(1), n}).t();
        if (!m.defined())
            throw DataError(path_, fmt::format("forward returned {} for a {} input, expected "
                                               "[1, {}, E] (or [1, {}, E] with a CLS token) or "
                                               "[1, E, {}, {}]",
                                               shapeText(y), shapeText(x), n, n + 1, g, g));
        if (!at::isFloatingType(y.scalar_type()))
            throw DataError(path_, fmt::format("forward returned {} of type {}, expected a "
                                               "floating-point tensor",
                                               shapeText(y), c10::toString(y.scalar_type())));
        if (expectDim > 0 && m.size(1) != expectDim)
            throw DataError(path_, fmt::format("forward returned {}, whose embedding size {} is "
                                               "not the module's embed_dim {}",
                                               shapeText(y), m.size(1), expectDim));
        m = m.to(at::kCPU, at::kFloat).contiguous();

        PatchGrid grid;
        grid.rows = grid.cols = g;
        grid.dim = int(m.size(1));
        grid.data.assign(m.data_ptr<float>(), m.data_ptr<float>() + m.numel());
        for (int64_t p = 0; p < n; ++p) {
            float* v = grid.data.data() + p * grid.dim;
            double sq = 0.0;
            for (int e = 0; e < grid.dim; ++e) sq += double(v[e]) * v[e];
            if (!std::isfinite(sq))
                throw DataError(path_, fmt::format("forward returned non-finite values (patch {} "
                                                   "of {})",
                                                   p, shapeText(y)));
            if (sq == 0.0) continue;
            const float inv = float(1.0 / std::sqrt(sq));
            for (int e = 0; e < grid.dim; ++e) v[e] *= inv;
        }
        return grid;
    }

    /// "torchscript <hash of the module's bytes> <grid>x<grid> patch <p> mean .. std ..".
    std::string fingerprintOf(const std::string& path) const {
        const MappedFile bytes(path);
        const uint64_t h =
            hashText(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
        return fmt::format("torchscript {:016x} {}x{} patch {} mean {} {} {} std {} {} {}", h,
                           opt_.grid, opt_.grid, opt_.patchSize, opt_.mean[0], opt_.mean[1],
                           opt_.mean[2], opt_.stddev[0], opt_.stddev[1], opt_.stddev[2]);
    }

    std::string path_, fingerprint_;
    TorchScriptEncoderOptions opt_;
    mutable torch::jit::Module module_;
    mutable std::mutex mutex_;
    int dim_ = 0;
};

}  // namespace

std::unique_ptr<Encoder> loadTorchScriptEncoder(const std::filesystem::path& modulePath,
                                                const TorchScriptEncoderOptions& options) {
    checkOptions(options);
    const std::string path = modulePath.string();
    std::error_code ec;
    if (!std::filesystem::exists(modulePath, ec)) throw DataError(path, "no such file");
    if (!std::filesystem::is_regular_file(modulePath, ec))
        throw DataError(path, "not a regular file, expected a TorchScript archive");
    if (options.threads > 0) configureTorchRuntime(options.threads);

    torch::jit::Module module;
    try {
        module = torch::jit::load(path, c10::Device(c10::kCPU));
    } catch (const std::exception& e) {
        throw DataError(path, "not a TorchScript archive: " + torchMessage(e));
    }
    if (!module.find_method("forward")) throw DataError(path, "the module has no forward method");
    module.eval();
    return std::make_unique<TorchScriptEncoder>(path, options, std::move(module));
}

}  // namespace proreff
