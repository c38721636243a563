#include "core/matterport/house_file.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/matterport/ascii_lines.h"

namespace proreff {
namespace {

// The record kinds in the order the file lists them.
enum Section {
    kLevel,
    kRegion,
    kPortal,
    kSurface,
    kVertex,
    kPanorama,
    kImage,
    kCategory,
    kObject,
    kSegment,
    kSectionCount
};

constexpr std::array<const char*, kSectionCount> kSectionNames = {
    "level",    "region", "portal",   "surface", "vertex",
    "panorama", "image",  "category", "object",  "segment"};
constexpr std::array<char, kSectionCount> kSectionLetters = {'L', 'R', 'P', 'S', 'V',
                                                             'P', 'I', 'C', 'O', 'E'};
// The field counts of each record kind, type letter included.
constexpr std::array<size_t, kSectionCount> kFieldCounts = {18, 20, 15, 22, 13, 13, 41, 11, 24, 19};
constexpr size_t kHeaderFields = 29;

std::string fromFileString(std::string_view s) {
    return s == "-" ? std::string() : std::string(s);
}

std::string categoryName(std::string_view s) {
    std::string name = fromFileString(s);
    for (char& c : name)
        if (c == '#') c = ' ';
    return name;
}

Eigen::Vector3d vec3(const AsciiLine& l, size_t first, std::string_view what) {
    return {l.number(first, what), l.number(first + 1, what), l.number(first + 2, what)};
}

struct Counts {
    std::array<int, kSectionCount> expected{};
    std::array<int, kSectionCount> seen{};
};

// Which section a record line belongs to, given the section reached so far.
Section sectionOf(const AsciiLine& l, int current, const Counts& counts) {
    const std::string_view type = l.text(0);
    if (type.size() == 1) {
        switch (type[0]) {
            case 'L':
                return kLevel;
            case 'R':
                return kRegion;
            case 'S':
                return kSurface;
            case 'V':
                return kVertex;
            case 'I':
                return kImage;
            case 'C':
                return kCategory;
            case 'O':
                return kObject;
            case 'E':
                return kSegment;
            case 'P':
                return current <= kPortal && counts.seen[kPortal] < counts.expected[kPortal]
                           ? kPortal
                           : kPanorama;
            case 'H':
                l.fail("a second H line");
            default:
                break;
        }
    }
    std::string shown;
    for (char c : type.substr(0, 20)) shown += (c >= 32 && c < 127) ? c : '?';
    l.fail(fmt::format("unknown line type '{}'", shown));
}

void parseHeader(const AsciiLine& l, House& house, Counts& counts) {
    if (l.text(0) != "H") l.fail("expected the H line after the ASCII header");
    l.expectFields(kHeaderFields, "H");
    house.name = fromFileString(l.text(1));
    house.label = fromFileString(l.text(2));
    // Field order of the counts: images panoramas vertices surfaces segments objects categories
    // regions portals levels.
    constexpr std::array<Section, 10> order = {kImage,  kPanorama, kVertex, kSurface, kSegment,
                                               kObject, kCategory, kRegion, kPortal,  kLevel};
    for (size_t i = 0; i < order.size(); ++i) {
        const int n = l.integer(3 + i, fmt::format("number of {}s", kSectionNames[order[i]]));
        if (n < 0) l.fail(fmt::format("negative number of {}s: {}", kSectionNames[order[i]], n));
        counts.expected[order[i]] = n;
    }
    l.numbers(13, 18, "H");
    house.boxMin = vec3(l, 18, "house box");
    house.boxMax = vec3(l, 21, "house box");
    l.numbers(24, 29, "H");
}

void expectSequentialIndex(const AsciiLine& l, size_t field, Section s, const Counts& counts) {
    const int index = l.integer(field, fmt::format("{} index", kSectionNames[s]));
    if (index != counts.seen[s])
        l.fail(fmt::format("{} index {}, expected {} (indices count up from 0 in file order)",
                           kSectionNames[s], index, counts.seen[s]));
}

void parseRecord(const AsciiLine& l, Section s, const Counts& c, House& house) {
    const auto& n = c.expected;
    if (l.size() != kFieldCounts[s]) {
        std::string hint;
        if (s == kPortal)
            hint = fmt::format(
                " (the H line announces {} portals; panorama P lines come after the"
                " V lines)",
                n[kPortal]);
        l.fail(fmt::format("{} line has {} fields, expected {}{}", kSectionNames[s], l.size(),
                           kFieldCounts[s], hint));
    }
    switch (s) {
        case kLevel: {
            expectSequentialIndex(l, 1, s, c);
            HouseLevel level;
            level.index = c.seen[s];
            l.integer(2, "number of regions");
            level.label = fromFileString(l.text(3));
            level.position = vec3(l, 4, "level position");
            level.boxMin = vec3(l, 7, "level box");
            level.boxMax = vec3(l, 10, "level box");
            l.numbers(13, 18, "level");
            house.levels.push_back(std::move(level));
            break;
        }
        case kRegion: {
            expectSequentialIndex(l, 1, s, c);
            HouseRegion region;
            region.index = c.seen[s];
            region.level = l.indexBelow(2, n[kLevel], "region level");
            l.numbers(3, 5, "region");
            region.label = fromFileString(l.text(5));
            region.position = vec3(l, 6, "region position");
            region.boxMin = vec3(l, 9, "region box");
            region.boxMax = vec3(l, 12, "region box");
            region.height = l.number(15, "region height");
            l.numbers(16, 20, "region");
            house.regions.push_back(std::move(region));
            break;
        }
        case kPortal:
            l.integer(1, "portal index");
            l.indexBelow(2, n[kRegion], "portal region");
            l.indexBelow(3, n[kRegion], "portal region");
            l.numbers(5, 15, "portal");
            break;
        case kSurface:
            l.integer(1, "surface index");
            l.indexBelow(2, n[kRegion], "surface region");
            l.numbers(3, 4, "surface");
            l.numbers(5, 22, "surface");
            break;
        case kVertex:
            l.integer(1, "vertex index");
            l.indexBelow(2, n[kSurface], "vertex surface");
            l.numbers(4, 13, "vertex");
            break;
        case kPanorama: {
            expectSequentialIndex(l, 2, s, c);
            HousePanorama pano;
            pano.name = fromFileString(l.text(1));
            pano.index = c.seen[s];
            pano.region = l.indexBelow(3, n[kRegion], "panorama region");
            l.numbers(4, 5, "panorama");
            pano.position = vec3(l, 5, "panorama position");
            l.numbers(8, 13, "panorama");
            house.panoramas.push_back(std::move(pano));
            break;
        }
        case kImage:
            l.integer(1, "image index");
            l.indexBelow(2, n[kPanorama], "image panorama");
            l.integer(4, "image camera index");
            l.integer(5, "image yaw index");
            l.numbers(6, 31, "image matrix");
            l.integer(31, "image width");
            l.integer(32, "image height");
            l.numbers(33, 41, "image");
            break;
        case kCategory: {
            expectSequentialIndex(l, 1, s, c);
            HouseCategory cat;
            cat.index = c.seen[s];
            cat.mappingIndex = l.integer(2, "category mapping index");
            cat.name = categoryName(l.text(3));
            cat.mpcat40Index = l.integer(4, "mpcat40 index");
            cat.mpcat40Name = categoryName(l.text(5));
            l.numbers(6, 11, "category");
            house.categories.push_back(std::move(cat));
            break;
        }
        case kObject: {
            expectSequentialIndex(l, 1, s, c);
            HouseObject obj;
            obj.index = c.seen[s];
            obj.region = l.indexBelow(2, n[kRegion], "object region");
            obj.category = l.indexBelow(3, n[kCategory], "object category");
            obj.center = vec3(l, 4, "object centre");
            obj.axis0 = vec3(l, 7, "object axis 0");
            obj.axis1 = vec3(l, 10, "object axis 1");
            obj.radii = vec3(l, 13, "object radii");
            l.numbers(16, 24, "object");
            house.objects.push_back(std::move(obj));
            break;
        }
        case kSegment:
            l.integer(1, "segment index");
            l.indexBelow(2, n[kObject], "segment object");
            l.integer(3, "segment id");
            l.numbers(4, 19, "segment");
            break;
        case kSectionCount:
            break;
    }
}

}  // namespace

House parseHouse(std::string_view text, const std::string& nameForErrors) {
    AsciiLines lines(text, nameForErrors);
    if (!lines.next()) throw DataError(nameForErrors, "empty file, expected 'ASCII 1.1'");
    {
        const AsciiLine& l = lines.line();
        if (l.text(0) != "ASCII") l.fail("not a .house file: expected the header 'ASCII 1.1'");
        if (l.size() != 2 || l.text(1) != "1.1")
            l.fail("unsupported .house header, expected 'ASCII 1.1'");
    }
    House house;
    Counts counts;
    if (!lines.next()) throw DataError(nameForErrors, "no H line after the header");
    const int headerLine = lines.lineNumber();
    parseHeader(lines.line(), house, counts);

    int current = -1;
    while (lines.next()) {
        const AsciiLine& l = lines.line();
        const Section s = sectionOf(l, current, counts);
        if (s < current)
            l.fail(fmt::format("{} line after the {} lines (the order is L R P S V P I C O E)",
                               kSectionNames[s], kSectionNames[current]));
        current = s;
        if (counts.seen[s] >= counts.expected[s])
            l.fail(fmt::format("more {} lines ({}) than the H line announces ({})",
                               kSectionNames[s], kSectionLetters[s], counts.expected[s]));
        parseRecord(l, s, counts, house);
        ++counts.seen[s];
    }
    for (int s = 0; s < kSectionCount; ++s) {
        if (counts.seen[s] != counts.expected[s])
            throw DataError(
                nameForErrors,
                fmt::format("line {}: the H line announces {} {}s, the file has {}", headerLine,
                            counts.expected[s], kSectionNames[s], counts.seen[s]));
    }
    return house;
}

House readHouseFile(const std::filesystem::path& path) {
    return parseHouse(readFileBytes(path), path.string());
}

namespace {

class HouseWriter {
  public:
    explicit HouseWriter(const std::string& name) : name_(name) {}

