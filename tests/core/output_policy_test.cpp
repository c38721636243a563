// The output policy (core/io/output_policy.h): outputs that would destroy inputs are refused at
// the option (UsageError naming it) and again at the writer (DataError naming the file), whatever
// the order in which inputs and outputs become known; a verb's own outputs inside its data folder
// are allowed; folders are swapped whole; a killed writer's temporaries are swept.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/file_bytes.h"
#include "core/io/json_lines.h"
#include "core/io/output_policy.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

std::string claimProblem(const fs::path& out, const std::string& flag = "--out") {
    try {
        claimOutput(out, flag);
    } catch (const UsageError& e) {
        return e.what();
    }
    return {};
}

std::string writeProblem(const fs::path& file) {
    try {
        writeFileAtomic(file, "new");
    } catch (const DataError& e) {
        return e.what();
    }
    return {};
}

struct PolicyWorld {
    TempDir dir;
    fs::path data = dir.path() / "data", model = dir.path() / "m.safetensors";
    PolicyWorld() {
        fs::create_directories(data / "scanA");
        std::ofstream(data / "scans.txt") << "scanA\n";
        std::ofstream(model) << "model";
    }
};

}  // namespace

TEST(OutputPolicy, UnarmedItRefusesNothing) {
    PolicyWorld w;
    ASSERT_FALSE(outputPolicyArmed());
    declareInputFile(w.model, "the model");
    EXPECT_TRUE(claimProblem(w.model).empty());
    EXPECT_TRUE(writeProblem(w.model).empty());
    EXPECT_EQ(readFileBytes(w.model), "new");
}

TEST(OutputPolicy, OptionsThatNameAnInputAreRefused) {
    PolicyWorld w;
    const OutputPolicyScope scope;
    declareInputTree(w.data, "the data folder");
    declareInputFile(w.model, "the model");
    fs::create_symlink(w.model, w.dir.path() / "link.safetensors");
    EXPECT_NE(claimProblem(w.model, "--screenshot").find("--screenshot"), std::string::npos);
    EXPECT_NE(claimProblem(w.model).find("the model"), std::string::npos);
    EXPECT_FALSE(claimProblem(w.dir.path() / "link.safetensors").empty());
    EXPECT_FALSE(claimProblem(w.data / ".." / "m.safetensors").empty());
    EXPECT_NE(claimProblem(w.data / "scans.txt").find("the data folder"), std::string::npos);
    EXPECT_FALSE(claimProblem(w.data / "runs").empty()) << "a new file inside the data folder";
    EXPECT_FALSE(claimProblem(w.dir.path()).empty()) << "a folder holding an input";
    EXPECT_TRUE(claimProblem(w.dir.path() / "out" / "a.json", "--json").empty());
    EXPECT_NE(claimProblem(w.dir.path() / "out" / "a.json", "--markdown").find("--json"),
              std::string::npos)
        << "two options naming one file";
}

TEST(OutputPolicy, AnInputDeclaredAfterTheClaimStillWins) {
    PolicyWorld w;
    const OutputPolicyScope scope;
    ASSERT_TRUE(claimProblem(w.model, "--screenshot").empty());
    try {
        declareInputFile(w.model, "the model");
        FAIL() << "the model was claimed as a screenshot";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--screenshot"), std::string::npos) << e.what();
    }
    ASSERT_TRUE(claimProblem(w.data / "runs").empty());
    EXPECT_THROW(declareInputTree(w.data, "the data folder"), UsageError);
}

