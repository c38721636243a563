#include "core/io/output_guard.h"

#include "core/errors.h"

namespace proreff {
namespace fs = std::filesystem;

namespace {

fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
    return ec ? fs::absolute(p).lexically_normal() : r;
}

/// Whether `inner` is `outer` or lies below it.
bool within(const fs::path& inner, const fs::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
        if (o->empty()) continue;  // a trailing separator
        if (i == inner.end() || *i != *o) return false;
    }
    return true;
}

[[noreturn]] void refuse(const std::string& flag, const fs::path& out, const std::string& what,
                         const fs::path& input) {
    throw UsageError(flag + " " + out.string() + " would overwrite " + what + " " + input.string() +
                     "; choose another output path");
}

}  // namespace

void refuseOverwritingInputs(const fs::path& out, const std::string& flag,
                             const GuardedInputs& inputs) {
    const fs::path o = resolved(out);
    for (const fs::path& f : inputs.files) {
        if (f.empty()) continue;
        const fs::path r = resolved(f);
        if (o == r) refuse(flag, out, "the input", f);
        if (within(r, o)) refuse(flag, out, "the folder holding the input", f);
    }
    for (const fs::path& t : inputs.trees) {
        if (t.empty()) continue;
        const fs::path r = resolved(t);
        if (within(r, o)) refuse(flag, out, "the input folder", t);
        if (within(o, r) && fs::exists(o)) refuse(flag, out, "a file of the input folder", t);
    }
}

}  // namespace proreff
