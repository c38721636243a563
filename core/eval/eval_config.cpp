#include "core/eval/eval_config.h"

#include <array>
#include <utility>

namespace proreff {
namespace {

constexpr std::array<std::pair<EvalConfig, const char*>, 11> kNames{{
    {EvalConfig::Base, "base"},
    {EvalConfig::BaseSphere, "base-sphere"},
    {EvalConfig::Aligned, "aligned"},
    {EvalConfig::AlignedOriginal, "aligned-original"},
    {EvalConfig::AlignedSphere, "aligned-sphere"},
    {EvalConfig::AlignedShuffled, "aligned-shuffled"},
    {EvalConfig::Random, "random"},
    {EvalConfig::Mean, "mean"},
    {EvalConfig::TrainMean, "train-mean"},
    {EvalConfig::SceneSample, "scene-sample"},
    {EvalConfig::Empirical, "empirical"},
}};

}  // namespace

const char* evalConfigName(EvalConfig config) {
    for (const auto& [c, name] : kNames)
        if (c == config) return name;
    return "?";
}

std::optional<EvalConfig> evalConfigFromName(const std::string& name) {
    for (const auto& [c, n] : kNames)
        if (name == n) return c;
    return std::nullopt;
}

const std::vector<EvalConfig>& allEvalConfigs() {
    static const std::vector<EvalConfig> all = [] {
        std::vector<EvalConfig> v;
        for (const auto& [c, name] : kNames) v.push_back(c);
        return v;
    }();
    return all;
}

bool isPointwiseConfig(EvalConfig config) {
    return config == EvalConfig::Base || config == EvalConfig::Aligned ||
           config == EvalConfig::AlignedOriginal;
}

bool needsBaseModel(EvalConfig config) {
    return config == EvalConfig::Base || config == EvalConfig::BaseSphere;
}

bool needsAlignedModel(EvalConfig config) {
    return config == EvalConfig::Aligned || config == EvalConfig::AlignedOriginal ||
           config == EvalConfig::AlignedSphere || config == EvalConfig::AlignedShuffled;
}

}  // namespace proreff
