#pragma once
// Benchmark challenges: (building, start viewpoint, target object category) with the goal
// viewpoints that count as reaching the target. Stored as one JSON file:
//   {"format":"proreff-challenges","version":1,"data":DATA,"split":"test","seed":S,
//    "challenges":[{"id","scan","start","target","goals":[ids],"multi_floor",
//                   "start_floor","goal_floors":[..],"success_share"}, ...]}
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace proreff {

struct Challenge {
    std::string id;  ///< unique in its file, e.g. "<scan>-3"
    std::string scan;
    std::string start;               ///< viewpoint id (connectivity image_id)
    std::string target;              ///< object category name, as the encoders' encodeText takes it
    std::vector<std::string> goals;  ///< viewpoint ids; any of them reached = success
    bool multiFloor = false;         ///< no goal on the start's floor
    int startFloor = 0;
    std::vector<int> goalFloors;  ///< floor of each goal, same order
    bool floorsRecorded = true;   ///< false: the file had no start_floor / goal_floors
    /// Share of the building's viewpoints where the episode succeeds on arrival (goals and
    /// spins passing the stop test); -1 when unknown (files written before it was recorded).
    double successShare = -1;
};

struct ChallengeSet {
    std::string data;   ///< the data folder they were made from (informative)
    std::string split;  ///< "test", "val", ...
    uint64_t seed = 0;
    std::vector<Challenge> challenges;
};

}  // namespace proreff
