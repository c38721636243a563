#include "core/features/look_alikes.h"

#include <cctype>
#include <unordered_map>

namespace proreff {

std::string normalizeCategoryName(std::string_view name) {
    std::string out;
    out.reserve(name.size());
    bool pendingSpace = false;
    for (char raw : name) {
        const unsigned char ch = static_cast<unsigned char>(raw);
        if (std::isspace(ch) || ch == '_' || ch == '#') {
            pendingSpace = !out.empty();
            continue;
        }
        if (pendingSpace) out.push_back(' ');
        pendingSpace = false;
        out.push_back(static_cast<char>(std::tolower(ch)));
    }
    return out;
}

const std::vector<LookAlikeFamily>& lookAlikeFamilies() {
    static const std::vector<LookAlikeFamily> families = {
        {"drinkware", {"cup", "mug", "glass", "bowl", "vase", "jar"}},
        {"cookware", {"pot", "kettle", "pan", "saucepan"}},
        {"screen", {"monitor", "tv", "television", "laptop", "computer"}},
        {"soft textile", {"towel", "pillow", "cushion", "blanket"}},
        {"seat", {"chair", "stool", "armchair", "bench"}},
        {"table top", {"table", "desk", "counter", "nightstand", "coffee table"}},
        {"storage", {"cabinet", "dresser", "wardrobe", "shelf", "bookshelf"}},
        {"container", {"bottle", "can", "soap", "shampoo"}},
        {"reading", {"book", "magazine", "notebook"}},
        {"greenery", {"plant", "flower", "flowerpot"}},
        {"lighting", {"lamp", "light", "chandelier"}},
        {"sanitary", {"sink", "bathtub", "toilet", "shower"}},
        {"handheld", {"remote", "phone", "controller"}},
        {"appliance",
         {"oven", "stove", "microwave", "dishwasher", "refrigerator", "washing machine"}},
        {"wall hanging", {"picture", "painting", "poster", "mirror"}},
        {"floor covering", {"rug", "carpet", "mat"}},
    };
    return families;
}

const std::string& lookAlikeFamilyOf(std::string_view category) {
    static const std::unordered_map<std::string, const std::string*> index = [] {
        std::unordered_map<std::string, const std::string*> m;
        for (const auto& family : lookAlikeFamilies())
            for (const auto& member : family.members) m.emplace(member, &family.name);
        return m;
    }();
    static const std::string none;
    const auto it = index.find(normalizeCategoryName(category));
    return it == index.end() ? none : *it->second;
}

bool areLookAlikes(std::string_view a, std::string_view b) {
    const std::string na = normalizeCategoryName(a), nb = normalizeCategoryName(b);
    if (na == nb) return false;
    const std::string& fa = lookAlikeFamilyOf(na);
    return !fa.empty() && fa == lookAlikeFamilyOf(nb);
}

}  // namespace proreff
