#include "core/field/field_io.h"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/io/float16.h"
#include "core/io/safetensors.h"

namespace proreff {
namespace {

namespace fs = std::filesystem;
using Metadata = std::map<std::string, std::string>;

std::vector<size_t> shapeOf(const TensorSpec& s) {
    return {s.shape.begin(), s.shape.end()};
}

std::vector<long> expectedShape(const TensorSpec& s) {
    return {s.shape.begin(), s.shape.end()};
}

void addModel(std::vector<NamedTensor>& out, const std::string& prefix,
              const std::vector<TensorSpec>& specs, const std::vector<float>& params,
              const std::string& suffix = {}) {
    for (const auto& s : specs) {
        out.push_back(namedTensor(prefix + s.name + suffix, shapeOf(s),
                                  std::span<const float>(params.data() + s.offset, s.size)));
    }
}

/// The tensors rewritten as float16 into `store` (which must outlive them).
void toHalves(std::vector<NamedTensor>& tensors, std::vector<std::vector<uint16_t>>& store) {
    store.reserve(tensors.size());
    for (NamedTensor& t : tensors) {
        const size_t n = t.bytes.size() / sizeof(float);
        std::vector<uint16_t>& h = store.emplace_back(n);
        floatsToHalves(reinterpret_cast<const float*>(t.bytes.data()), h.data(), n);
        t.dtype = TensorDType::F16;
        t.bytes = std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(h.data()), 2 * n);
    }
}

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (size_t i = 0; i < items.size(); ++i) s += (i ? "," : "") + items[i];
    return s;
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

std::string floatText(float f) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    return {buf, r.ptr};
}

class MetaReader {
  public:
    MetaReader(const Metadata& m, std::string source) : m_(m), source_(std::move(source)) {}

    bool has(const std::string& key) const { return m_.count(key) > 0; }
    std::string text(const std::string& key, const std::string& fallback = {}) const {
        const auto it = m_.find(key);
        return it == m_.end() ? fallback : it->second;
    }
    template <class T>
    T number(const std::string& key, T fallback) const {
        const auto it = m_.find(key);
        if (it == m_.end()) return fallback;
        T value{};
        const char* b = it->second.data();
        const char* e = b + it->second.size();
        const auto r = std::from_chars(b, e, value);
        if (r.ec != std::errc() || r.ptr != e) bad(key, it->second, "a number");
        return value;
    }
    bool flag(const std::string& key, bool fallback) const {
        const auto it = m_.find(key);
        if (it == m_.end()) return fallback;
        if (it->second == "true" || it->second == "1") return true;
        if (it->second == "false" || it->second == "0") return false;
        bad(key, it->second, "true or false");
    }

  private:
    [[noreturn]] void bad(const std::string& key, const std::string& v,
                          const std::string& what) const {
        throw DataError(source_, "metadata '" + key + "' is '" + v + "', expected " + what);
    }
    const Metadata& m_;
    std::string source_;
};

/// Copies every tensor of `specs` (named prefix + name + suffix) into params.
void readModel(const SafeTensors& file, const std::string& prefix,
               const std::vector<TensorSpec>& specs, std::vector<float>& params,
               std::set<std::string>& used, const std::string& suffix = {}) {
    for (const auto& s : specs) {
        const std::string name = prefix + s.name + suffix;
        const std::vector<float> values = file.floats(name, expectedShape(s));
        for (float v : values) {
            if (!std::isfinite(v))
                throw DataError(file.source(), "tensor '" + name + "' holds NaN or inf");
        }
        std::copy(values.begin(), values.end(), params.begin() + long(s.offset));
        used.insert(name);
    }
}

bool hasPrefix(const SafeTensors& file, const std::string& prefix) {
    for (const auto& n : file.names())
        if (n.rfind(prefix, 0) == 0) return true;
    return false;
}

void rejectUnused(const SafeTensors& file, const std::set<std::string>& used,
                  const std::string& what) {
    for (const auto& n : file.names()) {
        if (!used.count(n))
            throw DataError(file.source(),
                            "unexpected tensor '" + n + "' (not part of " + what + ")");
    }
}

/// The metadata of a field file (info.embeddingDim and info.align already set).
Metadata fieldMetadata(const FieldFileInfo& info) {
    const TrainingConfig& t = info.training;
    return Metadata{
        {"format", "pt"},
        {"format_version", std::to_string(info.formatVersion)},
        {"embedding_dim", std::to_string(info.embeddingDim)},
        {"encoder", info.encoder},
        {"encoder_role", info.encoderRole},
        {"align", info.align ? "true" : "false"},
        {"epochs", std::to_string(t.epochs)},
        {"seed", std::to_string(t.seed)},
        {"lr", floatText(t.lr)},
        {"points", std::to_string(t.points)},
        {"jitter", floatText(t.jitter)},
        {"rotate", t.rotate ? "true" : "false"},
        {"batch_viewpoints", std::to_string(t.batchViewpoints)},
        {"max_viewpoints", std::to_string(t.maxViewpoints)},
        {"data", t.data},
        {"scans", joined(t.scans)},
        {"epoch", std::to_string(info.epoch)},
        {"step", std::to_string(info.step)},
        {"world", info.world},
        {"world_fingerprint", info.worldFingerprint},
        {"encoder_fingerprint", info.encoderFingerprint},
        {"cloud_fingerprint", info.cloudFingerprint},
    };
}

