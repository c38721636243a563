#pragma once
// The stand-in encoders `synth-dino` and `synth-clip`: rendered instance images to patch
// embeddings, object names to text embeddings, with the properties of DINOv2 + Talk2DINO (and of
// CLIP) that the method relies on. No weights are involved; everything is seeded and reproducible.
//
// The model. Every vector below is a pseudo-random unit vector in R^E (iid uniform components,
// normalised; seeded by a hash of the encoder name and a key), so distinct ones are nearly
// orthogonal (|cos| ~ 1/sqrt(E)).
//   C_c  concept of category c (key: normalised category name; unknown names work the same way)
//   F_f  look-alike family f (the table of look_alikes.cpp: cup/mug/bowl/vase, pot/kettle, ...)
//   O_c  identity = normalise(sqrt(1 - s) C_c + sqrt(s) F_f), or C_c when c has no family;
//        two look-alikes have cos(O_a, O_b) = s (familyShare)
//   R_k  room context of region code k ("k" kitchen ...)
//   I_i  variation of instance i (key: category + InstanceInfo::seed); walls, floors and
//        ceilings are categories like any other, so every wall instance differs too
//   t_i  typicality of instance i, uniform in [1 - typicalitySpread, 1 + typicalitySpread]
//   A_i  = t_i O_c + instanceWeight I_i        (instance id 0, "no surface", is a void concept)
// Patch (r, c) covers the pixel cell of patch_cells.h. With a_i the fraction of the cell's pixels
// showing instance i (area mixing), k* the room with the most pixels in the cell (ViT context),
// j ~ U[1 - viewJitter, 1 + viewJitter] and N a noise vector (both drawn from viewSeed and the
// patch index, so a view is reproducible and another view differs),
//   M     = sum_i a_i A_i, rescaled to the length sum_i a_i |A_i| (area mixing that keeps the
//           mixture as strong as a pure patch, so similarity grows monotonically with area),
//   patch = normalise( j M  +  roomWeight R_k*  +  noiseWeight N ).
// Distractors (textures, clutter, reflections that look like something else): with probability
// distractorRate (drawn per view and patch) a patch also shows a phantom of a category D, as if a
// share b ~ U[distractorMin, distractorMax] of its cell showed an instance of D:
//   M <- (1 - b) M + b A_D, rescaled as above.
// D is one of distractorCategories, fixed per instance (key: category + seed of the patch's
// largest instance), so a surface resembles the same thing from every view it is confused in.
// The phantom adds no room context.
// Text of category c, with the optional prior P(c) = {(room k, weight w_k)} (the language prior of
// language_prior.h, not the generator's placement rules) and s = priorStrength:
//   Rmix = normalise(sum_k w_k R_k),  G = one language-gap direction shared by every text,
//   T_c  = per-text noise,
//   text = normalise( a O_c + s textRoom Rmix + textGap G + textNoise T_c ),
//   a    = sqrt(textConcept^2 + textRoom^2 max(0, 1 - s^2)),
// so a weaker prior gives its share back to the concept, and a category without a prior (or
// s = 0) has a = sqrt(textConcept^2 + textRoom^2). G and T_c are orthogonal to every image vector:
// the language gap that keeps text-image similarity below image-image similarity.
// Calibrated values (closed form, t = j = 1, the patch's room first in the prior; measured on
// hand-made scenes in tests/core/features_calibration_test.cpp): synth-dino target filling 0.65,
// target on half the patch 0.50 (0.27 at 20%), look-alike filling 0.35, other things of the
// target's room 0.15, elsewhere ~0; synth-clip 0.57 / 0.44 / 0.37 / 0.12 / ~0, with twice the
// typicality and jitter spread, more noise and a 14 x 14 grid. Fixed random cross terms between
// concept vectors move a given (category, text) pair by about +-0.03 (synth-dino) around these.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/features/encoder.h"

namespace proreff {

/// category -> (room code, weight): where a category is usually found.
using CategoryRooms = std::map<std::string, std::vector<std::pair<std::string, float>>>;

/// The confusion knobs of a world (DATA/synthhouse.json, "encoder"), applied to both stand-ins on
/// top of their calibrated configurations. The defaults are the calibrated world.
struct SynthEncoderKnobs {
    float noiseScale = 1.0f;        ///< multiplies the per-patch noise weight; >= 0
    float priorStrength = 1.0f;     ///< s of the text model: 0 = no room prior in the text; >= 0
    float distractorRate = 0.004f;  ///< share of patches with a distractor phantom; in [0, 1]

    bool operator==(const SynthEncoderKnobs&) const = default;
    /// Throws UsageError naming the knob and its range when one is out of range or not finite.
    void validate() const;
};

struct SynthEncoderConfig {
    std::string name;
    int dim = 0;
    int rows = 0, cols = 0;
    float familyShare = 0;  ///< cos between the identities of two look-alikes
    float instanceWeight = 0;
    float roomWeight = 0;
    float noiseWeight = 0;
    float typicalitySpread = 0;
    float viewJitter = 0;
    float textConcept = 0, textRoom = 0, textGap = 0, textNoise = 0;
    float priorStrength = 1;                             ///< s above
    float distractorRate = 0;                            ///< share of patches with a phantom
    float distractorMin = 0.25f, distractorMax = 0.65f;  ///< range of the phantom's share b
    std::vector<std::string> distractorCategories;       ///< D is drawn from these

    /// noiseWeight *= noiseScale; priorStrength and distractorRate from the knobs.
    void applyKnobs(const SynthEncoderKnobs& knobs);

    /// synth-dino: E = 768, 37 x 37.
    static SynthEncoderConfig dino();
    /// synth-clip: E = 512, 14 x 14, noisier, a bigger language gap.
    static SynthEncoderConfig clip();
};

class SynthEncoder : public Encoder {
  public:
    /// Throws std::invalid_argument on a non-positive dim or grid, a familyShare outside [0, 1],
    /// a negative weight, a distractor rate or range outside [0, 1], or a positive rate with no
    /// distractor categories. Prior keys are normalised
    /// with normalizeCategoryName; rooms with weight <= 0 are ignored.
    explicit SynthEncoder(SynthEncoderConfig config, CategoryRooms categoryRooms = {});

    std::string name() const override { return config_.name; }
    int dim() const override { return config_.dim; }
    int gridRows() const override { return config_.rows; }
    int gridCols() const override { return config_.cols; }
    const SynthEncoderConfig& config() const { return config_; }
    /// "<name> <16 hex digits>": a hash of the whole configuration and the language prior.
    std::string fingerprint() const override;

    /// Reads input.instance (CV_16UC1, at least gridRows x gridCols pixels) and input.instances
    /// (must cover every id in the image). Throws DataError naming "instance image" otherwise.
    /// Thread-safe (no mutable state).
    PatchGrid encode(const EncoderInput& input) const override;

    /// Any text works; names are normalised with normalizeCategoryName first.
    Eigen::VectorXf encodeText(const std::string& text) const override;
    bool readsInstances() const override { return true; }

  private:
    void unitVector(const std::string& key, float* out) const;
    void identity(const std::string& category, float* out) const;
    /// A_D of distractor category `index` (typicality 1, its own instance variation).
    void phantom(size_t index, float* out) const;

    SynthEncoderConfig config_;
    std::map<std::string, std::vector<std::pair<std::string, float>>> categoryRooms_;
};

}  // namespace proreff
