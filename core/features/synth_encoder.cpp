#include "core/features/synth_encoder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "core/errors.h"
#include "core/features/look_alikes.h"
#include "core/features/patch_cells.h"
#include "core/features/synth_random.h"
#include "core/util/rng.h"

namespace proreff {

namespace {

constexpr const char* kInstanceImage = "instance image";
constexpr const char* kVoid = "<void>";

using Vec = Eigen::Map<Eigen::VectorXf>;
using ConstVec = Eigen::Map<const Eigen::VectorXf>;

void normalise(float* v, int n) {
    Vec m(v, n);
    const float s = m.squaredNorm();
    m *= s > 0 ? 1.f / std::sqrt(s) : 0.f;
}

}  // namespace

SynthEncoderConfig SynthEncoderConfig::dino() {
    SynthEncoderConfig c;
    c.name = "synth-dino";
    c.dim = 768;
    c.rows = c.cols = 37;
    c.familyShare = 0.40f;
    c.instanceWeight = 0.45f;
    c.roomWeight = 0.5f;
    c.noiseWeight = 0.35f;
    c.typicalitySpread = 0.15f;
    c.viewJitter = 0.08f;
    c.textConcept = 0.64f;
    c.textRoom = 0.42f;
    c.textGap = 0.57f;
    c.textNoise = 0.33f;
    return c;
}

SynthEncoderConfig SynthEncoderConfig::clip() {
    SynthEncoderConfig c;
    c.name = "synth-clip";
    c.dim = 512;
    c.rows = c.cols = 14;
    c.familyShare = 0.55f;
    c.instanceWeight = 0.5f;
    c.roomWeight = 0.5f;
    c.noiseWeight = 0.6f;
    c.typicalitySpread = 0.3f;
    c.viewJitter = 0.16f;
    c.textConcept = 0.66f;
    c.textRoom = 0.36f;
    c.textGap = 0.72f;
    c.textNoise = 0.3f;
    return c;
}

void SynthEncoderKnobs::validate() const {
    const auto check = [](float v, const char* name, float hi) {
        if (!std::isfinite(v) || v < 0.f || v > hi)
            throw UsageError(std::string(name) + " must be a finite number in [0, " +
                             (hi > 1e30f ? std::string("inf") : std::to_string(hi).substr(0, 3)) +
                             "], got " + std::to_string(v));
    };
    check(noiseScale, "encoder noise scale", 1e38f);
    check(priorStrength, "language prior strength", 1e38f);
    check(distractorRate, "distractor rate", 1.f);
}

void SynthEncoderConfig::applyKnobs(const SynthEncoderKnobs& knobs) {
    knobs.validate();
    noiseWeight *= knobs.noiseScale;
    priorStrength = knobs.priorStrength;
    distractorRate = knobs.distractorRate;
}

std::string SynthEncoder::fingerprint() const {
    const SynthEncoderConfig& c = config_;
    std::string text = fmt::format(
        "{} {} {}x{} {} {} {} {} {} {} {} {} {} {} {} {} {} {}", c.name, c.dim, c.rows, c.cols,
        c.familyShare, c.instanceWeight, c.roomWeight, c.noiseWeight, c.typicalitySpread,
        c.viewJitter, c.textConcept, c.textRoom, c.textGap, c.textNoise, c.priorStrength,
        c.distractorRate, c.distractorMin, c.distractorMax);
    for (const std::string& d : c.distractorCategories) text += " d:" + d;
    for (const auto& [category, rooms] : categoryRooms_) {
        text += " p:" + category;
        for (const auto& [room, w] : rooms) text += fmt::format(",{}={}", room, w);
    }
    return fmt::format("{} {:016x}", c.name, hashText(text));
}

SynthEncoder::SynthEncoder(SynthEncoderConfig config, CategoryRooms categoryRooms)
    : config_(std::move(config)) {
    if (config_.dim <= 0 || config_.rows <= 0 || config_.cols <= 0)
        throw std::invalid_argument("SynthEncoder: dim and grid must be positive");
    if (!(config_.familyShare >= 0.f && config_.familyShare <= 1.f))
        throw std::invalid_argument("SynthEncoder: familyShare must lie in [0, 1]");
    for (float w : {config_.instanceWeight, config_.roomWeight, config_.noiseWeight,
                    config_.typicalitySpread, config_.viewJitter, config_.textConcept,
                    config_.textRoom, config_.textGap, config_.textNoise, config_.priorStrength})
        if (!(w >= 0.f) || !std::isfinite(w))
            throw std::invalid_argument("SynthEncoder: weights must be finite and >= 0");
    const auto unit = [](float v) { return v >= 0.f && v <= 1.f; };
    if (!unit(config_.distractorRate) || !unit(config_.distractorMin) ||
        !unit(config_.distractorMax) || config_.distractorMin > config_.distractorMax)
        throw std::invalid_argument(
            "SynthEncoder: distractor rate and share range must lie in [0, 1], min <= max");
    if (config_.distractorRate > 0 && config_.distractorCategories.empty())
        throw std::invalid_argument("SynthEncoder: a distractor rate needs distractor categories");
    for (std::string& d : config_.distractorCategories) d = normalizeCategoryName(d);
    for (auto& [category, rooms] : categoryRooms) {
        auto& dst = categoryRooms_[normalizeCategoryName(category)];
        for (auto& [room, weight] : rooms)
            if (weight > 0) dst.emplace_back(room, weight);
    }
}

void SynthEncoder::unitVector(const std::string& key, float* out) const {
    uint64_t state = synth::hashString(key, synth::hashString(config_.name));
    synth::fillUniform(state, out, size_t(config_.dim));
    normalise(out, config_.dim);
}

void SynthEncoder::identity(const std::string& category, float* out) const {
    const int n = config_.dim;
    unitVector("concept:" + category, out);
    const std::string& family = lookAlikeFamilyOf(category);
    if (family.empty()) return;
    std::vector<float> f(static_cast<size_t>(n));
    unitVector("family:" + family, f.data());
    const float a = std::sqrt(1.f - config_.familyShare), b = std::sqrt(config_.familyShare);
    Vec(out, n) = a * Vec(out, n) + b * ConstVec(f.data(), n);
    normalise(out, n);
}

void SynthEncoder::phantom(size_t index, float* out) const {
    const int n = config_.dim;
    const std::string& category = config_.distractorCategories[index];
    identity(category, out);
    std::vector<float> v(static_cast<size_t>(n));
    unitVector("phantom:" + category, v.data());
    Vec(out, n) += config_.instanceWeight * ConstVec(v.data(), n);
}

PatchGrid SynthEncoder::encode(const EncoderInput& input) const {
    const cv::Mat& img = input.instance;
    if (img.empty()) throw DataError(kInstanceImage, "synth encoders need an instance image");
    if (img.type() != CV_16UC1) throw DataError(kInstanceImage, "expected CV_16UC1 instance ids");
    if (img.rows < config_.rows || img.cols < config_.cols)
        throw DataError(kInstanceImage, "image " + std::to_string(img.cols) + "x" +
                                            std::to_string(img.rows) + " smaller than the " +
                                            std::to_string(config_.cols) + "x" +
                                            std::to_string(config_.rows) + " patch grid");
    if (!input.instances) throw DataError(kInstanceImage, "no instance table given");
    const std::vector<InstanceInfo>& infos = *input.instances;
    const int n = config_.dim;

    // Per-call tables, filled lazily for the ids that occur: A_i per id, room slot per id.
    std::vector<int> slotOf(std::max<size_t>(infos.size(), 1), -1);
    std::vector<int> roomOf;
    std::vector<float> pool;     // A vectors, n floats each
    std::vector<float> norms;    // |A| per slot
    std::vector<uint64_t> keys;  // per slot: picks the distractor category of the instance
    std::vector<int> phantomSlot(config_.distractorCategories.size(), -1);
    std::vector<float> phantomPool;  // A_D vectors, n floats each
    std::vector<float> phantomNorms;
    std::unordered_map<std::string, int> roomSlot;
    std::vector<float> roomPool;
    std::vector<float> scratch(static_cast<size_t>(n));
    const uint64_t base = synth::hashString(config_.name);

    auto slotFor = [&](uint16_t id) -> int {
        if (id >= slotOf.size())
            throw DataError(kInstanceImage, "instance id " + std::to_string(id) +
                                                " has no InstanceInfo (" +
                                                std::to_string(infos.size()) + " given)");
        if (slotOf[id] >= 0) return slotOf[id];
        const int slot = int(roomOf.size());
        slotOf[id] = slot;
        pool.resize(size_t(slot + 1) * n);
        float* a = pool.data() + size_t(slot) * n;
        if (id == 0) {
            identity(kVoid, a);
            norms.push_back(1.f);
            roomOf.push_back(-1);
            keys.push_back(synth::hashString(kVoid, base));
            return slot;
        }
        const InstanceInfo& info = infos[id];
        const std::string category = normalizeCategoryName(info.category);
        identity(category, a);
        uint64_t state =
            synth::hashCombine(synth::hashString("instance:" + category, base), info.seed);
        keys.push_back(synth::hashCombine(state, 0xD157AC7u));
        const float t = 1.f + config_.typicalitySpread * (2.f * synth::uniform01(state) - 1.f);
        synth::fillUniform(state, scratch.data(), size_t(n));
        normalise(scratch.data(), n);
        Vec(a, n) = t * Vec(a, n) + config_.instanceWeight * ConstVec(scratch.data(), n);
        norms.push_back(ConstVec(a, n).norm());
        int room = -1;
        if (!info.room.empty()) {
            auto [it, added] = roomSlot.emplace(info.room, int(roomSlot.size()));
            if (added) {
                roomPool.resize(roomSlot.size() * size_t(n));
                unitVector("room:" + info.room, roomPool.data() + size_t(it->second) * n);
            }
            room = it->second;
        }
        roomOf.push_back(room);
        return slot;
    };

    PatchGrid grid;
    grid.rows = config_.rows;
    grid.cols = config_.cols;
    grid.dim = n;
    grid.data.resize(size_t(grid.rows) * grid.cols * n);
    std::vector<CellCount> counts;
    std::vector<std::pair<int, int>> roomCounts;
    std::vector<int16_t> noise(size_t(n) + 3);
    const uint64_t viewBase = synth::hashCombine(synth::hashString("view", base), input.viewSeed);
    const float noiseScale = config_.noiseWeight * std::sqrt(3.f / float(n)) / 32768.f;
    const Eigen::VectorXf noRoom = Eigen::VectorXf::Zero(n);

    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            Vec out(grid.patch(r, c), n);
            const int total = countCellInstances(img, grid.rows, grid.cols, r, c, counts);
            uint64_t state = synth::hashCombine(viewBase, uint64_t(r) * grid.cols + c);
            const float jitter = 1.f + config_.viewJitter * (2.f * synth::uniform01(state) - 1.f);
            roomCounts.clear();
            float meanNorm = 0;
            // The phantom share b of this patch (0: no distractor).
            uint64_t coin =
                synth::hashCombine(viewBase ^ 0xD157AC7ull, uint64_t(r) * grid.cols + c);
            float phantomShare = 0;
            if (config_.distractorRate > 0 && synth::uniform01(coin) < config_.distractorRate)
                phantomShare =
                    config_.distractorMin +
                    (config_.distractorMax - config_.distractorMin) * synth::uniform01(coin);
            const float keep = 1.f - phantomShare;
            size_t largest = 0;
            for (size_t k = 0; k < counts.size(); ++k) {
                const CellCount& e = counts[k];
                const int slot = slotFor(e.id);
                const float w = keep * float(e.count) / float(total);
                if (e.count > counts[largest].count) largest = k;
                meanNorm += w * norms[size_t(slot)];
                const ConstVec a(pool.data() + size_t(slot) * n, n);
                if (k == 0)
                    out = w * a;
                else
                    out += w * a;
                const int room = roomOf[size_t(slot)];
                if (room < 0) continue;
                auto it = std::find_if(roomCounts.begin(), roomCounts.end(),
                                       [room](const auto& p) { return p.first == room; });
                if (it == roomCounts.end())
                    roomCounts.emplace_back(room, e.count);
                else
                    it->second += e.count;
            }
            if (phantomShare > 0) {
                const uint64_t key = keys[size_t(slotFor(counts[largest].id))];
                const size_t d = size_t(key % config_.distractorCategories.size());
                if (phantomSlot[d] < 0) {
                    phantomSlot[d] = int(phantomNorms.size());
                    phantomPool.resize(phantomNorms.size() * n + n);
                    float* p = phantomPool.data() + phantomNorms.size() * n;
                    phantom(d, p);
                    phantomNorms.push_back(ConstVec(p, n).norm());
                }
                const size_t ps = size_t(phantomSlot[d]);
                out += phantomShare * ConstVec(phantomPool.data() + ps * n, n);
                meanNorm += phantomShare * phantomNorms[ps];
            }
            // The mixture keeps the strength of a pure patch (for one instance this is 1).
            const float mixNorm = counts.size() == 1 && phantomShare == 0 ? meanNorm : out.norm();
            const float scale = jitter * meanNorm / std::max(mixNorm, 1e-30f);
            float roomWeight = 0;
            const float* roomVec = noRoom.data();
            if (!roomCounts.empty()) {
                const auto best = std::max_element(
                    roomCounts.begin(), roomCounts.end(),
                    [](const auto& a, const auto& b) { return a.second < b.second; });
                roomWeight = config_.roomWeight;
                roomVec = roomPool.data() + size_t(best->first) * n;
            }
            synth::fillInt16(state, noise.data(), size_t(n));
            out = scale * out + roomWeight * ConstVec(roomVec, n) +
                  noiseScale *
                      Eigen::Map<const Eigen::Matrix<int16_t, Eigen::Dynamic, 1>>(noise.data(), n)
                          .cast<float>();
            out.normalize();
        }
    }
    return grid;
}

Eigen::VectorXf SynthEncoder::encodeText(const std::string& text) const {
    const int n = config_.dim;
    const std::string name = normalizeCategoryName(text);
    Eigen::VectorXf t(n), v(n);
    identity(name, t.data());
    const auto prior = categoryRooms_.find(name);
    if (prior != categoryRooms_.end() && !prior->second.empty()) {
        Eigen::VectorXf mix = Eigen::VectorXf::Zero(n);
        for (const auto& [room, weight] : prior->second) {
            unitVector("room:" + room, v.data());
            mix += weight * v;
        }
        const float s = config_.priorStrength;
        const float conceptWeight =
            std::sqrt(config_.textConcept * config_.textConcept +
                      config_.textRoom * config_.textRoom * std::max(0.f, 1.f - s * s));
        t = conceptWeight * t + s * config_.textRoom * mix.normalized();
    } else {
        t *= std::hypot(config_.textConcept, config_.textRoom);
    }
    unitVector("gap", v.data());
    t += config_.textGap * v;
    unitVector("text:" + name, v.data());
    t += config_.textNoise * v;
    return t.normalized();
}

}  // namespace proreff
