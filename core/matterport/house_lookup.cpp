#include "core/matterport/house_lookup.h"

#include <Eigen/Geometry>
#include <limits>
#include <map>

namespace proreff {

namespace {

/// |p - center| along the box's three axes.
Eigen::Vector3d boxCoordinates(const HouseObject& o, const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - o.center;
    return {std::abs(d.dot(o.axis0)), std::abs(d.dot(o.axis1)),
            std::abs(d.dot(o.axis0.cross(o.axis1)))};
}

}  // namespace

double boxDistance(const HouseObject& object, const Eigen::Vector3d& p) {
    return (boxCoordinates(object, p) - object.radii).cwiseMax(0.0).norm();
}

bool insideBox(const HouseObject& object, const Eigen::Vector3d& p, double margin) {
    return ((boxCoordinates(object, p) - object.radii).array() <= margin).all();
}

int objectAt(const House& house, const Eigen::Vector3d& p, double margin) {
    int best = -1;
    double volume = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < house.objects.size(); ++i) {
        const HouseObject& o = house.objects[i];
        const double v = o.radii.prod();
        if (insideBox(o, p, margin) && v < volume) best = int(i), volume = v;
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
