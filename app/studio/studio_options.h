#pragma once
// What `proreff view` was asked to open and how to show it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>
#include "core/features/encoder_role.h"

namespace proreff::app {

struct StudioOptions {
    std::filesystem::path data;  ///< data folder; empty: an empty studio
    std::string scan;            ///< default: the first of scans.txt
    std::string encoder = kDinoRole;
    std::filesystem::path model;  ///< trained field (optional)
    std::filesystem::path base;   ///< a second field shown beside it (optional)
    std::filesystem::path runs;   ///< run folder of `proreff search`: replayed in the agents mode
    std::filesystem::path challenges;  ///< challenge file: agents run on it live; --human assigns
                                       ///< from it
    std::string challenge;             ///< challenge id; default: the first
    std::vector<std::string> agents;   ///< 2-4 agents (live) or a filter of the run's (replay)
    std::string backend = "auto";      ///< auto | glfw | osmesa
    int width = 1280, height = 720;
    std::filesystem::path screenshot;  ///< written after the script (or a few frames)
    std::filesystem::path script;      ///< one action per line
    /// Notices go to the status bar and stdout, or (a benchmark keeping stdout for its figures)
    /// stderr. Default stdout.
    bool noticesOnStderr = false;
    // The human-baseline mode (--human).
    bool human = false;
    std::string participant;                      ///< given: skip the ID entry
    std::filesystem::path sessions = "sessions";  ///< session files folder
    int count = 20;                               ///< challenges per participant
    /// Challenge file the practice is drawn from (default: the study's file); its challenge
    /// must lie in a building the participant is not assigned.
    std::filesystem::path practice;
    uint64_t seed = 0;  ///< assignment seed of new sessions
};

}  // namespace proreff::app
