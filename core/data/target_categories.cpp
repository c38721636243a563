#include "core/data/target_categories.h"

#include <array>
#include <string_view>

#include "core/synthhouse/catalogue.h"

namespace proreff {

bool isTargetCategory(const HouseCategory& category, bool synth) {
    if (category.name.empty()) return false;
    if (synth) {
        const CategoryInfo* info = synthCatalogue().findCategory(category.name);
        return info != nullptr && info->target;
    }
    constexpr std::array<std::string_view, 7> kMpcat40{"void",      "wall",    "floor", "ceiling",
                                                       "unlabeled", "objects", "misc"};
    constexpr std::array<std::string_view, 5> kRaw{"unknown", "remove", "wall", "floor", "ceiling"};
    for (std::string_view n : kMpcat40)
        if (category.mpcat40Name == n) return false;
    for (std::string_view n : kRaw)
        if (category.name == n) return false;
    return true;
}

std::string targetNameOf(const HouseCategory& category, bool synth) {
    return synth || category.mpcat40Name.empty() ? category.name : category.mpcat40Name;
}

}  // namespace proreff
