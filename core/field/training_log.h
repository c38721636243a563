#pragma once
// The JSON-lines log of a training run (M.log.jsonl beside the model M.safetensors), one record a
// line, every record with "kind", "step" (optimiser steps so far), "epoch" (fractional) and
// "triplets" (seen so far):
//   "train"  "train_loss": the mean loss of the last log-every steps;
//   "val"    "val_loss" (with g, augmented like training), "val_loss_shuffled" (the same with
//            each viewpoint's queries permuted: equal to val_loss for a field that ignores its
//            query) and "val_loss_world" (the field alone at the raw world-frame offsets), null
//            without val viewpoints; val viewpoints have --val-points points (default 200)
//            whatever --points is;
//   "epoch"  at an epoch end: "train_loss" (the epoch's mean), "train_seconds",
//            "triplets_per_s" and the last val record's losses (and "epoch" is the integer count).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace proreff {

struct TrainingLogRecord {
    std::string kind;
    long step = 0;
    double epoch = 0, triplets = 0;
    std::optional<double> trainLoss, valLoss, valLossWorld, valLossShuffled;
};

/// Appends one record and fsyncs (a cut write is undone). Throws DataError naming the log when it
/// cannot.
void appendTrainingLog(const std::filesystem::path& log, const nlohmann::json& record);

/// Replaces the log with this one record (a fresh run), atomically. Throws DataError naming it.
void replaceTrainingLog(const std::filesystem::path& log, const nlohmann::json& record);

/// Keeps the records whose "step" is <= `step` (a resumed run rewrites what follows); a cut or
/// unreadable line is dropped. Atomic (temp file + rename). A missing log stays missing.
void truncateTrainingLog(const std::filesystem::path& log, long step);

/// The records in file order. A cut last line (a run killed while writing) is skipped with
/// `*cutLastLine` set; any other unreadable line throws DataError naming the file and line.
std::vector<TrainingLogRecord> readTrainingLog(const std::filesystem::path& log,
                                               bool* cutLastLine = nullptr);

}  // namespace proreff
