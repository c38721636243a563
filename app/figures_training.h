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

/// Reads the logs (DataError naming a bad one; a cut last line is skipped with a warning),
/// writes loss_curves.png into outDir and returns its path.
std::filesystem::path writeLossCurveFigure(const std::vector<std::filesystem::path>& logs,
                                           const std::filesystem::path& outDir);

}  // namespace proreff::app