TEST(OutputPolicy, WritersRefuseWhatTheVerbRead) {
    PolicyWorld w;
    const OutputPolicyScope scope;
    declareInputTree(w.data, "the data folder");
    (void)readFileBytes(w.model);  // read, never declared: the readers record it
    EXPECT_NE(writeProblem(w.model).find("refusing to write"), std::string::npos);
    EXPECT_EQ(readFileBytes(w.model), "model");
    EXPECT_NE(writeProblem(w.data / "scans.txt").find("the data folder"), std::string::npos);
    EXPECT_FALSE(writeProblem(w.data / "scanA" / "new.json").empty());
    EXPECT_THROW(DurableLineWriter(w.data / "log.jsonl"), DataError);
    EXPECT_THROW(removeOutputFile(w.data / "scans.txt"), DataError);
    EXPECT_TRUE(fs::exists(w.data / "scans.txt"));
    EXPECT_TRUE(writeProblem(w.dir.path() / "elsewhere.json").empty());
}

TEST(OutputPolicy, OwnedOutputsInsideTheDataFolderAndResumesAreAllowed) {
    PolicyWorld w;
    const OutputPolicyScope scope;
    declareInputTree(w.data, "the data folder");
    declareOwnedOutput(w.data / "scanA" / "features");
    EXPECT_TRUE(writeProblem(w.data / "scanA" / "features" / "dino" / "meta.json").empty());
    EXPECT_FALSE(writeProblem(w.data / "scanA" / "other.json").empty());
    // A run folder reads back what it wrote (a resume) and writes it again.
    const fs::path runs = w.dir.path() / "runs";
    ASSERT_TRUE(claimProblem(runs).empty());
    writeFileAtomic(runs / "run.json", "{}");
    (void)readFileBytes(runs / "run.json");
    EXPECT_TRUE(writeProblem(runs / "run.json").empty());
}

TEST(OutputPolicy, FolderSwapsAreCheckedAndKeepOneCompleteFolder) {
    PolicyWorld w;
    const fs::path dir = w.dir.path() / "world", staging = w.dir.path() / "world.partial";
    fs::create_directories(dir);
    std::ofstream(dir / "old.txt") << "old";
    fs::create_directories(staging);
    std::ofstream(staging / "new.txt") << "new";
    {
        const OutputPolicyScope scope;
        declareInputFile(dir / "old.txt", "an input");
        EXPECT_THROW(swapTreeIntoPlace(staging, dir), DataError);
        EXPECT_TRUE(fs::exists(dir / "old.txt"));
    }
    swapTreeIntoPlace(staging, dir);
    EXPECT_TRUE(fs::exists(dir / "new.txt"));
    EXPECT_FALSE(fs::exists(dir / "old.txt"));
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_FALSE(fs::exists(dir.string() + ".old"));
    // A kill between the two renames: the previous folder is moved back.
    fs::rename(dir, dir.string() + ".old");
    EXPECT_TRUE(recoverSwappedTree(dir));
    EXPECT_TRUE(fs::exists(dir / "new.txt"));
    EXPECT_FALSE(recoverSwappedTree(dir));
}

TEST(OutputPolicy, AKilledWritersTemporaryIsRemovedByTheNextWriter) {
    TempDir dir;
    const fs::path file = dir.path() / "m.ckpt.safetensors";
    // A child process leaves a temporary behind (killed before its rename) and exits.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        auto* w = new AtomicFileWriter(file);  // never destroyed: _exit keeps the file
        w->write("half", 4);
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    fs::path leftover;
    for (const auto& e : fs::directory_iterator(dir.path()))
        if (e.path().filename().string().starts_with(file.filename().string() + ".tmp-" +
                                                     std::to_string(child) + "-"))
            leftover = e.path();
    ASSERT_FALSE(leftover.empty()) << "the child left its temporary";
    const fs::path live = file.string() + ".tmp-" + std::to_string(::getppid()) + "-7";
    std::ofstream(live) << "a live process's temporary";
    writeFileAtomic(file, "whole");
    EXPECT_FALSE(fs::exists(leftover)) << "a dead writer's temporary is swept";
    EXPECT_TRUE(fs::exists(live)) << "a live process's temporary is kept";
    EXPECT_EQ(readFileBytes(file), "whole");
}
