#pragma once
// The command line run in-process: runCli (app/cli.h) in forked children, each in a fresh empty
// folder with its stderr in a file, so hundreds of invocations take seconds (no exec).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/cli.h"

namespace proreff::test {

/// What one forked `proreff ARGS` did.
struct ForkResult {
    int exitCode = -1;          ///< -1 when it did not exit (a signal, e.g. the 20 s alarm)
    int signal = 0;             ///< the signal that ended it, else 0
    std::string err;            ///< its stderr
    bool wroteNothing = false;  ///< its working folder was still empty at its end
};

/// A started child: its pid, working folder and stderr file.
struct ForkedCli {
    pid_t pid = -1;
    std::filesystem::path dir, errFile;
};

/// Where the children's folders go: /dev/shm when there is one (no disk), else the temp dir.
inline std::filesystem::path scratchRoot() {
    std::error_code ec;
    if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0)
        return "/dev/shm";
    return std::filesystem::temp_directory_path();
}

/// Forks a child that chdirs into a fresh empty folder, sends stderr to a file beside it (stdout
/// and stdin to /dev/null), arms alarm(20) and _exits with runCli({"proreff", args...}).
inline ForkedCli startCli(const std::vector<std::string>& args) {
    std::string pattern = (scratchRoot() / "proreff_cli_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    ForkedCli c;
    c.dir = pattern;
    c.errFile = pattern + ".stderr";
    std::cout.flush();
    std::cerr.flush();
    c.pid = fork();
    if (c.pid < 0) throw std::runtime_error("fork failed");
    if (c.pid == 0) {
        const int err = ::open(c.errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int null = ::open("/dev/null", O_RDWR);
        if (err < 0 || null < 0 || ::chdir(c.dir.c_str()) != 0) _exit(125);
        ::dup2(err, 2);
        ::dup2(null, 1);
        ::dup2(null, 0);
        alarm(20);
        std::vector<const char*> argv{"proreff"};
        for (const std::string& a : args) argv.push_back(a.c_str());
        argv.push_back(nullptr);
        _exit(app::runCli(int(argv.size()) - 1, argv.data(), std::cerr));
    }
    return c;
}

/// Waits for the child, reads what it left and removes its folder and stderr file.
inline ForkResult finishCli(const ForkedCli& c) {
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    ForkResult r;
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    std::ifstream in(c.errFile);
    std::stringstream s;
    s << in.rdbuf();
    r.err = s.str();
    std::error_code ec;
    r.wroteNothing = std::filesystem::is_empty(c.dir, ec) && !ec;
    std::filesystem::remove_all(c.dir, ec);
    std::filesystem::remove(c.errFile, ec);
    return r;
}

/// `proreff ARGS` in a forked child (startCli + finishCli).
inline ForkResult forkCli(const std::vector<std::string>& args) {
    return finishCli(startCli(args));
}

/// forkCli of every argument list, at most `parallel` children at a time (default: one per
/// core); results in order.
inline std::vector<ForkResult> forkCliAll(const std::vector<std::vector<std::string>>& runs,
                                          size_t parallel = 0) {
    if (parallel == 0) parallel = std::max(1u, std::thread::hardware_concurrency());
    std::vector<ForkResult> out(runs.size());
    std::vector<std::pair<size_t, ForkedCli>> running;
    for (size_t i = 0; i < runs.size() || !running.empty();) {
        if (i < runs.size() && running.size() < parallel) {
            running.emplace_back(i, startCli(runs[i]));
            ++i;
            continue;
        }
        out[running.front().first] = finishCli(running.front().second);
        running.erase(running.begin());
    }
    return out;
}

}  // namespace proreff::test
