// Outputs that would destroy inputs (core/io/output_guard.h): the same file (also through a
// symbolic link or ".."), a folder holding an input, an existing file of an input tree; a new
// file in an input tree and unrelated paths are fine.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "core/io/output_guard.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

TEST(OutputGuard, RefusesWhatWouldDestroyAnInput) {
    TempDir dir;
    const fs::path session = dir.path() / "sess" / "P1.jsonl";
    fs::create_directories(session.parent_path());
    std::ofstream(session) << "{}\n";
    const fs::path data = dir.path() / "data";
    fs::create_directories(data / "scanA");
    std::ofstream(data / "scanA" / "x.npy") << "x";
    fs::create_symlink(session, dir.path() / "link.jsonl");
    const GuardedInputs in{{session}, {data / "scanA"}};

    const auto message = [&](const fs::path& out) -> std::string {
        try {
            refuseOverwritingInputs(out, "--out", in);
        } catch (const UsageError& e) {
            return e.what();
        }
        return {};
    };
    EXPECT_NE(message(session).find("would overwrite the input"), std::string::npos);
    EXPECT_NE(message(session).find("--out"), std::string::npos);
    EXPECT_FALSE(message(dir.path() / "sess" / ".." / "sess" / "P1.jsonl").empty());
    EXPECT_FALSE(message(dir.path() / "link.jsonl").empty());
    EXPECT_NE(message(dir.path() / "sess").find("folder holding the input"), std::string::npos);
    EXPECT_NE(message(data / "scanA" / "x.npy").find("a file of the input folder"),
              std::string::npos);
    EXPECT_NE(message(data).find("the input folder"), std::string::npos);
    EXPECT_TRUE(message(data / "scanA" / "new.json").empty());  // a new file is fine
    EXPECT_TRUE(message(dir.path() / "sess" / "P1_episodes.jsonl").empty());
    EXPECT_TRUE(message(dir.path() / "elsewhere.json").empty());
}
