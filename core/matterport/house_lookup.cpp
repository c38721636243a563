#include "core/matterport/house_lookup.h"

#include <Eigen/Geometry>
#include <limits>
#include <map>

namespace proreff {

int objectAt(const House& house, const Eigen::Vector3d& p, double margin) {
    int best = -1;
    double volume = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < house.objects.size(); ++i) {
        const HouseObject& o = house.objects[i];
        const Eigen::Vector3d axis2 = o.axis0.cross(o.axis1);
        const Eigen::Vector3d d = p - o.center;
        const bool inside = std::abs(d.dot(o.axis0)) <= o.radii.x() + margin &&
                            std::abs(d.dot(o.axis1)) <= o.radii.y() + margin &&
                            std::abs(d.dot(axis2)) <= o.radii.z() + margin;
        const double v = o.radii.prod();
        if (inside && v < volume) best = int(i), volume = v;
    }
    return best;
}

int regionAt(const House& house, const Eigen::Vector3d& p) {
    int best = -1;
    double volume = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < house.regions.size(); ++i) {
        const HouseRegion& r = house.regions[i];
        if ((p.array() < r.boxMin.array()).any() || (p.array() > r.boxMax.array()).any()) continue;
        const double v = (r.boxMax - r.boxMin).prod();
        if (v < volume) best = int(i), volume = v;
    }
    return best;
}

std::string regionName(const std::string& code) {
    static const std::map<std::string, std::string> names{
        {"a", "bathroom"},     {"b", "bedroom"},      {"c", "closet"},    {"d", "dining room"},
        {"e", "entryway"},     {"f", "family room"},  {"g", "garage"},    {"h", "hallway"},
        {"i", "library"},      {"j", "laundry room"}, {"k", "kitchen"},   {"l", "living room"},
        {"m", "meeting room"}, {"n", "lounge"},       {"o", "office"},    {"p", "porch"},
        {"r", "rec room"},     {"s", "stairs"},       {"t", "toilet"},    {"u", "utility room"},
        {"v", "tv room"},      {"w", "gym"},          {"x", "outdoor"},   {"y", "balcony"},
        {"z", "other room"},   {"B", "bar"},          {"C", "classroom"}, {"D", "dining booth"},
        {"S", "spa"},          {"Z", "junk"},         {"-", "no label"}};
    const auto it = names.find(code);
    return it == names.end() ? code : it->second;
}

}  // namespace proreff
