#include "core/features/language_prior.h"

#include "core/features/synth_random.h"

namespace proreff {

const LanguagePrior& writtenLanguagePrior() {
    // Where people say things are (k kitchen, l living, d dining, f family room, b bedroom,
    // a bathroom, t toilet, c closet, o office, h hallway, e entryway, j laundry, g garage,
    // u utility). Ambiguous words pull in their other senses: a "pot" is also a flower pot, a
    // "keyboard" also a piano's.
    static const LanguagePrior table = {
        {"refrigerator", {{"k", 0.85}, {"g", 0.10}, {"u", 0.05}}},
        {"sofa", {{"l", 0.70}, {"f", 0.20}, {"o", 0.10}}},
        {"bed", {{"b", 0.90}, {"f", 0.10}}},
        {"bathtub", {{"a", 1.00}}},
        {"toilet", {{"a", 0.70}, {"t", 0.30}}},
        {"cup", {{"k", 0.50}, {"d", 0.20}, {"o", 0.15}, {"l", 0.15}}},
        {"mug", {{"k", 0.55}, {"o", 0.30}, {"l", 0.15}}},
        {"bowl", {{"k", 0.70}, {"d", 0.30}}},
        {"vase", {{"l", 0.45}, {"d", 0.30}, {"b", 0.15}, {"e", 0.10}}},
        {"kettle", {{"k", 0.85}, {"o", 0.10}, {"d", 0.05}}},
        {"pot", {{"k", 0.70}, {"l", 0.15}, {"g", 0.15}}},
        {"pillow", {{"b", 0.70}, {"l", 0.30}}},
        {"towel", {{"a", 0.80}, {"k", 0.10}, {"j", 0.10}}},
        {"remote", {{"l", 0.80}, {"b", 0.20}}},
        {"tv", {{"l", 0.65}, {"b", 0.20}, {"f", 0.10}, {"k", 0.05}}},
        {"monitor", {{"o", 0.90}, {"b", 0.10}}},
        {"laptop", {{"o", 0.50}, {"l", 0.20}, {"b", 0.20}, {"k", 0.10}}},
        {"keyboard", {{"o", 0.85}, {"l", 0.15}}},
        {"book", {{"l", 0.35}, {"b", 0.30}, {"o", 0.35}}},
        {"plant", {{"l", 0.40}, {"k", 0.15}, {"o", 0.15}, {"e", 0.10}, {"a", 0.10}, {"d", 0.10}}},
        {"lamp", {{"l", 0.40}, {"b", 0.40}, {"o", 0.20}}},
        {"clock", {{"l", 0.40}, {"k", 0.35}, {"b", 0.25}}},
        {"bottle", {{"k", 0.60}, {"d", 0.20}, {"a", 0.10}, {"g", 0.10}}},
        {"microwave", {{"k", 1.00}}},
        {"sink", {{"k", 0.60}, {"a", 0.40}}},
        {"shoe", {{"e", 0.50}, {"c", 0.30}, {"b", 0.20}}},
        {"backpack", {{"b", 0.40}, {"e", 0.30}, {"c", 0.20}, {"o", 0.10}}},
        {"teddy bear", {{"b", 0.90}, {"l", 0.10}}},
    };
    return table;
}

const std::vector<std::string>& languagePriorRoomCodes() {
    static const std::vector<std::string> codes = {"k", "l", "d", "f", "b", "a", "t",
                                                   "c", "o", "h", "e", "j", "g", "u"};
    return codes;
}

LanguagePrior languagePrior(const LanguagePriorCorruption& corruption) {
    LanguagePrior out;
    const auto& codes = languagePriorRoomCodes();
    for (const auto& [category, rooms] : writtenLanguagePrior()) {
        uint64_t state = synth::hashString(category, corruption.seed);
        const auto u = [&] { return double(synth::splitmix64(state) >> 11) * 0x1.0p-53; };
        std::vector<std::pair<std::string, double>> kept;
        size_t strongest = 0;
        for (size_t i = 0; i < rooms.size(); ++i) {
            if (rooms[i].second > rooms[strongest].second) strongest = i;
            if (u() >= corruption.dropRate) kept.push_back(rooms[i]);
        }
        if (kept.empty()) kept.push_back(rooms[strongest]);
        if (u() < corruption.spuriousRate) {
            const std::string& room = codes[size_t(u() * double(codes.size())) % codes.size()];
            const double w =
                corruption.spuriousMin + (corruption.spuriousMax - corruption.spuriousMin) * u();
            bool merged = false;
            for (auto& [r, weight] : kept)
                if (r == room) weight += w, merged = true;
            if (!merged) kept.emplace_back(room, w);
        }
        double total = 0;
        for (const auto& [r, w] : kept) total += w;
        for (auto& [r, w] : kept) w /= total;
        out.emplace_back(category, std::move(kept));
    }
    return out;
}

}  // namespace proreff
