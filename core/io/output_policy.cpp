#include "core/io/output_policy.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "core/errors.h"

namespace proreff {
namespace fs = std::filesystem;

namespace {

struct Named {
    fs::path path;  ///< resolved
    std::string what;
};

struct Output {
    fs::path path;     ///< resolved; a file or a folder
    std::string flag;  ///< the option that named it; empty for an owned output
};

struct PolicyState {
    bool armed = false;
    std::vector<Named> inputFiles, inputTrees;
    std::vector<Output> outputs;
};

std::mutex policyMutex;
PolicyState policy;
std::vector<PolicyState> saved;  ///< the states of enclosing scopes

fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::absolute(p).lexically_normal() : r;
}

/// Whether `inner` is `outer` or lies below it (both resolved).
bool within(const fs::path& inner, const fs::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
        if (o->empty()) continue;  // a trailing separator
        if (i == inner.end() || *i != *o) return false;
    }
    return true;
}

bool insideOutputs(const fs::path& r) {
    for (const Output& o : policy.outputs)
        if (within(r, o.path)) return true;
    return false;
}

/// The input a write of `r` would touch ("" when none): `tree` also counts inputs inside `r`.
std::string touchedInput(const fs::path& r, bool tree) {
    for (const Named& f : policy.inputFiles) {
        if (r == f.path) return f.what + " " + f.path.string();
        if (tree && within(f.path, r)) return f.what + " " + f.path.string() + " inside it";
    }
    for (const Named& t : policy.inputTrees) {
        if (within(r, t.path) && !insideOutputs(r)) return t.what + " " + t.path.string();
        if (tree && within(t.path, r)) return t.what + " " + t.path.string() + " inside it";
    }
    return {};
}

/// An input declared after an output was claimed: the claim must still hold.
void refuseClaimsOver(const fs::path& input, const std::string& what, bool tree) {
    for (const Output& o : policy.outputs) {
        if (o.flag.empty()) continue;
        if (within(input, o.path) || (tree && within(o.path, input)))
            throw UsageError(o.flag + " " + o.path.string() + " would overwrite " + what + " " +
                             input.string() + "; choose an output outside the verb's inputs");
    }
}

/// The data folder (a folder holding scans.txt and connectivity/) that `r` lies inside, if any:
/// an output is never written into a world, whether or not the verb read it.
fs::path enclosingDataFolder(const fs::path& r) {
    std::error_code ec;
    for (fs::path d = r.parent_path(); !d.empty() && d != d.root_path(); d = d.parent_path())
        if (fs::is_regular_file(d / "scans.txt", ec) && fs::is_directory(d / "connectivity", ec))
            return d;
    return {};
}

void addUnique(std::vector<Named>& list, fs::path r, const std::string& what) {
    for (const Named& n : list)
        if (n.path == r) return;
    list.push_back({std::move(r), what});
}

}  // namespace

OutputPolicyScope::OutputPolicyScope() {
    std::lock_guard lock(policyMutex);
    saved.push_back(std::move(policy));
    policy = PolicyState{};
    policy.armed = true;
}

OutputPolicyScope::~OutputPolicyScope() {
    std::lock_guard lock(policyMutex);
    policy = std::move(saved.back());
    saved.pop_back();
}

bool outputPolicyArmed() {
    std::lock_guard lock(policyMutex);
    return policy.armed;
}

void declareInputFile(const fs::path& file, const std::string& what) {
    if (file.empty()) return;
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    fs::path r = resolved(file);
    refuseClaimsOver(r, what, /*tree=*/false);
    addUnique(policy.inputFiles, std::move(r), what);
}

void declareInputTree(const fs::path& dir, const std::string& what) {
    if (dir.empty()) return;
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    fs::path r = resolved(dir);
    refuseClaimsOver(r, what, /*tree=*/true);
    addUnique(policy.inputTrees, std::move(r), what);
}

void noteRead(const fs::path& file) {
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    const fs::path r = resolved(file);
    if (insideOutputs(r)) return;
    for (const Named& t : policy.inputTrees)
        if (within(r, t.path)) return;
    addUnique(policy.inputFiles, r, "the input");
}