std::string doubleText(double d) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    return {buf, r.ptr};
}

fs::path withSuffix(const fs::path& model, const std::string& suffix) {
    fs::path p = model;
    if (p.extension() == ".safetensors") p.replace_extension();
    p += suffix;
    return p;
}

}  // namespace

std::vector<std::string> fieldFileTensorNames(int embeddingDim, bool withAlign) {
    std::vector<std::string> names;
    for (const auto& s : fieldTensorSpecs(embeddingDim)) names.push_back("field." + s.name);
    if (withAlign)
        for (const auto& s : alignTensorSpecs(embeddingDim)) names.push_back("align." + s.name);
    return names;
}

void saveField(const fs::path& path, const FieldModel& field, const AlignModel* align,
               FieldFileInfo info, TensorDType storage) {
    if (storage != TensorDType::F32 && storage != TensorDType::F16)
        throw UsageError("saveField stores F32 or F16 weights");
    if (align && align->embeddingDim() != field.embeddingDim()) {
        throw UsageError("alignment network has embedding size " +
                         std::to_string(align->embeddingDim()) + " but the field has " +
                         std::to_string(field.embeddingDim()));
    }
    info.embeddingDim = field.embeddingDim();
    info.align = align != nullptr;
    std::vector<NamedTensor> tensors;
    addModel(tensors, "field.", field.tensors(), field.parameters());
    if (align) addModel(tensors, "align.", align->tensors(), align->parameters());
    const Metadata meta = fieldMetadata(info);
    std::vector<std::vector<uint16_t>> halves;
    if (storage == TensorDType::F16) toHalves(tensors, halves);
    writeSafeTensors(path, tensors, meta);
}

namespace {

/// The models and metadata of `file`; the tensors read go into `used`.
LoadedField readField(const SafeTensors& file, int expectedDim, const std::string& expectedWhat,
                      std::set<std::string>& used) {
    const MetaReader meta(file.metadata(), file.source());
    FieldFileInfo info;
    info.formatVersion = meta.number<int>("format_version", kFieldFormatVersion);
    if (info.formatVersion != kFieldFormatVersion) {
        throw DataError(file.source(), "field format version " +
                                           std::to_string(info.formatVersion) +
                                           " is not supported (this build reads " +
                                           std::to_string(kFieldFormatVersion) + ")");
    }
    if (meta.has("embedding_dim")) {
        info.embeddingDim = meta.number<int>("embedding_dim", 0);
    } else {
        const TensorView head = file.tensor("field.head.bias");
        if (head.shape.size() != 1 || head.shape[0] < 2)
            throw DataError(file.source(), "tensor 'field.head.bias' must have shape [E+1]");
        info.embeddingDim = int(head.shape[0]) - 1;
    }
    if (info.embeddingDim < 1 || info.embeddingDim > (1 << 20)) {
        throw DataError(file.source(),
                        "embedding size " + std::to_string(info.embeddingDim) + " is not valid");
    }
    if (expectedDim > 0 && expectedDim != info.embeddingDim) {
        throw DataError(file.source(),
                        "the model's embedding size is E=" + std::to_string(info.embeddingDim) +
                            " but " + expectedWhat + " gives E=" + std::to_string(expectedDim));
    }
    info.encoder = meta.text("encoder");
    info.encoderRole = meta.has("encoder_role") ? meta.text("encoder_role") : roleOf(info.encoder);
    info.align = meta.has("align") ? meta.flag("align", false) : hasPrefix(file, "align.");
    TrainingConfig& t = info.training;
    t.epochs = meta.number<int>("epochs", 0);
    t.seed = meta.number<uint64_t>("seed", 0);
    t.lr = meta.number<float>("lr", 0.f);
    t.points = meta.number<int>("points", 0);
    t.jitter = meta.number<float>("jitter", 0.f);
    t.rotate = meta.flag("rotate", false);
    t.batchViewpoints = meta.number<int>("batch_viewpoints", 1);
    t.maxViewpoints = meta.number<int>("max_viewpoints", 0);
    t.data = meta.text("data");
    t.scans = split(meta.text("scans"));
    info.epoch = meta.number<int>("epoch", 0);
    info.step = meta.number<long>("step", 0);
    info.world = meta.text("world");
    info.worldFingerprint = meta.text("world_fingerprint");
    info.encoderFingerprint = meta.text("encoder_fingerprint");
    info.cloudFingerprint = meta.text("cloud_fingerprint");

    LoadedField out{FieldModel(info.embeddingDim), std::nullopt, info};
    readModel(file, "field.", out.field.tensors(), out.field.parameters(), used);
    if (info.align) {
        out.align.emplace(info.embeddingDim);
        readModel(file, "align.", out.align->tensors(), out.align->parameters(), used);
    }
    return out;
}

}  // namespace

