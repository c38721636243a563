// libFuzzer target for parseHouse. Any input must either parse or throw DataError; whatever
// parses must survive formatHouse -> parseHouse unchanged.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/errors.h"
#include "core/matterport/house_file.h"

using namespace proreff;

namespace {

bool same(const House& a, const House& b) {
    if (a.name != b.name || a.label != b.label || a.boxMin != b.boxMin || a.boxMax != b.boxMax)
        return false;
    if (a.levels.size() != b.levels.size() || a.regions.size() != b.regions.size() ||
        a.categories.size() != b.categories.size() || a.objects.size() != b.objects.size() ||
        a.panoramas.size() != b.panoramas.size())
        return false;
    for (size_t i = 0; i < a.levels.size(); ++i) {
        const auto &x = a.levels[i], &y = b.levels[i];
        if (x.index != y.index || x.label != y.label || x.position != y.position ||
            x.boxMin != y.boxMin || x.boxMax != y.boxMax)
            return false;
    }
    for (size_t i = 0; i < a.regions.size(); ++i) {
        const auto &x = a.regions[i], &y = b.regions[i];
        if (x.index != y.index || x.level != y.level || x.label != y.label ||
            x.position != y.position || x.boxMin != y.boxMin || x.boxMax != y.boxMax ||
            x.height != y.height)
            return false;
    }
    for (size_t i = 0; i < a.categories.size(); ++i) {
        const auto &x = a.categories[i], &y = b.categories[i];
        if (x.index != y.index || x.mappingIndex != y.mappingIndex || x.name != y.name ||
            x.mpcat40Index != y.mpcat40Index || x.mpcat40Name != y.mpcat40Name)
            return false;
    }
    for (size_t i = 0; i < a.objects.size(); ++i) {
        const auto &x = a.objects[i], &y = b.objects[i];
        if (x.index != y.index || x.region != y.region || x.category != y.category ||
            x.center != y.center || x.axis0 != y.axis0 || x.axis1 != y.axis1 || x.radii != y.radii)
            return false;
    }
    for (size_t i = 0; i < a.panoramas.size(); ++i) {
        const auto &x = a.panoramas[i], &y = b.panoramas[i];
        if (x.name != y.name || x.index != y.index || x.region != y.region ||
            x.position != y.position)
            return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    House house;
    try {
        house = parseHouse(text, "fuzz.house");
    } catch (const DataError&) {
        return 0;
    }
    // Valid input: the writer must accept it and the reader must get the same house back.
    const std::string again = formatHouse(house, "fuzz.house");
    if (!same(house, parseHouse(again, "again.house"))) std::abort();
    return 0;
}