    [[noreturn]] void fail(const std::string& problem) const { throw DataError(name_, problem); }

    std::string token(const std::string& s, std::string_view what) const {
        if (s.empty()) return "-";
        for (char c : s)
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f')
                fail(fmt::format("{} '{}' contains whitespace", what, s));
        return s;
    }

    std::string category(const std::string& s, std::string_view what) const {
        if (s.find('#') != std::string::npos)
            fail(fmt::format("{} '{}' contains '#' (the file's space)", what, s));
        std::string t = s;
        for (char& c : t)
            if (c == ' ') c = '#';
        return token(t, what);
    }

    std::string num(double v, std::string_view what) const {
        if (!std::isfinite(v)) fail(fmt::format("{} is not finite", what));
        return fmt::format("{}", v);
    }

    std::string vec(const Eigen::Vector3d& v, std::string_view what) const {
        return num(v.x(), what) + " " + num(v.y(), what) + " " + num(v.z(), what);
    }

    int index(int i, size_t count, std::string_view what) const {
        if (i < -1 || i >= static_cast<int>(count))
            fail(fmt::format("{} {} is out of range (-1 or 0..{})", what, i,
                             static_cast<int>(count) - 1));
        return i;
    }

  private:
    const std::string& name_;
};

}  // namespace

std::string formatHouse(const House& h, const std::string& nameForErrors) {
    const HouseWriter w(nameForErrors);
    std::string out = "ASCII 1.1\n";
    out += fmt::format("H  {}  {}  0 {} 0 0 0 {} {} {} 0  {}  0 0 0 0 0  {}  {}  0 0 0 0 0\n",
                       w.token(h.name, "house name"), w.token(h.label, "house label"),
                       h.panoramas.size(), h.objects.size(), h.categories.size(), h.regions.size(),
                       h.levels.size(), w.vec(h.boxMin, "house box"), w.vec(h.boxMax, "house box"));
    for (size_t i = 0; i < h.levels.size(); ++i) {
        const HouseLevel& l = h.levels[i];
        int regionCount = 0;
        for (const HouseRegion& r : h.regions) regionCount += r.level == static_cast<int>(i);
        out += fmt::format("L  {}  {}  {}  {}  {}  {}  0 0 0 0 0\n", i, regionCount,
                           w.token(l.label, "level label"), w.vec(l.position, "level position"),
                           w.vec(l.boxMin, "level box"), w.vec(l.boxMax, "level box"));
    }
    for (size_t i = 0; i < h.regions.size(); ++i) {
        const HouseRegion& r = h.regions[i];
        out += fmt::format("R  {} {}  0 0  {}  {}  {}  {}  {}  0 0 0 0\n", i,
                           w.index(r.level, h.levels.size(), "region level"),
                           w.token(r.label, "region label"), w.vec(r.position, "region position"),
                           w.vec(r.boxMin, "region box"), w.vec(r.boxMax, "region box"),
                           w.num(r.height, "region height"));
    }
    for (size_t i = 0; i < h.panoramas.size(); ++i) {
        const HousePanorama& p = h.panoramas[i];
        out += fmt::format("P  {}  {} {}  0  {}  0 0 0 0 0\n", w.token(p.name, "panorama name"), i,
                           w.index(p.region, h.regions.size(), "panorama region"),
                           w.vec(p.position, "panorama position"));
    }
    for (size_t i = 0; i < h.categories.size(); ++i) {
        const HouseCategory& c = h.categories[i];
        out += fmt::format("C  {}  {} {}  {} {}  0 0 0 0 0\n", i, c.mappingIndex,
                           w.category(c.name, "category name"), c.mpcat40Index,
                           w.category(c.mpcat40Name, "mpcat40 name"));
    }
    for (size_t i = 0; i < h.objects.size(); ++i) {
        const HouseObject& o = h.objects[i];
        out += fmt::format("O  {} {} {}  {}  {}  {}  {}  0 0 0 0 0 0 0 0\n", i,
                           w.index(o.region, h.regions.size(), "object region"),
                           w.index(o.category, h.categories.size(), "object category"),
                           w.vec(o.center, "object centre"), w.vec(o.axis0, "object axis 0"),
                           w.vec(o.axis1, "object axis 1"), w.vec(o.radii, "object radii"));
    }
    return out;
}

void writeHouseFile(const std::filesystem::path& path, const House& house) {
    writeFileAtomic(path, formatHouse(house, path.string()));
}

}  // namespace proreff
