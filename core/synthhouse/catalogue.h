#pragma once
// The SynthHouse catalogue: room types (Matterport3D region codes and real-home sizes), object
// categories (sizes in metres, colours, mpcat40 classes, which ones are search targets), and the
// co-occurrence rules that put small objects on their usual supports.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace proreff {

struct RoomType {
    std::string code;  ///< Matterport region code: "k" kitchen, "b" bedroom, "a" bathroom ...
    std::string name;
    double minSide = 2, maxSide = 4;  ///< side lengths of the room rectangle, metres
    Eigen::Vector3f wallColor{0.8f, 0.8f, 0.8f};
    Eigen::Vector3f floorColor{0.5f, 0.4f, 0.3f};
};

/// How an object's geometry is built from boxes and cylinders (see object_shapes.h).
enum class Shape {
    Box,
    Cylinder,
    Sofa,
    Bed,
    Chair,
    Table,
    Shelf,
    Toilet,
    Lamp,
    Plant,
    Monitor,
    Laptop
};

struct CategoryInfo {
    std::string name;       ///< raw category name as in a .house file ("teddy bear")
    int mpcat40Index = 40;  ///< Matterport mpcat40 class
    std::string mpcat40Name = "misc";
    bool target = false;                  ///< a search target of the benchmark
    bool structural = false;              ///< wall, floor, ceiling, door frame, stairs, railing
    Eigen::Vector3d size{0.5, 0.5, 0.5};  ///< typical width (along its wall), depth, height
    double sizeJitter = 0.1;              ///< relative size variation per instance
    Shape shape = Shape::Box;
    Eigen::Vector3f color{0.6f, 0.6f, 0.6f};
    std::vector<std::string> homeRooms;  ///< rooms where furnishing puts it (furniture only)
};

/// A co-occurrence rule: `category` on a support of one of `supports` ("floor" = the room floor)
/// in rooms of one of `rooms` ("*" = any room), optionally within [nearMin, nearMax] metres (xy,
/// between centres) of an `anchor` object of the same room. Fires with `probability` per support
/// instance and places minCount..maxCount instances. `zone` picks a part of the support: "back"
/// (against its wall), "front", "centre" or "" (anywhere).
struct ObjectRule {
    std::string category;
    std::vector<std::string> rooms;
    std::vector<std::string> supports;
    double probability = 0.5;
    int minCount = 1, maxCount = 1;
    std::string anchor;
    double nearMin = 0, nearMax = 0;
    std::string zone;
    Eigen::Vector3d scale{1, 1, 1};  ///< multiplies the category's size (a floor plant is bigger)
};

struct Catalogue {
    std::vector<RoomType> rooms;
    std::vector<CategoryInfo> categories;
    std::vector<ObjectRule> rules;
    /// Chance per floor and small target category of one instance in an unusual room.
    double unusualChance = 0.2;

    /// Index of a category by name; throws UsageError naming it when unknown.
    int categoryIndex(const std::string& name) const;
    const CategoryInfo& category(const std::string& name) const;
    /// The category of that name, or nullptr.
    const CategoryInfo* findCategory(const std::string& name) const;
    /// Room type by code; throws UsageError when unknown.
    const RoomType& room(const std::string& code) const;
    /// Names of the target categories, catalogue order.
    std::vector<std::string> targetCategories() const;
    /// For each category, the room codes where the rules put it with their relative weights
    /// (summing to 1): a prior the stand-in encoders can use for room context.
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>
    categoryRoomPrior() const;
};

/// The built-in catalogue (data in code; the same object on every call).
const Catalogue& synthCatalogue();

}  // namespace proreff