void claimOutput(const fs::path& out, const std::string& flag) {
    if (out.empty()) return;
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    const fs::path r = resolved(out);
    const std::string hit = touchedInput(r, /*tree=*/true);
    if (!hit.empty())
        throw UsageError(flag + " " + out.string() + " would overwrite " + hit +
                         "; choose an output outside the verb's inputs");
    if (const fs::path world = enclosingDataFolder(r); !world.empty() && !insideOutputs(r))
        throw UsageError(flag + " " + out.string() + " lies inside the data folder " +
                         world.string() + "; write outputs outside a world");
    for (const Output& o : policy.outputs)
        if (!o.flag.empty() && o.path == r)
            throw UsageError(flag + " " + out.string() + " is also the output of " + o.flag +
                             "; give each output its own path");
    policy.outputs.push_back({r, flag});
}

void declareOwnedOutput(const fs::path& out) {
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    const fs::path r = resolved(out);
    for (const Named& f : policy.inputFiles)
        if (within(f.path, r))
            throw UsageError(out.string() + " would overwrite " + f.what + " " + f.path.string());
    policy.outputs.push_back({r, ""});
}

void checkWrite(const fs::path& file) {
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    const std::string hit = touchedInput(resolved(file), /*tree=*/false);
    if (!hit.empty())
        throw DataError(file.string(),
                        "refusing to write: it would overwrite " + hit + ", an input of this run");
}

void checkWriteTree(const fs::path& dir) {
    std::lock_guard lock(policyMutex);
    if (!policy.armed) return;
    const std::string hit = touchedInput(resolved(dir), /*tree=*/true);
    if (!hit.empty())
        throw DataError(dir.string(), "refusing to replace or remove this folder: it would touch " +
                                          hit + ", an input of this run");
}

void removeOutputFile(const fs::path& file) {
    checkWrite(file);
    std::error_code ec;
    fs::remove(file, ec);
    if (ec) throw DataError(file.string(), "cannot remove: " + ec.message());
}

bool recoverSwappedTree(const fs::path& dir) {
    const fs::path old = dir.string() + ".old";
    std::error_code ec;
    if (fs::exists(dir, ec) || !fs::exists(old, ec)) return false;
    checkWriteTree(dir);
    fs::rename(old, dir, ec);
    if (ec && fs::exists(dir)) return true;  // another process moved it first
    if (ec)
        throw DataError(dir.string(),
                        "the previous folder is in " + old.string() +
                            " (a replacement was cut) and cannot be moved back: " + ec.message());
    return true;
}

void swapTreeIntoPlace(const fs::path& staging, const fs::path& dir) {
    checkWriteTree(dir);
    checkWriteTree(staging);
    const int fd = ::open(staging.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        const int rc = ::syncfs(fd);
        ::close(fd);
        if (rc != 0)
            throw DataError(dir.string(), std::string("cannot flush the new folder to disk: ") +
                                              std::strerror(errno));
    }
    const fs::path old = dir.string() + ".old";
    std::error_code ec;
    fs::remove_all(old, ec);
    if (fs::exists(dir, ec)) {
        fs::rename(dir, old, ec);
        if (ec)
            throw DataError(dir.string(), "cannot move the previous folder aside: " + ec.message());
    }
    fs::rename(staging, dir, ec);
    if (ec) {
        std::error_code back;
        if (fs::exists(old, back)) fs::rename(old, dir, back);  // keep the previous folder
        throw DataError(dir.string(), "cannot move the new folder into place: " + ec.message());
    }
    fs::remove_all(old, ec);
}

void removeStaleTemporaries(const fs::path& file) {
    static std::mutex sweptMutex;
    static std::set<fs::path> swept;
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    {
        std::lock_guard lock(sweptMutex);
        if (!swept.insert(resolved(folder)).second) return;
    }
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const size_t at = name.rfind(".tmp-");
        if (at == std::string::npos) continue;
        const std::string rest = name.substr(at + 5);  // "<pid>-<n>"
        const size_t dash = rest.find('-');
        if (dash == 0 || dash == std::string::npos) continue;
        long pid = 0;
        try {
            size_t used = 0;
            pid = std::stol(rest.substr(0, dash), &used);
            if (used != dash) continue;
        } catch (const std::exception&) {
            continue;
        }
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive
        std::error_code rm;
        fs::remove(it->path(), rm);
    }
}

}  // namespace proreff
