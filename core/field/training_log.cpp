#include "core/field/training_log.h"

#include <sstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/file_bytes.h"
#include "core/io/json_lines.h"

namespace proreff {
namespace fs = std::filesystem;

namespace {

std::optional<double> optionalNumber(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return std::nullopt;
    return it->get<double>();
}

}  // namespace

void appendTrainingLog(const fs::path& log, const nlohmann::json& record) {
    DurableLineWriter(log).append(record.dump());
}

void replaceTrainingLog(const fs::path& log, const nlohmann::json& record) {
    writeFileAtomic(log, record.dump() + "\n");
}

void truncateTrainingLog(const fs::path& log, long step) {
    if (!fs::exists(log)) return;
    std::istringstream in(readFileBytes(log));
    std::string kept, line;
    while (std::getline(in, line)) {
        try {
            const auto j = nlohmann::json::parse(line);
            if (j.value("step", 0L) <= step) kept += line + "\n";
        } catch (const nlohmann::json::exception&) {
        }
    }
    AtomicFileWriter w(log, false);
    w.write(kept.data(), kept.size());
    w.commit();
}

std::vector<TrainingLogRecord> readTrainingLog(const fs::path& log, bool* cutLastLine) {
    std::istringstream in(readFileBytes(log));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) lines.push_back(line);
    if (cutLastLine) *cutLastLine = false;
    std::vector<TrainingLogRecord> records;
    for (size_t i = 0; i < lines.size(); ++i) {
        try {
            const auto j = nlohmann::json::parse(lines[i]);
            TrainingLogRecord r;
            r.kind = j.at("kind").get<std::string>();
            r.step = j.at("step").get<long>();
            r.epoch = j.at("epoch").get<double>();
            r.triplets = j.at("triplets").get<double>();
            r.trainLoss = optionalNumber(j, "train_loss");
            r.valLoss = optionalNumber(j, "val_loss");
            r.valLossWorld = optionalNumber(j, "val_loss_world");
            r.valLossShuffled = optionalNumber(j, "val_loss_shuffled");
            records.push_back(std::move(r));
        } catch (const nlohmann::json::exception& e) {
            if (i + 1 == lines.size() && cutLastLine) {
                *cutLastLine = true;
                break;
            }
            throw DataError(log.string(), "line " + std::to_string(i + 1) +
                                              " is not a training-log record: " + e.what());
        }
    }
    return records;
}

}  // namespace proreff
