// A full disk (a small tmpfs mounted for the test; skipped where the machine does not allow
// mounting): train, search, extract and a human session fail with an error that names the file
// and the cause, exit 1, and keep what they had written before intact.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/features/feature_store.h"
#include "core/field/field_io.h"
#include "core/search/episode_io.h"
#include "core/search/human_session.h"
#include "core/world/data_folder.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// A tmpfs of `bytes` at `where` for the test's lifetime; mounted() is false where mounting is
/// not allowed (no root, a container without the capability).
class SmallDisk {
  public:
    SmallDisk(const fs::path& where, size_t bytes) : path_(where) {
        fs::create_directories(where);
        const std::string options = "size=" + std::to_string(bytes);
        mounted_ = ::mount("tmpfs", where.c_str(), "tmpfs", 0, options.c_str()) == 0;
        if (!mounted_) why_ = std::strerror(errno);
    }
    ~SmallDisk() {
        if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
    }
    bool mounted() const { return mounted_; }
    const std::string& why() const { return why_; }
    const fs::path& path() const { return path_; }
    /// Writes a filler file until the disk is full.
    void fill() const {
        const int fd = ::open((path_ / ".filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ASSERT_GE(fd, 0);
        std::vector<char> block(1 << 16, 'x');
        for (size_t size = block.size(); size > 0; size /= 2)
            while (::write(fd, block.data(), size) == ssize_t(size)) {
            }
        ::close(fd);
    }

  private:
    fs::path path_;
    bool mounted_ = false;
    std::string why_;
};

#define SKIP_WITHOUT(disk) \
    if (!(disk).mounted()) GTEST_SKIP() << "cannot mount a tmpfs here: " << (disk).why()

bool mentionsFullDisk(const std::string& err) {
    return err.find("No space left on device") != std::string::npos;
}

class DiskFull : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("disk_full");
        makeTinyWorld(dir_->path / "data", dir_->path);
    }
    static void TearDownTestSuite() { delete dir_; }
    static fs::path data() { return dir_->path / "data"; }
    static fs::path scratch() { return dir_->path; }
    static TempDir* dir_;
};

TempDir* DiskFull::dir_ = nullptr;

TEST_F(DiskFull, TrainKeepsItsLastCheckpoint) {
    const SmallDisk disk(scratch() / "train_disk", 64 << 20);
    SKIP_WITHOUT(disk);
    const fs::path model = disk.path() / "m.safetensors";
    const std::string args = "train --data " + quoted(data()) + " --val-points 24 --out " +
                             quoted(model) + " --points 24 --max-viewpoints 6 --seed 3";
    ASSERT_EQ(runCli(args + " --epochs 1", scratch()).exitCode, 0);
    const std::string modelBytes = slurpFile(model), ckptBytes = slurpFile(checkpointPath(model));
    const std::string log = slurpFile(trainingLogPath(model));
    disk.fill();
    const CliResult r = runCli(args + " --epochs 3 --resume", scratch());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(mentionsFullDisk(r.err)) << r.err;
    EXPECT_NE(r.err.find(disk.path().string()), std::string::npos) << r.err;
    EXPECT_EQ(slurpFile(model), modelBytes);
    EXPECT_EQ(slurpFile(checkpointPath(model)), ckptBytes);
    EXPECT_NO_THROW(loadCheckpoint(checkpointPath(model)));
    const std::string after = slurpFile(trainingLogPath(model));
    EXPECT_EQ(after.substr(0, log.size()), log) << "the log keeps its records";
    EXPECT_TRUE(after.empty() || after.back() == '\n') << "and ends in a whole line";
}

// Issue 26, finding 3: a fresh run (not a resume) on a full disk used to remove the previous
// run's log before failing; its first record now replaces the log in one atomic write.
TEST_F(DiskFull, AFreshTrainKeepsThePreviousLog) {
    const SmallDisk disk(scratch() / "fresh_train_disk", 64 << 20);
    SKIP_WITHOUT(disk);
    const fs::path model = disk.path() / "m.safetensors";
    const std::string args = "train --data " + quoted(data()) + " --val-points 24 --out " +
                             quoted(model) + " --points 24 --max-viewpoints 6 --epochs 1";
    ASSERT_EQ(runCli(args + " --seed 3", scratch()).exitCode, 0);
    const std::string log = slurpFile(trainingLogPath(model)), modelBytes = slurpFile(model);
    ASSERT_FALSE(log.empty());
    disk.fill();
    const CliResult r = runCli(args + " --seed 4", scratch());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(mentionsFullDisk(r.err)) << r.err;
    EXPECT_EQ(slurpFile(trainingLogPath(model)), log) << "the previous run's log is kept";
    EXPECT_EQ(slurpFile(model), modelBytes);
}

