#include "core/features/instance_infos.h"

#include "core/features/synth_random.h"

namespace proreff {

using synth::hashString;

std::vector<InstanceInfo> instanceInfos(const House& house, const std::string& scan) {
    std::vector<InstanceInfo> infos(house.objects.size() + 1);
    const uint64_t scanHash = hashString(scan);
    for (size_t i = 0; i < house.objects.size(); ++i) {
        const HouseObject& o = house.objects[i];
        InstanceInfo& info = infos[i + 1];
        if (o.category >= 0 && size_t(o.category) < house.categories.size())
            info.category = house.categories[size_t(o.category)].name;
        if (o.region >= 0 && size_t(o.region) < house.regions.size())
            info.room = house.regions[size_t(o.region)].label;
        info.seed = static_cast<uint32_t>(scanHash ^ (0x9e3779b97f4a7c15ull * (i + 1)));
    }
    return infos;
}

uint64_t viewSeed(const std::string& scan, const std::string& pano, int rigIndex) {
    return hashString(scan + pano) * 31 + uint64_t(rigIndex);
}

}  // namespace proreff
