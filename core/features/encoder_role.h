#pragma once
// Encoder roles (DESIGN.md section 2): a feature cloud is stored and asked for by the role it
// fills, "dino" (the field's feature space) or "clip" (the CLIP baselines' space), not by the
// encoder that filled it. On SynthHouse data each role's default encoder is its stand-in; real
// data names its encoders, e.g. `extract --encoder dino=torchscript:dinov2.pt`. This file is the
// one place that maps roles to the stand-ins.
#include <string>
#include <vector>

namespace proreff {

inline constexpr const char* kDinoRole = "dino";
inline constexpr const char* kClipRole = "clip";

/// {"dino", "clip"}.
const std::vector<std::string>& encoderRoles();

/// The role a name asks for: "dino" for "dino" or "synth-dino", "clip" for "clip" or
/// "synth-clip"; "" for anything else (a TorchScript spec does not say its role).
std::string roleOf(const std::string& roleOrEncoder);

/// The stand-in that fills `role` on SynthHouse data: "synth-dino" / "synth-clip". Throws
/// UsageError for an unknown role.
std::string standInEncoder(const std::string& role);

/// True for the stand-ins' names.
bool isStandInEncoder(const std::string& encoder);

/// One `--encoder` of extract: the role to fill and the encoder spec that fills it.
struct EncoderChoice {
    std::string role;
    std::string spec;
};

/// Parses "ROLE=SPEC", a stand-in's name (its role implied) or a bare role (its stand-in).
/// Throws UsageError for an unknown role, an empty spec, or a spec with no role
/// ("torchscript:PATH" must be written "dino=torchscript:PATH").
EncoderChoice parseEncoderChoice(const std::string& arg);

/// What the clouds of `role` were stored as before roles ("synth-dino" for dino): read when the
/// role's own folder is missing.
std::string legacyFeatureFolder(const std::string& role);

/// The role names and the stand-ins' names (what a consumer's --encoder accepts).
std::vector<std::string> roleChoices();

}  // namespace proreff
