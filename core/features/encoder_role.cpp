#include "core/features/encoder_role.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace proreff {

const std::vector<std::string>& encoderRoles() {
    static const std::vector<std::string> roles{kDinoRole, kClipRole};
    return roles;
}

std::string roleOf(const std::string& name) {
    if (name == kDinoRole || name == "synth-dino") return kDinoRole;
    if (name == kClipRole || name == "synth-clip") return kClipRole;
    return "";
}

std::string standInEncoder(const std::string& role) {
    if (role != kDinoRole && role != kClipRole)
        throw UsageError(fmt::format("unknown encoder role '{}'; roles: dino, clip", role));
    return "synth-" + role;
}

bool isStandInEncoder(const std::string& encoder) {
    const std::string role = roleOf(encoder);
    return !role.empty() && role != encoder;
}

EncoderChoice parseEncoderChoice(const std::string& arg) {
    const size_t eq = arg.find('=');
    if (eq == std::string::npos) {
        const std::string role = roleOf(arg);
        if (role.empty())
            throw UsageError(
                fmt::format("--encoder {}: say which role it fills, e.g. "
                            "dino={} (roles: dino, clip)",
                            arg, arg));
        return {role, standInEncoder(role)};
    }
    EncoderChoice c{arg.substr(0, eq), arg.substr(eq + 1)};
    if (c.role != kDinoRole && c.role != kClipRole)
        throw UsageError(
            fmt::format("--encoder {}: unknown role '{}'; roles: dino, clip", arg, c.role));
    if (c.spec.empty()) throw UsageError(fmt::format("--encoder {}: no encoder after '='", arg));
    const std::string implied = roleOf(c.spec);
    if (!implied.empty() && implied != c.role)
        throw UsageError(fmt::format("--encoder {}: {} is the {} stand-in, not the {} one", arg,
                                     c.spec, implied, c.role));
    if (c.spec == c.role) c.spec = standInEncoder(c.role);
    return c;
}

std::string legacyFeatureFolder(const std::string& role) {
    return standInEncoder(role);
}

std::vector<std::string> roleChoices() {
    return {kDinoRole, kClipRole, "synth-dino", "synth-clip"};
}

}  // namespace proreff
