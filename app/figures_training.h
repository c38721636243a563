#pragma once
// The loss-curve figure of `proreff figures --loss LOG...`: the train loss (the log's "train"
// records) and the validation loss (its "val" and "epoch" records) of each training log against
// the triplets seen, one series per log, named by the model's file name.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/field/training_log.h"

namespace proreff::app {

struct NamedTrainingLog {
    std::string name;
    std::vector<TrainingLogRecord> records;
};

/// Two panels side by side and a legend. Throws UsageError when no log has a train record.
cv::Mat lossCurveFigure(const std::vector<NamedTrainingLog>& logs);

/// Markdown: one row per log, its validation loss at every triplet count where any log has one
/// (rounded to a round step, about a fifth of the longest run; blank where that log has none),
/// then its last train-window loss.
std::string lossTable(const std::vector<NamedTrainingLog>& logs);

/// Reads the logs (DataError naming a bad one; a cut last line is skipped with a warning),
/// writes loss_curves.png and loss_curves.md (lossTable) into outDir and returns the PNG's path.
std::filesystem::path writeLossCurveFigure(const std::vector<std::filesystem::path>& logs,
                                           const std::filesystem::path& outDir);

}  // namespace proreff::app
