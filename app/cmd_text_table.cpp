// proreff text-table: the text side of an encoder role (core/features/text_table.h). `import`
// checks a table a user made for a real encoder and stores it as DATA/text/<role>.safetensors;
// `stand-in` writes the SynthHouse stand-in's table for every object category of the world;
// `list` says what a table holds.
#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/data/data_profile.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/feature_store.h"
#include "core/features/text_table.h"
#include "core/io/output_policy.h"
#include "core/world/building.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    fs::path file, data;
    std::string role = "dino", encoder;
};

/// The width of the role's clouds in `data` (core/features/feature_store.h featureDir), 0 when
/// the data holds none yet.
int roleCloudDim(const fs::path& data, const std::string& role) {
    for (const std::string& scan : openDataFolder(data).scans) {
        const fs::path meta = featureDir(data, scan, role) / "meta.json";
        if (fs::exists(meta)) return readFeatureMeta(meta).dim;
    }
    return 0;
}

void describe(const TextTable& t) {
    fmt::print("{}: role {}, encoder {}, {} names, E={}\n  {}\n", t.source.string(),
               t.role.empty() ? "?" : t.role, t.encoder.empty() ? "not recorded" : t.encoder,
               t.names.size(), t.dim(), fmt::join(t.names, ", "));
}

void runImport(const Options& o) {
    declareInputFile(o.file, "the table");
    declareInputTree(o.data, "the data folder");
    const fs::path out = textTablePath(o.data, o.role);
    declareOwnedOutput(out);
    const int dim = roleCloudDim(o.data, o.role);
    TextTable t = readTextTable(o.file, dim);
    t.role = o.role;
    if (!o.encoder.empty()) t.encoder = o.encoder;
    writeTextTable(out, t);
    t.source = out;
    describe(t);
    if (dim == 0)
        fmt::print("note: {} holds no {} cloud yet; its width is checked when one is extracted\n",
                   o.data.string(), o.role);
}

void runStandIn(const Options& o) {
    declareInputTree(o.data, "the data folder");
    const fs::path out = textTablePath(o.data, o.role);
    declareOwnedOutput(out);
    const auto encoder = DataProfile(o.data).encoder(standInEncoder(o.role));
    std::set<std::string> names;
    for (const std::string& scan : openDataFolder(o.data).scans)
        for (const HouseCategory& c : loadBuilding(o.data, scan).house.categories)
            if (!c.name.empty()) names.insert(c.name);
    if (names.empty())
        throw DataError(o.data.string(), "no object category in any .house: nothing to embed");
    TextTable t;
    t.role = o.role;
    t.encoder = encoder->name();
    t.names.assign(names.begin(), names.end());
    t.embeddings.resize(Eigen::Index(t.names.size()), encoder->dim());
    for (size_t i = 0; i < t.names.size(); ++i)
        t.embeddings.row(Eigen::Index(i)) = encoder->encodeText(t.names[i]).transpose();
    writeTextTable(out, t);
    t.source = out;
    describe(t);
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand("text-table",
                                    "The text side of an encoder role: import, "
                                    "stand-in, list");
    cmd->require_subcommand(1);
    auto* imp = cmd->add_subcommand(
        "import",
        "Check a table made for a real encoder and store it as DATA/text/ROLE.safetensors");
    imp->add_option("file", o->file, "safetensors: \"embeddings\" [N, E], metadata \"names\"")
        ->required()
        ->check(CLI::ExistingFile);
    imp->add_option("--data", o->data, "Data folder")->required()->check(CLI::ExistingDirectory);
    addChoice(*imp, "--role", o->role, encoderRoles(), "Encoder role (default dino)");
    imp->add_option("--encoder", o->encoder, "What made the table (recorded)");
    imp->callback([o] { runImport(*o); });

    auto* stand = cmd->add_subcommand(
        "stand-in", "Write the SynthHouse stand-in's table for every object category of DATA");
    stand->add_option("--data", o->data, "Data folder")->required()->check(CLI::ExistingDirectory);
    addChoice(*stand, "--role", o->role, encoderRoles(), "Encoder role (default dino)");
    stand->callback([o] { runStandIn(*o); });

    auto* list = cmd->add_subcommand("list", "What a table holds (a file, or --data with --role)");
    list->add_option("file", o->file, "A table file")->check(CLI::ExistingFile);
    list->add_option("--data", o->data, "Data folder")->check(CLI::ExistingDirectory);
    addChoice(*list, "--role", o->role, encoderRoles(), "Encoder role (default dino)");
    list->callback([o] {
        if (o->file.empty() && o->data.empty())
            throw UsageError("text-table list: give a table file or --data");
        describe(readTextTable(o->file.empty() ? textTablePath(o->data, o->role) : o->file));
    });
}

}  // namespace
PROREFF_VERB(text_table, setup);
}  // namespace proreff::app
