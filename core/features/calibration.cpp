#include "core/features/calibration.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/features/look_alikes.h"
#include "core/features/patch_cells.h"

namespace proreff {

namespace {

constexpr uint8_t kUnresolved = 255;

struct RowSpec {
    const char* label;
    bool hasBand;
    float low, high;
};

constexpr RowSpec kRows[kCalibrationRows] = {
    {"target filling the patch", true, 0.55f, 1.0f},
    {"target partly in the patch", true, 0.30f, 0.55f},
    {"a trace of the target", false, 0, 0},
    {"look-alike filling the patch", true, 0.25f, 0.45f},
    {"look-alike partly in the patch", false, 0, 0},
    {"unrelated, same room type", true, 0.10f, 0.25f},
    {"unrelated, elsewhere", true, -1.0f, 0.15f},
};

float percentile(const std::vector<float>& sorted, double p) {
    const double pos = p * double(sorted.size() - 1);
    const size_t lo = size_t(std::floor(pos));
    const size_t hi = std::min(lo + 1, sorted.size() - 1);
    const double t = pos - double(lo);
    return float(sorted[lo] * (1 - t) + sorted[hi] * t);
}

}  // namespace

bool CalibrationBucket::meanInBand() const {
    return hasBand && count > 0 && mean >= bandLow && mean <= bandHigh;
}

CalibrationAccumulator::CalibrationAccumulator(const Encoder& encoder,
                                               const std::string& targetCategory,
                                               CalibrationOptions options)
    : encoderName_(encoder.name()),
      target_(normalizeCategoryName(targetCategory)),
      family_(lookAlikeFamilyOf(target_)),
      options_(std::move(options)),
      text_(encoder.encodeText(targetCategory)) {}

int CalibrationAccumulator::roomIndex(const std::string& room) {
    if (room.empty()) return -1;
    const auto it = std::find(rooms_.begin(), rooms_.end(), room);
    if (it != rooms_.end()) return int(it - rooms_.begin());
    rooms_.push_back(room);
    targetRoomSeen_.push_back(false);
    return int(rooms_.size()) - 1;
}

void CalibrationAccumulator::add(const EncoderInput& input, const PatchGrid& grid,
                                 const std::string& source) {
    const cv::Mat& img = input.instance;
    if (img.empty() || img.type() != CV_16UC1)
        throw DataError(source, "needs a CV_16UC1 instance image");
    if (!input.instances) throw DataError(source, "no instance table given");
    if (grid.dim != text_.size())
        throw DataError(source, fmt::format("patch dim {} differs from the encoder's {}", grid.dim,
                                            text_.size()));
    if (grid.rows <= 0 || grid.cols <= 0 || img.rows < grid.rows || img.cols < grid.cols ||
        grid.data.size() != size_t(grid.rows) * grid.cols * grid.dim)
        throw DataError(source, fmt::format("grid {}x{} does not fit the {}x{} instance image",
                                            grid.cols, grid.rows, img.cols, img.rows));
    const std::vector<InstanceInfo>& infos = *input.instances;

    // Per id: 1 target, 2 look-alike, 0 other; and its room index. -2 = not yet looked at.
    std::vector<int8_t> kind(std::max<size_t>(infos.size(), 1), -2);
    std::vector<int> room(kind.size(), -1);
    auto look = [&](uint16_t id) {
        if (id >= kind.size())
            throw DataError(source, fmt::format("instance id {} has no InstanceInfo ({} given)", id,
                                                infos.size()));
        if (kind[id] != -2) return;
        kind[id] = 0;
        if (id == 0) return;
        const std::string category = normalizeCategoryName(infos[id].category);
        room[id] = roomIndex(infos[id].room);
        if (category == target_) {
            kind[id] = 1;
            if (room[id] >= 0) targetRoomSeen_[size_t(room[id])] = true;
        } else if (!family_.empty() && lookAlikeFamilyOf(category) == family_) {
            kind[id] = 2;
        }
    };

    const float textNorm = text_.norm();
    std::vector<CellCount> counts;
    std::vector<std::pair<int, int>> roomCounts;
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            const int total = countCellInstances(img, grid.rows, grid.cols, r, c, counts);
            int targetPixels = 0, lookPixels = 0;
            roomCounts.clear();
            for (const CellCount& e : counts) {
                look(e.id);
                if (kind[e.id] == 1) targetPixels += e.count;
                if (kind[e.id] == 2) lookPixels += e.count;
                const int rm = room[e.id];
                if (rm < 0) continue;
                auto it = std::find_if(roomCounts.begin(), roomCounts.end(),
                                       [rm](const auto& p) { return p.first == rm; });
                if (it == roomCounts.end())
                    roomCounts.emplace_back(rm, e.count);
                else
                    it->second += e.count;
            }
            const Eigen::Map<const Eigen::VectorXf> patch(grid.patch(r, c), grid.dim);
            const float norms = patch.norm() * textNorm;
            Entry entry{norms > 0 ? patch.dot(text_) / norms : 0.f, kUnresolved, -1};
            const float tf = float(targetPixels) / float(total);
            const float lf = float(lookPixels) / float(total);
            if (tf >= options_.fullFraction)
                entry.row = uint8_t(CalibrationRow::TargetFilling);
            else if (tf >= options_.partialFraction)
                entry.row = uint8_t(CalibrationRow::TargetPartly);
            else if (targetPixels > 0)
                entry.row = uint8_t(CalibrationRow::TargetTrace);
            else if (lf >= options_.fullFraction)
                entry.row = uint8_t(CalibrationRow::LookAlikeFilling);
            else if (lookPixels > 0)
                entry.row = uint8_t(CalibrationRow::LookAlikePartly);
            if (!roomCounts.empty())
                entry.room = std::max_element(
                                 roomCounts.begin(), roomCounts.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; })
                                 ->first;
            entries_.push_back(entry);
        }
    }
}

