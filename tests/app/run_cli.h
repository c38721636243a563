#pragma once
// Helpers for tests that run the `proreff` binary: a fresh temporary folder and a command runner.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/field/field_io.h"

namespace proreff::test {

/// A fresh folder under the system temp dir, removed on destruction.
struct TempDir {
    std::filesystem::path path;
    explicit TempDir(const std::string& tag) {
        std::random_device rd;
        path = std::filesystem::temp_directory_path() /
               ("proreff_" + tag + "_" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

struct CliResult {
    int exitCode = -1;
    std::string out, err;
};

inline std::string slurpFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string quoted(const std::filesystem::path& p) {
    return "'" + p.string() + "'";
}

/// Runs `proreff ARGS` with stdout/stderr captured into files of `scratch`.
inline CliResult runCli(const std::string& args, const std::filesystem::path& scratch) {
    const auto out = scratch / "cli_stdout.txt", err = scratch / "cli_stderr.txt";
    const std::string command = quoted(PROREFF_BINARY) + " " + args + " > " + quoted(out) + " 2> " +
                                quoted(err) + " < /dev/null";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurpFile(out), slurpFile(err)};
}

/// Starts `proreff ARGS` (output to files of `scratch`) and returns its pid, for kill tests.
inline pid_t spawnCli(const std::string& args, const std::filesystem::path& scratch) {
    const std::string command = "exec " + quoted(PROREFF_BINARY) + " " + args + " > " +
                                quoted(scratch / "spawn_stdout.txt") + " 2> " +
                                quoted(scratch / "spawn_stderr.txt") + " < /dev/null";
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

/// Held by a test that drives a window with xdotool: the keyboard focus is one per display, so
/// two such tests (ctest -j) must not interleave. Blocks until the display is free.
class DisplayLock {
  public:
    DisplayLock() {
        fd_ = ::open((std::filesystem::temp_directory_path() / "proreff_xdotool.lock").c_str(),
                     O_CREAT | O_RDWR, 0666);
        if (fd_ >= 0) ::flock(fd_, LOCK_EX);
    }
    ~DisplayLock() {
        if (fd_ >= 0) ::close(fd_);
    }
    DisplayLock(const DisplayLock&) = delete;
    DisplayLock& operator=(const DisplayLock&) = delete;

  private:
    int fd_ = -1;
};

/// Focuses the window of process `pid` (searched by its _NET_WM_PID, so another test's studio
/// is never the one driven); false when none appears.
inline bool focusWindowOf(pid_t pid) {
    // (--all with a name: with --pid alone xdotool reads the next word as the name pattern)
    const std::string command = "xdotool search --sync --onlyvisible --all --pid " +
                                std::to_string(pid) +
                                " --name \"ProReFF Studio\" windowfocus --sync > /dev/null 2>&1";
    return std::system(command.c_str()) == 0;
}

/// SIGKILLs `pid` after `ms` milliseconds unless it ended first; true when it was killed
/// (false: it exited by itself, with `*exitCode`).
inline bool killAfter(pid_t pid, int ms, int* exitCode = nullptr) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
        if (waitpid(pid, &status, WNOHANG) == pid) {
            if (exitCode) *exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) {  // it ended between the last poll and the signal
        if (exitCode) *exitCode = WEXITSTATUS(status);
        return false;
    }
    return true;
}

/// Kills a kill-sweep test makes: PROREFF_KILLS when set to a positive number (the soak of
/// scripts/kill_sweep.sh), else `fallback`.
inline int killSweepCount(int fallback) {
    const char* env = std::getenv("PROREFF_KILLS");
    const int n = env ? std::atoi(env) : 0;
    return n > 0 ? n : fallback;
}

/// The tiny SynthHouse world the CLI tests share (seed 5, 160 x 128 images, feature clouds at
/// grid 8), generated into `data`; `extractArgs` is appended to extract (e.g. "--encoder
/// synth-dino"). Fails the calling test on an error.
inline void makeTinyWorld(const std::filesystem::path& data, const std::filesystem::path& scratch,
                          const std::string& extractArgs = "") {
    const CliResult g = runCli(
        "generate --preset tiny --seed 5 --width 160 --height 128 --out " + quoted(data), scratch);
    ASSERT_EQ(g.exitCode, 0) << g.err;
    const CliResult e =
        runCli("extract --data " + quoted(data) + " --grid 8 " + extractArgs, scratch);
    ASSERT_EQ(e.exitCode, 0) << e.err;
}

/// `proreff challenges` on the tiny world's test split (seed 2) into `out`.
inline void makeTinyChallenges(const std::filesystem::path& data, const std::filesystem::path& out,
                               const std::filesystem::path& scratch) {
    const CliResult r =
        runCli("challenges --data " + quoted(data) + " --split test --seed 2 --out " + quoted(out),
               scratch);
    ASSERT_EQ(r.exitCode, 0) << r.err;
}

/// A random-weight synth-dino field (E = 768, seed 3) written to `file`.
inline void writeRandomField(const std::filesystem::path& file, uint32_t seed = 3) {
    FieldFileInfo info;
    info.encoder = "synth-dino";
    saveField(file, FieldModel(768, seed), nullptr, info);
}

}  // namespace proreff::test
