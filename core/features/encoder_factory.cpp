#include "core/features/encoder_factory.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/errors.h"

namespace proreff {

namespace {

constexpr const char* kTorchPrefix = "torchscript:";

TorchScriptFactory& torchFactory() {
    static TorchScriptFactory factory;
    return factory;
}

}  // namespace

void registerTorchScriptFactory(TorchScriptFactory factory) {
    torchFactory() = std::move(factory);
}

std::vector<std::string> knownEncoderSpecs() {
    return {"synth-dino", "synth-clip", std::string(kTorchPrefix) + "PATH"};
}

std::unique_ptr<Encoder> createEncoder(const std::string& spec, const EncoderOptions& options) {
    if (options.gridRows < 0 || options.gridCols < 0)
        throw UsageError(fmt::format("encoder grid must be positive, got {}x{}", options.gridCols,
                                     options.gridRows));
    if (spec.rfind(kTorchPrefix, 0) == 0) {
        const std::string path = spec.substr(std::char_traits<char>::length(kTorchPrefix));
        if (path.empty()) throw UsageError("torchscript encoder needs a path: torchscript:PATH");
        if (options.gridRows != options.gridCols)
            throw UsageError(fmt::format("a torchscript encoder's grid is square, got {}x{}",
                                         options.gridCols, options.gridRows));
        if (!torchFactory()) throw UsageError("torchscript encoder not built");
        return torchFactory()(path, options.gridRows);
    }
    SynthEncoderConfig config;
    if (spec == "synth-dino")
        config = SynthEncoderConfig::dino();
    else if (spec == "synth-clip")
        config = SynthEncoderConfig::clip();
    else
        throw UsageError(fmt::format("unknown encoder '{}'; known: {}", spec,
                                     fmt::join(knownEncoderSpecs(), ", ")));
    if (options.gridRows) config.rows = options.gridRows;
    if (options.gridCols) config.cols = options.gridCols;
    config.applyKnobs(options.knobs);
    config.distractorCategories = options.distractorCategories;
    if (config.distractorRate > 0 && config.distractorCategories.empty())
        throw UsageError(spec + ": a distractor rate needs distractor categories");
    return std::make_unique<SynthEncoder>(std::move(config), options.categoryRooms);
}

}  // namespace proreff
