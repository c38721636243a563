#include "core/synthhouse/floor_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/synthhouse/catalogue.h"

namespace proreff {

namespace {

constexpr double kLane = 1.1;     // width of one lane of steps
constexpr double kLanding = 1.2;  // depth of a landing at each end of the stairwell
constexpr double kTread = 0.26;
constexpr double kEps = 1e-6;

int risesFor(double levelHeight) {
    return static_cast<int>(std::lround(levelHeight / 0.18));
}

struct BandRoom {
    std::string code;
    double width;
};

/// Splits [x0, x1] into rooms drawn from `wanted` (consumed from the front).
std::vector<BandRoom> fillBand(double length, std::vector<std::string>& wanted, Rng& rng) {
    const auto& cat = synthCatalogue();
    std::vector<BandRoom> out;
    double left = length;
    while (!wanted.empty() && left >= 1.3) {
        const RoomType& t = cat.room(wanted.front());
        const double lo = t.minSide, hi = std::min(t.maxSide, left);
        if (hi < lo) {
            // Too little room left for this type: try a later, smaller one.
            auto it = std::find_if(wanted.begin(), wanted.end(), [&](const std::string& c) {
                return cat.room(c).minSide <= left;
            });
            if (it == wanted.end()) break;
            std::rotate(wanted.begin(), it, it + 1);
            continue;
        }
        const double w = rng.uniform(lo, hi);
        out.push_back({wanted.front(), w});
        wanted.erase(wanted.begin());
        left -= w;
    }
    if (out.empty()) out.push_back({"c", length});
    // Stretch the rooms to fill the band exactly.
    double sum = 0;
    for (const auto& r : out) sum += r.width;
    for (auto& r : out) r.width *= length / sum;
    return out;
}

std::vector<std::string> programme(int level, int levels, bool garage, Rng& rng) {
    std::vector<std::string> core, extra;
    if (levels == 1) {
        core = {"k", "l", "b", "a", "d", "b"};
        extra = {"o", "t", "j", "b", "f", "c"};
    } else if (level == 0) {
        core = {"k", "l", "d", "t"};
        extra = {"f", "o", "j", "b", "c", "u"};
        if (garage) core.insert(core.begin(), "g");
    } else {
        core = {"b", "a", "b"};
        extra = {"b", "o", "a", "f", "c", "t", "j"};
    }
    rng.shuffle(extra);
    core.insert(core.end(), extra.begin(), extra.end());
    return core;
}

std::string backRoomFor(const std::string& front, Rng& rng) {
    if (front == "b") return rng.chance(0.5) ? "a" : "c";
    if (front == "k") return "u";
    if (front == "a" || front == "o") return "c";
    return rng.chance(0.5) ? "c" : "u";
}

struct Shared {
    bool alongY = false;
    double coord = 0, lo = 0, hi = 0;
    double length() const { return hi - lo; }
};

bool sharedEdge(const Rect& a, const Rect& b, Shared& s) {
    auto overlap = [&](double a0, double a1, double b0, double b1) {
        s.lo = std::max(a0, b0);
        s.hi = std::min(a1, b1);
        return s.hi - s.lo > kEps;
    };
    if (std::abs(a.x1 - b.x0) < kEps || std::abs(a.x0 - b.x1) < kEps) {
        s.alongY = true;
        s.coord = std::abs(a.x1 - b.x0) < kEps ? a.x1 : a.x0;
        return overlap(a.y0, a.y1, b.y0, b.y1);
    }
    if (std::abs(a.y1 - b.y0) < kEps || std::abs(a.y0 - b.y1) < kEps) {
        s.alongY = false;
        s.coord = std::abs(a.y1 - b.y0) < kEps ? a.y1 : a.y0;
        return overlap(a.x0, a.x1, b.x0, b.x1);
    }
    return false;
}

bool isOpenPlanPair(const std::string& a, const std::string& b) {
    static const std::vector<std::pair<std::string, std::string>> pairs = {
        {"k", "d"}, {"d", "l"}, {"l", "f"}, {"k", "f"}, {"d", "f"}, {"l", "k"}};
    for (const auto& [x, y] : pairs)
        if ((a == x && b == y) || (a == y && b == x)) return true;
    return false;
}

class DoorMaker {
  public:
    DoorMaker(Scene& s, Rng& rng) : s_(s), rng_(rng) {}

