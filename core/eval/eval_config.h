#pragma once
// The configurations of the predictive evaluation (the README's "Predictive evaluation"), named
// exactly as in the report. For a query point i (embedding q_i at p_i) and a target point j
// (embedding q_j at p_j), v = p_j - p_i:
//   base              the base model's field f_b(q_i, v)
//   base-sphere       (distance only) f_b(q_i, u) at offsets u uniform on the GT-radius sphere,
//                     as many as GT points (the base model as the agent would query it)
//   aligned           the aligned model's field at the rotated offset,
//                     f_a(q_i, R(g(q_i, v, q_j)) v) (oracle alignment as in the paper: g sees
//                     the true q_j)
//   aligned-original  the aligned model's field at the original offset, f_a(q_i, v)
//   aligned-sphere    (distance only) f_a(q_i, u) at offsets u drawn uniformly on the sphere of
//                     the GT radius around p_i, as many as GT points: no knowledge of where the
//                     GT points are
//   aligned-shuffled  (distance only) like aligned, but g sees the q' of another GT point (a
//                     seeded permutation of the GT): what is left when the oracle alignment can
//                     no longer leak the target's identity
//   random            (distance only) uniformly random unit directions in R^E, as many as GT
//                     points: a prediction that knows nothing
//   scene-sample      (distance only, a reference beyond the paper) the embeddings of points
//                     drawn uniformly from the same val scene, as many as GT points: a
//                     query-independent prior that has seen the test scene's own embeddings
//   mean              (distance only) every prediction is the normalised mean embedding of the
//                     GT's scene (the paper's baseline)
//   train-mean        every prediction is the normalised mean embedding of the train scenes (a
//                     reference; also in the pointwise evaluation)
//   empirical         (distance only, the ceiling) the train split's looked-up field at the own
//                     offsets (neighbour_field.h): what a perfect field trained on the train
//                     buildings would predict
#include <optional>
#include <string>
#include <vector>

namespace proreff {

enum class EvalConfig {
    Base,
    BaseSphere,
    Aligned,
    AlignedOriginal,
    AlignedSphere,
    AlignedShuffled,
    Random,
    Mean,
    TrainMean,
    SceneSample,
    Empirical
};

/// "base", "base-sphere", "aligned", "aligned-original", "aligned-sphere", "aligned-shuffled",
/// "random", "mean", "train-mean", "scene-sample", "empirical".
const char* evalConfigName(EvalConfig config);
/// The configuration of a name; nullopt for an unknown one.
std::optional<EvalConfig> evalConfigFromName(const std::string& name);
/// Every configuration, in report order.
const std::vector<EvalConfig>& allEvalConfigs();
/// Whether the configuration takes part in the pointwise evaluation (base, aligned,
/// aligned-original).
bool isPointwiseConfig(EvalConfig config);
/// Whether it needs the base model (base, base-sphere) or the aligned model (aligned, aligned-*).
bool needsBaseModel(EvalConfig config);
bool needsAlignedModel(EvalConfig config);

}  // namespace proreff
