#pragma once
// Category names and the look-alike families of the stand-in encoders: categories of one family
// share an appearance component, so their patches are confused with each other's text queries
// (cup / mug / bowl / vase ...). The one table lives in look_alikes.cpp.
#include <string>
#include <string_view>
#include <vector>

namespace proreff {

struct LookAlikeFamily {
    std::string name;                  ///< e.g. "drinkware"
    std::vector<std::string> members;  ///< normalised category names
};

/// Lower case, '_' and '#' read as spaces, runs of white space collapsed, trimmed:
/// "Coffee_Table " -> "coffee table".
std::string normalizeCategoryName(std::string_view name);

/// Every family, in table order.
const std::vector<LookAlikeFamily>& lookAlikeFamilies();

/// The family of a category (any spelling normalizeCategoryName accepts); "" when it has none.
const std::string& lookAlikeFamilyOf(std::string_view category);

/// True for two different categories of one family.
bool areLookAlikes(std::string_view a, std::string_view b);

}  // namespace proreff
