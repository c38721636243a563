// The spec "torchscript:PATH" hook, kept apart from the LibTorch translation unit (no torch
// headers).
#include <mutex>

#include "core/errors.h"
#include "core/torch/torchscript_encoder.h"

#if __has_include("core/features/encoder_factory.h")
#include "core/features/encoder_factory.h"
#define PROREFF_HAS_ENCODER_FACTORY 1
#endif

namespace proreff {

std::unique_ptr<Encoder> makeTorchScriptEncoder(const std::string& path, int grid) {
    if (path.empty()) throw UsageError("torchscript:PATH needs the path of a TorchScript module");
    TorchScriptEncoderOptions options;
    if (grid > 0) options.grid = grid;
    options.patchSize = 0;
    return loadTorchScriptEncoder(path, options);
}

void registerTorchScriptEncoder() {
#ifdef PROREFF_HAS_ENCODER_FACTORY
    static std::once_flag once;
    std::call_once(once, [] {
        registerTorchScriptFactory(
            [](const std::string& path, int grid) { return makeTorchScriptEncoder(path, grid); });
    });
#endif
}

}  // namespace proreff
