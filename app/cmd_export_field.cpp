// proreff export-field: rewrites a trained field, e.g. as float16 for shipping, stamped with the
// world and encoder it belongs to.
#include <fmt/core.h>

#include <filesystem>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/errors.h"
#include "core/field/field_io.h"
#include "core/io/output_policy.h"
#include "core/synthhouse/field_provenance.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
    fs::path in, out, data;
    std::string dtype = "f16";
    bool noAlign = false;
};

void run(const ExportOptions& o) {
    declareInputFile(o.in, "the input field");
    declareInputTree(o.data, "the data folder");
    claimOutput(o.out, "--out");
    LoadedField m = loadField(o.in);
    if (!o.data.empty()) {
        const std::string trainedOn = m.info.training.data;
        if (!trainedOn.empty() && fs::exists(trainedOn) && !fs::equivalent(trainedOn, o.data)) {
            throw UsageError(fmt::format("{} was trained on {}, not on --data {}", o.in.string(),
                                         trainedOn, o.data.string()));
        }
        stampFieldProvenance(m.info, o.data);
    }
    // A shipped file names what it was trained on, never a folder of the training machine.
    if (!m.info.training.data.empty())
        m.info.training.data = !m.info.world.empty()
                                   ? m.info.world
                                   : fs::path(m.info.training.data).filename().string();
    const AlignModel* align = (m.align && !o.noAlign) ? &*m.align : nullptr;
    saveField(o.out, m.field, align, m.info,
              o.dtype == "f16" ? TensorDType::F16 : TensorDType::F32);
    fmt::print("{} -> {} ({}, {}{}), {:.2f} MiB\n", o.in.string(), o.out.string(), o.dtype,
               align ? "field + alignment network" : "field only",
               m.info.world.empty() ? "" : ", world " + m.info.world,
               double(fs::file_size(o.out)) / (1 << 20));
}

void setup(CLI::App& root) {
    auto o = std::make_shared<ExportOptions>();
    auto* cmd = root.add_subcommand("export-field",
                                    "Rewrite a trained field (float16 for shipping, provenance)");
    cmd->add_option("model", o->in, "Trained field (.safetensors)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", o->out, "Output field (.safetensors)")->required();
    addChoice(*cmd, "--dtype", o->dtype, {"f16", "f32"}, "Weight storage: f16 (default) or f32");
    cmd->add_option("--data", o->data,
                    "The data folder it was trained on: stamps its world and encoder fingerprints")
        ->check(CLI::ExistingDirectory);
    cmd->add_flag("--no-align", o->noAlign, "Drop the alignment network (the field alone)");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(export_field, setup);
}  // namespace proreff::app
