#include "core/data/data_profile.h"

#include "core/data/target_categories.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/synth_encoders.h"

namespace fs = std::filesystem;

namespace proreff {

DataProfile::DataProfile(fs::path root) : root_(std::move(root)) {
    if (fs::exists(root_ / "synthhouse.json")) {
        kind_ = DataKind::Synthetic;
        targetNames_ = synthCatalogue().targetCategories();
    }
}

bool DataProfile::isTarget(const HouseCategory& category) const {
    return isTargetCategory(category, kind_ == DataKind::Synthetic);
}

std::unique_ptr<Encoder> DataProfile::textEncoder(const std::string& encoder) const {
    return createDataEncoder(root_, encoder);
}

}  // namespace proreff