    /// A door (or archway) between rooms a and b on their shared edge; false when it cannot fit.
    bool connect(int a, int b, double width, bool frame) {
        Shared e;
        if (!sharedEdge(s_.rooms[a].rect, s_.rooms[b].rect, e)) return false;
        const double margin = 0.2;
        if (e.length() < 0.8 + 2 * margin) return false;
        width = std::min(width, e.length() - 2 * margin);
        const double c = rng_.uniform(e.lo + margin + width / 2, e.hi - margin - width / 2);
        add(a, b, e, c - width / 2, c + width / 2, frame);
        return true;
    }
    void add(int a, int b, const Shared& e, double lo, double hi, bool frame) {
        Door d;
        d.level = s_.rooms[a].level;
        d.alongY = e.alongY;
        d.coord = e.coord;
        d.lo = lo;
        d.hi = hi;
        d.frame = frame;
        d.top = frame ? 2.1 : std::min(2.3, s_.ceiling - 0.15);
        d.roomA = a;
        d.roomB = b;
        s_.doors.push_back(d);
        link(a, b);
    }
    bool linked(int a, int b) { return find(a) == find(b); }

  private:
    int find(int i) {
        if (static_cast<int>(parent_.size()) <= i) {
            const size_t old = parent_.size();
            parent_.resize(static_cast<size_t>(i) + 1);
            std::iota(parent_.begin() + static_cast<long>(old), parent_.end(),
                      static_cast<int>(old));
        }
        while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
        return i;
    }
    void link(int a, int b) { parent_[find(a)] = find(b); }