LoadedField loadField(const fs::path& path, int expectedDim, const std::string& expectedWhat) {
    const SafeTensors file(path);
    std::set<std::string> used;
    LoadedField out = readField(file, expectedDim, expectedWhat, used);
    rejectUnused(file, used, out.info.align ? "the field and alignment network" : "the field");
    return out;
}

fs::path checkpointPath(const fs::path& model) {
    return withSuffix(model, ".ckpt.safetensors");
}

fs::path trainingLogPath(const fs::path& model) {
    return withSuffix(model, ".log.jsonl");
}

void saveCheckpoint(const fs::path& path, const FieldModel& field, const AlignModel* align,
                    FieldFileInfo info, Adam& fieldAdam, Adam* alignAdam,
                    const TrainingPosition& position) {
    if ((align == nullptr) != (alignAdam == nullptr))
        throw UsageError("saveCheckpoint: align and alignAdam must both be given or neither");
    info.embeddingDim = field.embeddingDim();
    info.align = align != nullptr;
    std::vector<NamedTensor> tensors;
    addModel(tensors, "field.", field.tensors(), field.parameters());
    addModel(tensors, "field.", field.tensors(), fieldAdam.firstMoment(), ".exp_avg");
    addModel(tensors, "field.", field.tensors(), fieldAdam.secondMoment(), ".exp_avg_sq");
    Metadata meta = fieldMetadata(info);
    meta["field_step"] = std::to_string(fieldAdam.stepCount());
    meta["run_epoch"] = std::to_string(position.epoch);
    meta["run_batch"] = std::to_string(position.batch);
    meta["run_loss_sum"] = doubleText(position.lossSum);
    meta["run_loss_count"] = doubleText(position.lossCount);
    meta["run_train_seconds"] = doubleText(position.trainSeconds);
    meta["run_window_sum"] = doubleText(position.windowSum);
    meta["run_window_count"] = doubleText(position.windowCount);
    if (align) {
        addModel(tensors, "align.", align->tensors(), align->parameters());
        addModel(tensors, "align.", align->tensors(), alignAdam->firstMoment(), ".exp_avg");
        addModel(tensors, "align.", align->tensors(), alignAdam->secondMoment(), ".exp_avg_sq");
        meta["align_step"] = std::to_string(alignAdam->stepCount());
    }
    writeSafeTensors(path, tensors, meta);
}

LoadedCheckpoint loadCheckpoint(const fs::path& path) {
    const SafeTensors file(path);
    const MetaReader meta(file.metadata(), file.source());
    if (!meta.has("run_epoch") || !meta.has("field_step"))
        throw DataError(file.source(), "is not a training checkpoint (no run_epoch / field_step)");
    std::set<std::string> used;
    LoadedCheckpoint c{readField(file, 0, "the encoder", used), {}, Adam(0), Adam(0)};
    const LoadedField& m = c.model;
    c.fieldAdam = Adam(m.field.parameterCount());
    readModel(file, "field.", m.field.tensors(), c.fieldAdam.firstMoment(), used, ".exp_avg");
    readModel(file, "field.", m.field.tensors(), c.fieldAdam.secondMoment(), used, ".exp_avg_sq");
    c.fieldAdam.setStepCount(meta.number<long>("field_step", 0));
    if (m.align) {
        c.alignAdam = Adam(m.align->parameterCount());
        readModel(file, "align.", m.align->tensors(), c.alignAdam.firstMoment(), used, ".exp_avg");
        readModel(file, "align.", m.align->tensors(), c.alignAdam.secondMoment(), used,
                  ".exp_avg_sq");
        c.alignAdam.setStepCount(meta.number<long>("align_step", 0));
    }
    rejectUnused(file, used, "a training checkpoint");
    TrainingPosition& p = c.position;
    p.epoch = meta.number<int>("run_epoch", 0);
    p.batch = meta.number<long>("run_batch", 0);
    p.step = m.info.step;
    p.lossSum = meta.number<double>("run_loss_sum", 0.0);
    p.lossCount = meta.number<double>("run_loss_count", 0.0);
    p.trainSeconds = meta.number<double>("run_train_seconds", 0.0);
    p.windowSum = meta.number<double>("run_window_sum", 0.0);
    p.windowCount = meta.number<double>("run_window_count", 0.0);
    if (p.epoch < 0 || p.batch < 0 || p.step < 0 || !(p.lossCount >= 0))
        throw DataError(file.source(), "the checkpoint's run position is not valid");
    return c;
}

}  // namespace proreff
