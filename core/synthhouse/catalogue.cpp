#include "core/synthhouse/catalogue.h"

#include <map>

#include "core/errors.h"

namespace proreff {

namespace {

using V3 = Eigen::Vector3d;
using C3 = Eigen::Vector3f;

CategoryInfo cat(std::string name, int mp, std::string mpName, bool target, V3 size, Shape shape,
                 C3 color, std::vector<std::string> homeRooms = {}, double jitter = 0.1) {
    CategoryInfo c;
    c.name = std::move(name);
    c.mpcat40Index = mp;
    c.mpcat40Name = std::move(mpName);
    c.target = target;
    c.size = size;
    c.shape = shape;
    c.color = color;
    c.homeRooms = std::move(homeRooms);
    c.sizeJitter = jitter;
    return c;
}

CategoryInfo structural(std::string name, int mp, std::string mpName, C3 color) {
    CategoryInfo c =
        cat(std::move(name), mp, std::move(mpName), false, V3(1, 1, 1), Shape::Box, color, {}, 0.0);
    c.structural = true;
    return c;
}

ObjectRule rule(std::string category, std::vector<std::string> rooms,
                std::vector<std::string> supports, double p, int minCount = 1, int maxCount = 1) {
    ObjectRule r;
    r.category = std::move(category);
    r.rooms = std::move(rooms);
    r.supports = std::move(supports);
    r.probability = p;
    r.minCount = minCount;
    r.maxCount = maxCount;
    return r;
}

ObjectRule near(ObjectRule r, std::string anchor, double lo, double hi) {
    r.anchor = std::move(anchor);
    r.nearMin = lo;
    r.nearMax = hi;
    return r;
}

ObjectRule zone(ObjectRule r, std::string z) {
    r.zone = std::move(z);
    return r;
}

ObjectRule scaled(ObjectRule r, V3 s) {
    r.scale = s;
    return r;
}

RoomType room(std::string code, std::string name, double lo, double hi, C3 wall, C3 floor) {
    return RoomType{std::move(code), std::move(name), lo, hi, wall, floor};
}

Catalogue build() {
    Catalogue c;
    c.rooms = {
        room("k", "kitchen", 3.0, 5.0, {0.85f, 0.82f, 0.70f}, {0.55f, 0.55f, 0.52f}),
        room("l", "living room", 4.0, 6.5, {0.80f, 0.76f, 0.68f}, {0.45f, 0.30f, 0.18f}),
        room("d", "dining room", 3.0, 4.5, {0.75f, 0.68f, 0.60f}, {0.42f, 0.28f, 0.16f}),
        room("f", "family room", 3.5, 5.5, {0.70f, 0.75f, 0.70f}, {0.50f, 0.40f, 0.30f}),
        room("b", "bedroom", 3.0, 4.8, {0.72f, 0.76f, 0.84f}, {0.60f, 0.52f, 0.42f}),
        room("a", "bathroom", 2.0, 3.2, {0.88f, 0.90f, 0.92f}, {0.70f, 0.72f, 0.75f}),
        room("t", "toilet", 1.3, 2.0, {0.86f, 0.88f, 0.86f}, {0.66f, 0.68f, 0.70f}),
        room("c", "closet", 1.3, 2.2, {0.82f, 0.80f, 0.78f}, {0.50f, 0.45f, 0.40f}),
        room("o", "office", 2.6, 4.0, {0.74f, 0.72f, 0.66f}, {0.40f, 0.32f, 0.25f}),
        room("h", "hallway", 1.2, 12.0, {0.84f, 0.84f, 0.80f}, {0.48f, 0.36f, 0.24f}),
        room("e", "entryway", 2.0, 3.0, {0.78f, 0.74f, 0.70f}, {0.35f, 0.33f, 0.32f}),
        room("j", "laundry room", 1.8, 3.0, {0.86f, 0.86f, 0.90f}, {0.60f, 0.62f, 0.64f}),
        room("g", "garage", 5.5, 7.0, {0.66f, 0.66f, 0.64f}, {0.40f, 0.40f, 0.40f}),
        room("s", "stairs", 2.2, 6.5, {0.80f, 0.78f, 0.74f}, {0.44f, 0.32f, 0.22f}),
        room("u", "utility room", 1.5, 2.5, {0.70f, 0.70f, 0.68f}, {0.45f, 0.45f, 0.45f}),
    };
    const Shape B = Shape::Box, Cy = Shape::Cylinder;
    c.categories = {
        structural("wall", 1, "wall", {0.8f, 0.8f, 0.8f}),
        structural("floor", 2, "floor", {0.5f, 0.4f, 0.3f}),
        structural("ceiling", 17, "ceiling", {0.95f, 0.95f, 0.93f}),
        structural("door", 4, "door", {0.55f, 0.38f, 0.22f}),
        structural("stairs", 16, "stairs", {0.50f, 0.36f, 0.24f}),
        structural("railing", 30, "railing", {0.30f, 0.30f, 0.32f}),
        // Furniture.
        cat("counter", 26, "counter", false, {1.0, 0.6, 0.9}, B, {0.75f, 0.72f, 0.66f}, {"k"}, 0),
        cat("stove", 37, "appliances", false, {0.6, 0.6, 0.9}, B, {0.20f, 0.20f, 0.22f}, {"k"}, 0),
        cat("refrigerator", 37, "appliances", true, {0.75, 0.70, 1.80}, B, {0.90f, 0.90f, 0.92f},
            {"k"}, 0.06),
        cat("table", 5, "table", false, {1.6, 0.9, 0.75}, Shape::Table, {0.45f, 0.30f, 0.18f},
            {"d", "k"}),
        cat("chair", 3, "chair", false, {0.45, 0.45, 0.90}, Shape::Chair, {0.40f, 0.26f, 0.15f},
            {"d", "k"}),
        cat("sofa", 10, "sofa", true, {2.0, 0.9, 0.85}, Shape::Sofa, {0.30f, 0.35f, 0.50f},
            {"l", "f"}),
        cat("armchair", 3, "chair", false, {0.85, 0.85, 0.85}, Shape::Sofa, {0.50f, 0.30f, 0.25f},
            {"l", "f"}),
        cat("coffee table", 5, "table", false, {1.1, 0.6, 0.45}, Shape::Table,
            {0.35f, 0.22f, 0.12f}, {"l", "f"}),
        cat("side table", 5, "table", false, {0.5, 0.5, 0.55}, Shape::Table, {0.38f, 0.25f, 0.15f},
            {"l", "f"}),
        cat("tv stand", 7, "cabinet", false, {1.6, 0.45, 0.5}, B, {0.25f, 0.20f, 0.18f},
            {"l", "f"}),
        cat("bookshelf", 31, "shelving", false, {0.9, 0.35, 1.9}, Shape::Shelf,
            {0.50f, 0.36f, 0.22f}, {"l", "f", "o"}),
        cat("bed", 11, "bed", true, {1.6, 2.05, 0.55}, Shape::Bed, {0.85f, 0.85f, 0.80f}, {"b"},
            0.05),
        cat("nightstand", 13, "chest_of_drawers", false, {0.45, 0.40, 0.55}, B,
            {0.45f, 0.32f, 0.20f}, {"b"}),
        cat("wardrobe", 7, "cabinet", false, {1.5, 0.6, 2.0}, B, {0.60f, 0.50f, 0.40f}, {"b"}),
        cat("dresser", 13, "chest_of_drawers", false, {1.0, 0.5, 0.85}, B, {0.52f, 0.38f, 0.26f},
            {"b"}),
        cat("desk", 5, "table", false, {1.3, 0.65, 0.75}, Shape::Table, {0.60f, 0.50f, 0.38f},
            {"o", "b"}),
        cat("office chair", 3, "chair", false, {0.55, 0.55, 1.0}, Shape::Chair,
            {0.15f, 0.15f, 0.17f}, {"o", "b"}),
        cat("bathtub", 25, "bathtub", true, {1.7, 0.75, 0.55}, B, {0.95f, 0.95f, 0.96f}, {"a"},
            0.05),
        cat("shower", 23, "shower", false, {0.9, 0.9, 2.0}, B, {0.80f, 0.88f, 0.92f}, {"a"}, 0),
        cat("toilet", 18, "toilet", true, {0.40, 0.65, 0.75}, Shape::Toilet, {0.96f, 0.96f, 0.96f},
            {"a", "t"}, 0.05),
        cat("vanity", 7, "cabinet", false, {0.8, 0.5, 0.85}, B, {0.55f, 0.45f, 0.35f}, {"a", "t"}),
        cat("washing machine", 37, "appliances", false, {0.6, 0.6, 0.85}, B, {0.92f, 0.92f, 0.94f},
            {"j"}, 0),
        cat("dryer", 37, "appliances", false, {0.6, 0.6, 0.85}, B, {0.88f, 0.88f, 0.90f}, {"j"}, 0),
        cat("shelf", 31, "shelving", false, {1.0, 0.4, 1.8}, Shape::Shelf, {0.55f, 0.55f, 0.55f},
            {"c", "j", "g", "u"}),
        cat("shoe rack", 31, "shelving", false, {0.8, 0.3, 0.5}, Shape::Shelf,
            {0.40f, 0.30f, 0.20f}, {"e"}),
        cat("bench", 34, "seating", false, {1.1, 0.4, 0.45}, B, {0.45f, 0.33f, 0.22f}, {"e"}),
        cat("cabinet", 7, "cabinet", false, {1.3, 0.45, 0.85}, B, {0.50f, 0.40f, 0.30f},
            {"d", "h", "e"}),
        cat("console table", 5, "table", false, {1.0, 0.35, 0.8}, Shape::Table,
            {0.42f, 0.30f, 0.20f}, {"h", "e"}),
        cat("car", 40, "misc", false, {1.8, 4.3, 1.4}, B, {0.60f, 0.10f, 0.10f}, {"g"}, 0.05),
        cat("workbench", 5, "table", false, {1.8, 0.7, 0.9}, Shape::Table, {0.50f, 0.45f, 0.35f},
            {"g"}),
        // Small and medium objects (targets unless said otherwise).
        cat("cup", 39, "objects", true, {0.08, 0.08, 0.10}, Cy, {0.92f, 0.92f, 0.88f}),
        cat("mug", 39, "objects", true, {0.09, 0.09, 0.10}, Cy, {0.75f, 0.20f, 0.18f}),
        cat("bowl", 39, "objects", true, {0.16, 0.16, 0.07}, Cy, {0.90f, 0.88f, 0.80f}),
        cat("vase", 39, "objects", true, {0.12, 0.12, 0.28}, Cy, {0.30f, 0.45f, 0.65f}),
        cat("kettle", 37, "appliances", true, {0.18, 0.16, 0.22}, Cy, {0.75f, 0.75f, 0.78f}),
        cat("pot", 39, "objects", true, {0.24, 0.24, 0.15}, Cy, {0.40f, 0.40f, 0.42f}),
        cat("pillow", 8, "cushion", true, {0.55, 0.35, 0.12}, B, {0.90f, 0.85f, 0.75f}),
        cat("towel", 20, "towel", true, {0.40, 0.12, 0.25}, B, {0.55f, 0.75f, 0.85f}),
        cat("remote", 39, "objects", true, {0.05, 0.18, 0.02}, B, {0.10f, 0.10f, 0.10f}),
        cat("tv", 22, "tv_monitor", true, {1.2, 0.25, 0.75}, Shape::Monitor, {0.05f, 0.05f, 0.06f}),
        cat("monitor", 22, "tv_monitor", true, {0.55, 0.18, 0.42}, Shape::Monitor,
            {0.12f, 0.12f, 0.14f}),
        cat("laptop", 39, "objects", true, {0.33, 0.24, 0.22}, Shape::Laptop,
            {0.65f, 0.66f, 0.68f}),
        cat("keyboard", 39, "objects", true, {0.44, 0.14, 0.03}, B, {0.20f, 0.20f, 0.22f}),
        cat("book", 39, "objects", true, {0.16, 0.23, 0.04}, B, {0.60f, 0.20f, 0.20f}, {}, 0.25),
        cat("plant", 14, "plant", true, {0.28, 0.28, 0.45}, Shape::Plant, {0.20f, 0.50f, 0.20f}, {},
            0.2),
        cat("lamp", 28, "lighting", true, {0.30, 0.30, 0.50}, Shape::Lamp, {0.95f, 0.90f, 0.70f}),
        cat("clock", 39, "objects", true, {0.22, 0.08, 0.22}, B, {0.85f, 0.80f, 0.60f}),
        cat("bottle", 39, "objects", true, {0.07, 0.07, 0.28}, Cy, {0.20f, 0.55f, 0.30f}),
        cat("microwave", 37, "appliances", true, {0.50, 0.36, 0.30}, B, {0.85f, 0.85f, 0.85f}, {},
            0.06),
        cat("sink", 15, "sink", true, {0.55, 0.42, 0.15}, B, {0.92f, 0.93f, 0.95f}, {}, 0.08),
        cat("shoe", 39, "objects", true, {0.10, 0.28, 0.10}, B, {0.30f, 0.20f, 0.15f}),
        cat("backpack", 39, "objects", true, {0.32, 0.20, 0.45}, B, {0.20f, 0.30f, 0.55f}),
        cat("teddy bear", 39, "objects", true, {0.25, 0.20, 0.30}, B, {0.60f, 0.42f, 0.25f}),
    };

    const std::vector<std::string> living = {"l", "f"};
    c.rules = {
        // Kitchen: kettle beside the stove, pots on it, the sink in the counter run.
        near(rule("kettle", {"k"}, {"counter"}, 0.75), "stove", 0.35, 0.9),
        rule("kettle", {"k"}, {"counter"}, 0.10),
        rule("pot", {"k"}, {"stove"}, 0.65, 1, 2),
        rule("pot", {"k"}, {"counter"}, 0.25),
        near(rule("sink", {"k"}, {"counter"}, 0.9), "stove", 0.9, 2.6),
        rule("microwave", {"k"}, {"counter"}, 0.7),
        rule("cup", {"k"}, {"counter"}, 0.5, 1, 2),
        rule("mug", {"k"}, {"counter"}, 0.5, 1, 2),
        rule("bowl", {"k"}, {"counter"}, 0.45, 1, 2),
        rule("bottle", {"k"}, {"counter"}, 0.5, 1, 3),
        rule("vase", {"k"}, {"counter"}, 0.12),
        rule("clock", {"k"}, {"counter"}, 0.12),
        rule("plant", {"k"}, {"counter"}, 0.2),
        rule("bowl", {"k"}, {"table"}, 0.4, 1, 2),
        rule("cup", {"k"}, {"table"}, 0.3, 1, 2),
        // Dining: the look-alike family together on the table.
        rule("cup", {"d"}, {"table"}, 0.45, 1, 3),
        rule("mug", {"d"}, {"table"}, 0.35, 1, 2),
        rule("bowl", {"d"}, {"table"}, 0.5, 1, 3),
        zone(rule("vase", {"d"}, {"table"}, 0.45), "centre"),
        rule("bottle", {"d"}, {"table"}, 0.3, 1, 2),
        rule("vase", {"d"}, {"cabinet"}, 0.35),
        rule("bowl", {"d"}, {"cabinet"}, 0.25),
        rule("laptop", {"d"}, {"table"}, 0.08),
        // Living and family rooms.
        zone(rule("tv", living, {"tv stand"}, 0.95), "centre"),
        rule("remote", living, {"coffee table"}, 0.55),
        rule("remote", living, {"sofa"}, 0.35),
        rule("pillow", living, {"sofa", "armchair"}, 0.5, 1, 2),
        rule("mug", living, {"coffee table"}, 0.3),
        rule("cup", living, {"coffee table"}, 0.25),
        rule("bowl", living, {"coffee table"}, 0.2),
        rule("vase", living, {"side table", "tv stand", "coffee table"}, 0.25),
        rule("book", living, {"bookshelf"}, 0.85, 2, 6),
        rule("book", living, {"coffee table"}, 0.35, 1, 2),
        rule("lamp", living, {"side table"}, 0.7),
        scaled(near(rule("lamp", living, {"floor"}, 0.35), "sofa", 1.0, 1.8), V3(1.1, 1.1, 3.2)),
        rule("clock", living, {"bookshelf", "tv stand"}, 0.3),
        rule("laptop", living, {"coffee table", "sofa"}, 0.1),
        rule("teddy bear", living, {"sofa", "armchair"}, 0.07),
        rule("plant", living, {"tv stand", "side table"}, 0.2),
        // Floor plants in the larger rooms.
        scaled(rule("plant", {"l", "f", "d", "o", "h", "e"}, {"floor"}, 0.35), V3(2.0, 2.0, 2.4)),
        // Bedroom.
        zone(rule("pillow", {"b"}, {"bed"}, 0.95, 1, 2), "back"),
        zone(rule("teddy bear", {"b"}, {"bed"}, 0.3), "back"),
        zone(rule("lamp", {"b"}, {"nightstand"}, 0.7), "back"),
        rule("clock", {"b"}, {"nightstand"}, 0.35),
        rule("book", {"b"}, {"nightstand"}, 0.35),
        rule("mug", {"b"}, {"nightstand"}, 0.12),
        rule("bottle", {"b"}, {"nightstand"}, 0.1),
        rule("remote", {"b"}, {"nightstand"}, 0.1),
        zone(rule("tv", {"b"}, {"dresser"}, 0.25), "back"),
        rule("vase", {"b"}, {"dresser"}, 0.2),
        near(rule("shoe", {"b"}, {"floor"}, 0.3, 1, 2), "wardrobe", 0.4, 1.3),
        rule("backpack", {"b"}, {"bed"}, 0.12),
        near(rule("backpack", {"b", "o"}, {"floor"}, 0.3), "desk", 0.5, 1.4),
        // Desks (office and bedroom).
        zone(rule("monitor", {"o"}, {"desk"}, 0.9, 1, 2), "back"),
        zone(rule("monitor", {"b"}, {"desk"}, 0.6), "back"),
        zone(near(rule("keyboard", {"o", "b"}, {"desk"}, 0.8), "monitor", 0.2, 0.45), "front"),
        rule("laptop", {"o", "b"}, {"desk"}, 0.4),
        zone(rule("lamp", {"o", "b"}, {"desk"}, 0.45), "back"),
        rule("mug", {"o", "b"}, {"desk"}, 0.35),
        rule("cup", {"o"}, {"desk"}, 0.2),
        rule("book", {"o"}, {"bookshelf"}, 0.85, 2, 6),
        rule("book", {"o", "b"}, {"desk"}, 0.4, 1, 2),
        rule("clock", {"o"}, {"bookshelf", "desk"}, 0.2),
        rule("plant", {"o"}, {"desk", "bookshelf"}, 0.25),
        // Bathroom and toilet: the sink on the vanity, the towel by the bathtub.
        zone(rule("sink", {"a", "t"}, {"vanity"}, 0.98), "centre"),
        rule("towel", {"a"}, {"bathtub"}, 0.6),
        rule("towel", {"a", "t"}, {"vanity"}, 0.45),
        rule("bottle", {"a"}, {"vanity", "bathtub"}, 0.4, 1, 2),
        rule("cup", {"a"}, {"vanity"}, 0.15),
        // Entry, hall, closet, laundry, garage.
        rule("shoe", {"e"}, {"shoe rack"}, 0.6, 2, 4),
        near(rule("shoe", {"e"}, {"floor"}, 0.6, 1, 3), "shoe rack", 0.4, 1.2),
        rule("backpack", {"e"}, {"bench", "floor"}, 0.3),
        rule("vase", {"h", "e"}, {"console table", "cabinet"}, 0.4),
        rule("clock", {"h", "e"}, {"console table", "cabinet"}, 0.2),
        rule("lamp", {"h", "e"}, {"console table"}, 0.3),
        rule("shoe", {"c"}, {"floor", "shelf"}, 0.5, 2, 4),
        rule("backpack", {"c"}, {"shelf", "floor"}, 0.25),
        rule("towel", {"j"}, {"shelf", "washing machine", "dryer"}, 0.5, 1, 2),
        rule("bottle", {"j", "g", "u"}, {"shelf"}, 0.4, 1, 3),
        rule("backpack", {"g"}, {"workbench", "shelf"}, 0.15),
    };
    return c;
}

}  // namespace

int Catalogue::categoryIndex(const std::string& name) const {
    for (size_t i = 0; i < categories.size(); ++i)
        if (categories[i].name == name) return static_cast<int>(i);
    throw UsageError("unknown SynthHouse category '" + name + "'");
}

const CategoryInfo* Catalogue::findCategory(const std::string& name) const {
    for (const auto& c : categories)
        if (c.name == name) return &c;
    return nullptr;
}

const CategoryInfo& Catalogue::category(const std::string& name) const {
    return categories[static_cast<size_t>(categoryIndex(name))];
}

const RoomType& Catalogue::room(const std::string& code) const {
    for (const auto& r : rooms)
        if (r.code == code) return r;
    throw UsageError("unknown SynthHouse room code '" + code + "'");
}

std::vector<std::string> Catalogue::targetCategories() const {
    std::vector<std::string> out;
    for (const auto& c : categories)
        if (c.target) out.push_back(c.name);
    return out;
}

std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>
Catalogue::categoryRoomPrior() const {
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> out;
    for (const auto& c : categories) {
        std::map<std::string, double> w;
        for (const auto& r : c.homeRooms) w[r] += 1.0;
        for (const auto& r : rules) {
            if (r.category != c.name) continue;
            for (const auto& room : r.rooms)
                w[room] += r.probability * 0.5 * (r.minCount + r.maxCount);
        }
        double total = 0;
        for (const auto& [k, v] : w) total += v;
        if (total <= 0) continue;
        std::vector<std::pair<std::string, double>> rooms;
        for (const auto& [k, v] : w) rooms.emplace_back(k, v / total);
        out.emplace_back(c.name, std::move(rooms));
    }
    return out;
}

const Catalogue& synthCatalogue() {
    static const Catalogue c = build();
    return c;
}

}  // namespace proreff
