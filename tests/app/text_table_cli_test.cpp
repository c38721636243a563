// proreff text-table on the tiny world: the stand-ins write their table for every category of
// the world, a user's table is imported after its width is checked against the role's cloud, and
// a bad table is refused naming its file (issue 22, item 2).
#include <gtest/gtest.h>

#include "core/features/text_table.h"
#include "core/io/safetensors.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

TEST(TextTableCli, StandInImportAndList) {
    TempDir dir("text_table");
    const fs::path data = dir.path / "data";
    makeTinyWorld(data, dir.path, "--encoder synth-dino");
    if (HasFatalFailure()) return;
    const CliResult s = runCli("text-table stand-in --data " + quoted(data), dir.path);
    ASSERT_EQ(s.exitCode, 0) << s.err;
    const TextTable dino = readTextTable(textTablePath(data, "dino"), 768);
    EXPECT_EQ(dino.encoder, "synth-dino");
    EXPECT_GT(dino.names.size(), 10u);
    EXPECT_NO_THROW(dino.query("kettle"));

    // A user's table of the right width (768, the dino cloud's) and one of the wrong width.
    const auto userTable = [&](const std::string& name, size_t dim, float scale) {
        std::vector<float> v(2 * dim, 0.f);
        v[0] = scale;
        v[dim + 1] = 1.f;
        const fs::path f = dir.path / name;
        writeSafeTensors(f, {namedTensor("embeddings", {2, dim}, v)},
                         {{"names", R"(["kettle","cup"])"}});
        return f;
    };
    const CliResult narrow =
        runCli("text-table import " + quoted(userTable("narrow.safetensors", 512, 1.f)) +
                   " --data " + quoted(data) + " --role dino",
               dir.path);
    EXPECT_EQ(narrow.exitCode, 1);
    EXPECT_NE(narrow.err.find("narrow.safetensors: its embeddings are 512 wide, the role's "
                              "cloud is 768 wide"),
              std::string::npos)
        << narrow.err;
    const CliResult long_ =
        runCli("text-table import " + quoted(userTable("long.safetensors", 768, 3.f)) + " --data " +
                   quoted(data) + " --role dino",
               dir.path);
    EXPECT_EQ(long_.exitCode, 1);
    EXPECT_NE(long_.err.find("row 0 ('kettle') has norm 3.0000"), std::string::npos) << long_.err;
    EXPECT_EQ(readTextTable(textTablePath(data, "dino")).names, dino.names) << "kept";

    const CliResult ok =
        runCli("text-table import " + quoted(userTable("user.safetensors", 768, 1.f)) + " --data " +
                   quoted(data) + " --role dino --encoder 'my DINOv2 + Talk2DINO'",
               dir.path);
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    const CliResult list = runCli("text-table list --data " + quoted(data), dir.path);
    EXPECT_EQ(list.exitCode, 0) << list.err;
    EXPECT_NE(list.out.find("role dino, encoder my DINOv2 + Talk2DINO, 2 names, E=768"),
              std::string::npos)
        << list.out;
    // The table a verb is reading is never its own output.
    const CliResult self = runCli(
        "text-table import " + quoted(textTablePath(data, "dino")) + " --data " + quoted(data),
        dir.path);
    EXPECT_EQ(self.exitCode, 1);
    EXPECT_NE(self.err.find("would overwrite"), std::string::npos) << self.err;
}
