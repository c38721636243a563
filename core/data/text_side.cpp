#include "core/data/text_side.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/features/encoder_role.h"

namespace fs = std::filesystem;

namespace proreff {

TextSide::TextSide(const DataProfile& profile, const FeatureMeta& cloud)
    : root_(profile.root()), cloud_(cloud) {
    const std::string role = roleOf(cloud.role);
    std::error_code ec;
    if (!role.empty() && fs::exists(textTablePath(root_, role), ec)) {
        table_ = readTextTable(textTablePath(root_, role), cloud.dim);
    } else if (isStandInEncoder(cloud.encoder)) {
        standIn_ = profile.encoder(cloud.encoder);
    }
}

Eigen::VectorXf TextSide::embed(const std::string& word) const {
    Eigen::VectorXf v;
    if (table_) {
        v = table_->query(word);
    } else if (standIn_) {
        v = standIn_->encodeText(word);
    } else {
        throw UsageError(fmt::format(
            "the {} cloud (encoder {}) has no text side: make a text table for it and import it "
            "with `proreff text-table import FILE --data {} --role {}` (it is stored as {})",
            cloud_.role, cloud_.encoder, root_.string(), cloud_.role,
            textTablePath(root_, cloud_.role).string()));
    }
    if (v.size() != cloud_.dim)
        throw DataError(source(), fmt::format("the text embedding of '{}' has width {} but the {} "
                                              "cloud's points have {}",
                                              word, v.size(), cloud_.role, cloud_.dim));
    const float norm = v.norm();
    if (!(norm > 0))
        throw UsageError(fmt::format("the {} text embedding of '{}' is zero", cloud_.role, word));
    return v / norm;
}

std::string TextSide::source() const {
    if (table_) return table_->source.string();
    return standIn_ ? standIn_->name() : "none";
}

}  // namespace proreff