// Issue 26, finding 3: PCL's writer reports no short write; the cloud is read back before it
// replaces the previous file.
TEST_F(DiskFull, ExportCloudKeepsThePreviousFile) {
    const SmallDisk disk(scratch() / "cloud_disk", 8 << 20);
    SKIP_WITHOUT(disk);
    const fs::path ply = disk.path() / "c.ply";
    const std::string args = "export-cloud --data " + quoted(data()) + " --out " + quoted(ply);
    ASSERT_EQ(runCli(args, scratch()).exitCode, 0);
    const std::string before = slurpFile(ply);
    ASSERT_GT(before.size(), 1000u);
    disk.fill();
    const CliResult r = runCli(args + " --query kettle", scratch());
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("c.ply"), std::string::npos) << r.err;
    EXPECT_EQ(slurpFile(ply), before) << "the previous cloud file is intact";
    for (const auto& e : fs::directory_iterator(disk.path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(DiskFull, SearchKeepsItsEpisodes) {
    const SmallDisk disk(scratch() / "search_disk", 8 << 20);
    SKIP_WITHOUT(disk);
    makeTinyChallenges(data(), scratch() / "c.json", scratch());
    const fs::path runs = disk.path() / "runs";
    const std::string args = "search --data " + quoted(data()) + " --challenges " +
                             quoted(scratch() / "c.json") + " --agents bfs,qf-dino --out " +
                             quoted(runs);
    ASSERT_EQ(runCli(args + " --seed 3", scratch()).exitCode, 0);
    const std::string episodes = slurpFile(runs / "episodes.jsonl");
    const size_t count = readEpisodeFile(runs / "episodes.jsonl").episodes.size();
    ASSERT_GT(count, 0u);
    disk.fill();
    const CliResult r = runCli(args + " --seeds 3,4", scratch());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(mentionsFullDisk(r.err)) << r.err;
    EXPECT_NE(r.err.find("episodes.jsonl"), std::string::npos) << r.err;
    const std::string after = slurpFile(runs / "episodes.jsonl");
    EXPECT_EQ(after.substr(0, episodes.size()), episodes) << "every episode is kept";
    const EpisodeFile read = readEpisodeFile(runs / "episodes.jsonl");
    EXPECT_FALSE(read.badLastLine) << "no partial line: " << read.lastLineProblem;
    EXPECT_GE(read.episodes.size(), count);
}

TEST_F(DiskFull, ExtractKeepsThePreviousClouds) {
    const SmallDisk disk(scratch() / "extract_disk", 320 << 20);  // the tiny world is ~212 MB
    SKIP_WITHOUT(disk);
    const fs::path root = disk.path() / "data";
    fs::copy(data(), root, fs::copy_options::recursive);
    const DataFolder folder = openDataFolder(root);
    std::vector<std::vector<uint16_t>> before;
    for (const std::string& scan : folder.scans) {
        const StoredFeatureCloud cloud(featureDir(root, scan, "synth-dino"));
        before.emplace_back(cloud.embeddings().begin(), cloud.embeddings().end());
    }
    disk.fill();
    const CliResult r =
        runCli("extract --force --encoder synth-dino --grid 8 --data " + quoted(root), scratch());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_TRUE(mentionsFullDisk(r.err)) << r.err;
    for (size_t k = 0; k < folder.scans.size(); ++k) {
        const fs::path dir = featureDir(root, folder.scans[k], "synth-dino");
        const StoredFeatureCloud cloud(dir);
        EXPECT_EQ(std::vector<uint16_t>(cloud.embeddings().begin(), cloud.embeddings().end()),
                  before[k])
            << dir;
        EXPECT_FALSE(fs::exists(dir.string() + ".partial")) << dir;
    }
}

TEST_F(DiskFull, AHumanSessionKeepsEveryWrittenAction) {
    const SmallDisk disk(scratch() / "human_disk", 1 << 20);
    SKIP_WITHOUT(disk);
    makeTinyChallenges(data(), scratch() / "h.json", scratch());
    const fs::path sessions = disk.path() / "sessions", script = scratch() / "h.script";
    const std::string args = "view --human --data " + quoted(data()) + " --challenges " +
                             quoted(scratch() / "h.json") + " --participant p --sessions " +
                             quoted(sessions) + " --count 2 --seed 1 --size 320x240 --script " +
                             quoted(script);
    std::ofstream(script) << "begin-study\nlook 60 0\n";
    ASSERT_EQ(runCli(args, scratch()).exitCode, 0);
    const fs::path session = sessions / "p.jsonl";
    const std::string written = slurpFile(session);
    ASSERT_FALSE(written.empty());
    disk.fill();
    {
        // Moves until the disk refuses one (the session file's last page may hold a few).
        std::ofstream out(script);
        for (int i = 0; i < 80; ++i) out << "move-neighbour 0\n";
    }
    const CliResult r = runCli(args, scratch());
    EXPECT_NE(r.exitCode, 0) << r.err;
    EXPECT_TRUE(mentionsFullDisk(r.err)) << r.err;
    EXPECT_NE(r.err.find("p.jsonl"), std::string::npos) << r.err;
    const std::string after = slurpFile(session);
    EXPECT_EQ(after.substr(0, written.size()), written) << "every action is kept";
    EXPECT_TRUE(after.back() == '\n') << "no partial line";
    EXPECT_NO_THROW(readHumanSession(session));
}

}  // namespace