CalibrationReport CalibrationAccumulator::report() const {
    CalibrationReport rep;
    rep.encoder = encoderName_;
    rep.target = target_;
    std::vector<bool> isTargetRoom(rooms_.size(), false);
    if (options_.targetRooms.empty()) {
        for (size_t i = 0; i < rooms_.size(); ++i)
            if (targetRoomSeen_[i]) {
                isTargetRoom[i] = true;
                rep.targetRooms.push_back(rooms_[i]);
            }
    } else {
        rep.targetRooms = options_.targetRooms;
        for (size_t i = 0; i < rooms_.size(); ++i)
            isTargetRoom[i] = std::find(options_.targetRooms.begin(), options_.targetRooms.end(),
                                        rooms_[i]) != options_.targetRooms.end();
    }
    std::vector<std::vector<float>> values(kCalibrationRows);
    for (const Entry& e : entries_) {
        int row = e.row;
        if (row == kUnresolved)
            row = int(e.room >= 0 && isTargetRoom[size_t(e.room)] ? CalibrationRow::SameRoom
                                                                  : CalibrationRow::Elsewhere);
        values[size_t(row)].push_back(e.similarity);
    }
    for (int i = 0; i < kCalibrationRows; ++i) {
        CalibrationBucket b;
        b.row = CalibrationRow(i);
        b.label = kRows[i].label;
        b.hasBand = kRows[i].hasBand;
        b.bandLow = kRows[i].low;
        b.bandHigh = kRows[i].high;
        std::vector<float>& v = values[size_t(i)];
        b.count = v.size();
        if (!v.empty()) {
            std::sort(v.begin(), v.end());
            double sum = 0;
            for (float x : v) sum += x;
            b.mean = float(sum / double(v.size()));
            b.p5 = percentile(v, 0.05);
            b.median = percentile(v, 0.5);
            b.p95 = percentile(v, 0.95);
        }
        rep.buckets.push_back(b);
    }
    return rep;
}

std::string CalibrationReport::toMarkdown() const {
    std::string out =
        fmt::format("Calibration of `{}` for target `{}` (target rooms: {})\n\n", encoder, target,
                    targetRooms.empty() ? std::string("none")
                                        : fmt::format("{}", fmt::join(targetRooms, ", ")));
    out += "| what the patch shows | band | patches | mean | p5 | median | p95 | mean in band |\n";
    out += "|---|---|---:|---:|---:|---:|---:|---|\n";
    for (const CalibrationBucket& b : buckets) {
        std::string band = "-";
        if (b.hasBand) {
            if (b.bandLow <= -1.f)
                band = fmt::format("< {:.2f}", b.bandHigh);
            else if (b.bandHigh >= 1.f)
                band = fmt::format("> {:.2f}", b.bandLow);
            else
                band = fmt::format("{:.2f} - {:.2f}", b.bandLow, b.bandHigh);
        }
        if (b.count == 0) {
            out += fmt::format("| {} | {} | 0 | - | - | - | - | - |\n", b.label, band);
            continue;
        }
        out += fmt::format("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {} |\n", b.label,
                           band, b.count, b.mean, b.p5, b.median, b.p95,
                           b.hasBand ? (b.meanInBand() ? "yes" : "NO") : "-");
    }
    return out;
}

CalibrationReport measureCalibration(const Encoder& encoder,
                                     const std::vector<CalibrationSample>& samples,
                                     const std::string& targetCategory,
                                     const CalibrationOptions& options) {
    CalibrationAccumulator acc(encoder, targetCategory, options);
    for (size_t i = 0; i < samples.size(); ++i)
        acc.add(samples[i].input, samples[i].grid, "calibration sample " + std::to_string(i));
    return acc.report();
}

}  // namespace proreff