    Scene& s_;
    Rng& rng_;
    std::vector<int> parent_;
};

void connectLevel(Scene& s, int level, int hall, int entry, int stair, DoorMaker& doors, Rng& rng) {
    std::vector<int> rooms;
    for (int i = 0; i < static_cast<int>(s.rooms.size()); ++i)
        if (s.rooms[i].level == level) rooms.push_back(i);
    auto code = [&](int i) { return s.rooms[i].code; };
    // Rooms on the hallway (or entry) open onto it.
    for (int r : rooms) {
        if (r == hall || r == entry || r == stair) continue;
        Shared eh, ee;
        const bool onHall = sharedEdge(s.rooms[r].rect, s.rooms[hall].rect, eh);
        const bool onEntry = entry >= 0 && sharedEdge(s.rooms[r].rect, s.rooms[entry].rect, ee);
        if (!onHall && !onEntry) continue;
        const int to = (onHall && (!onEntry || eh.length() >= ee.length())) ? hall : entry;
        const bool open = (code(r) == "l" || code(r) == "f" || code(r) == "d") && rng.chance(0.4);
        doors.connect(r, to, open ? rng.uniform(1.3, 2.0) : rng.uniform(0.85, 0.95), !open);
    }
    // Open-plan living spaces and en-suite bathrooms.
    for (size_t i = 0; i < rooms.size(); ++i)
        for (size_t j = i + 1; j < rooms.size(); ++j) {
            const int a = rooms[i], b = rooms[j];
            if (isOpenPlanPair(code(a), code(b)) && rng.chance(0.65))
                doors.connect(a, b, rng.uniform(1.4, 2.2), false);
            else if (((code(a) == "b" && code(b) == "a") || (code(a) == "a" && code(b) == "b")) &&
                     rng.chance(0.3))
                doors.connect(a, b, 0.85, true);
        }
    // Whatever is still cut off joins a neighbour that is already reachable.
    for (int pass = 0; pass < 8; ++pass) {
        bool changed = false;
        for (int r : rooms) {
            if (r == stair || doors.linked(r, hall)) continue;
            int best = -1;
            double bestLen = 0;
            for (int o : rooms) {
                Shared e;
                if (o == stair || o == r || !doors.linked(o, hall)) continue;
                if (sharedEdge(s.rooms[r].rect, s.rooms[o].rect, e) && e.length() > bestLen) {
                    best = o;
                    bestLen = e.length();
                }
            }
            if (best >= 0 && doors.connect(r, best, 0.85, true)) changed = true;
        }
        if (!changed) break;
    }
}

}  // namespace

Eigen::Vector2d stairwellSize(double levelHeight) {
    const int rises = risesFor(levelHeight);
    return {(rises - 1) * kTread + 2 * kLanding, 2 * kLane};
}

Scene layoutBuilding(const BuildingSpec& spec, Rng& rng) {
    spec.validate();
    Scene s;
    s.levels = spec.floors;
    s.ceiling = rng.uniform(2.5, 2.8);
    s.levelHeight = s.ceiling + 0.2;
    const bool multi = spec.floors > 1;
    const Eigen::Vector2d stair = stairwellSize(s.levelHeight);
    const double stairLen = multi ? stair.x() : 0.0;

    double width = rng.uniform(spec.minWidth, spec.maxWidth);
    if (multi) width = std::max(width, stairLen + 3.0);
    const double bandS = std::max(rng.uniform(spec.minBand, spec.maxBand), multi ? 2.6 : 0.0);
    const double bandN = rng.uniform(spec.minBand, spec.maxBand);
    const double hall = rng.uniform(spec.minHall, spec.maxHall);
    const double yS = bandS, yN = bandS + hall;
    s.width = width;
    s.depth = yN + bandN;
    s.holes.assign(static_cast<size_t>(s.levels), {});
    s.landings.assign(static_cast<size_t>(s.levels), Eigen::Vector2d::Zero());
    const bool garage = rng.chance(spec.garageChance);
    const auto& cat = synthCatalogue();

    DoorMaker doors(s, rng);
    auto addRoom = [&](const std::string& code, int level, Rect r) {
        s.rooms.push_back({code, level, r, -1});
        return static_cast<int>(s.rooms.size()) - 1;
    };

    for (int level = 0; level < s.levels; ++level) {
        // Hallway (with an entry foyer at its east end on the ground floor).
        int hallRoom, entry = -1;
        const bool foyer = level == 0 && width >= 8.0;
        const double foyerLen = foyer ? rng.uniform(2.2, 3.0) : 0.0;
        hallRoom = addRoom("h", level, {0, yS, width - foyerLen, yN});
        if (foyer) {
            entry = addRoom("e", level, {width - foyerLen, yS, width, yN});
            Shared e;
            sharedEdge(s.rooms[hallRoom].rect, s.rooms[entry].rect, e);
            doors.add(hallRoom, entry, e, yS + 0.1, yN - 0.1, false);
        }
        // Stairwell at the west end of the south band.
        int stairRoom = -1;
        if (multi) {
            const bool back = bandS - stair.y() >= 1.3;
            stairRoom = addRoom("s", level, {0, back ? yS - stair.y() : 0, stairLen, yS});
            if (back) {
                const std::string code = level == 0 ? (rng.chance(0.5) ? "j" : "u") : "c";
                addRoom(code, level, {0, 0, stairLen, yS - stair.y()});
            }
            const bool westLanding = level % 2 == 0;
            const double lx = westLanding ? kLanding / 2 : stairLen - kLanding / 2;
            s.landings[level] = {lx, yS - kLane};
            Shared e;
            sharedEdge(s.rooms[stairRoom].rect, s.rooms[hallRoom].rect, e);
            doors.add(stairRoom, hallRoom, e, lx - 0.5, lx + 0.5, false);
        }
        // The two bands of rooms.
        std::vector<std::string> wanted = programme(level, s.levels, garage, rng);
        struct Band {
            double x0, x1, y0, y1;
            bool south;
        };
        std::vector<Band> bands = {{stairLen, width, 0, yS, true}, {0, width, yN, s.depth, false}};
        // Alternate: the garage and kitchen go to the south band, the living room north.
        std::vector<std::string> southWanted, northWanted;
        double southLeft = width - stairLen, northLeft = width;
        for (const auto& c : wanted) {
            const double w = 0.5 * (cat.room(c).minSide + std::min(cat.room(c).maxSide, 5.0));
            if (southLeft >= northLeft) {
                southWanted.push_back(c);
                southLeft -= w;
            } else {
                northWanted.push_back(c);
                northLeft -= w;
            }
        }
        for (const Band& b : bands) {
            auto& list = b.south ? southWanted : northWanted;
            const auto rooms = fillBand(b.x1 - b.x0, list, rng);
            double x = b.x0;
            for (const auto& br : rooms) {
                const double x1 = (&br == &rooms.back()) ? b.x1 : x + br.width;
                const RoomType& t = cat.room(br.code);
                const double bandDepth = b.y1 - b.y0;
                if (bandDepth > t.maxSide + 0.3 && bandDepth - t.maxSide >= 1.3) {
                    const double front = rng.uniform(std::max(t.minSide, bandDepth - 2.4),
                                                     std::min(t.maxSide, bandDepth - 1.3));
                    const double split = b.south ? b.y1 - front : b.y0 + front;
                    const std::string backCode = backRoomFor(br.code, rng);
                    if (b.south) {
                        addRoom(br.code, level, {x, split, x1, b.y1});
                        addRoom(backCode, level, {x, b.y0, x1, split});
                    } else {
                        addRoom(br.code, level, {x, b.y0, x1, split});
                        addRoom(backCode, level, {x, split, x1, b.y1});
                    }
                } else {
                    addRoom(br.code, level, {x, b.y0, x1, b.y1});
                }
                x = x1;
            }
        }
        connectLevel(s, level, hallRoom, entry, stairRoom, doors, rng);
        if (multi && level + 1 < s.levels) {
            StairFlight f;
            f.fromLevel = level;
            f.room = stairRoom;
            f.rises = risesFor(s.levelHeight);
            f.rise = s.levelHeight / f.rises;
            f.upPositiveX = level % 2 == 0;
            const double laneY0 = f.upPositiveX ? yS - 2 * kLane : yS - kLane;
            f.lane = {kLanding, laneY0, stairLen - kLanding, laneY0 + kLane};
            s.flights.push_back(f);
            s.holes[static_cast<size_t>(level + 1)].push_back(f.lane);
        }
    }
    return s;
}

}  // namespace proreff
