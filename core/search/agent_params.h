#pragma once
// Every parameter of the agents, with the paper's values as defaults. `proreff search` exposes
// each as a flag.
#include <cstdint>
#include <string>
#include <vector>

namespace proreff {

struct AgentParams {
    // ProReFF (the paper's agent)
    double tau = 0.3;                     ///< exploit when the map's best similarity exceeds it
    std::vector<double> radii{0.1, 1.0};  ///< context levels: field query sphere radii, metres
    int sphereOffsets = 1000;             ///< offsets sampled per sphere
    int clusters = 10;                    ///< K for predictions and for every cell
    double epsilon = 0.05;                ///< running-best tolerance across levels
    std::string model;                    ///< trained field (.safetensors), required by proreff
    /// The empirical ceiling's table (`proreff ceiling`), required by proreff-empirical.
    std::string empiricalTable;
    size_t clusterSampleCap = 4096;  ///< K-means subsample cap per cell / prediction set
    int clusterIterations = 50;      ///< K-means iteration cap per cell / prediction set
    double clusterTolerance = 0.01;  ///< K-means stops when <= this share of points move
    bool warmStart = true;           ///< recluster a changed cell from its last centroids
    double cameraHeight = 1.5;       ///< camera above its floor; floor z = median camera z - it
    double floorSlack = 0.3;         ///< points this far below a floor's ground are on it
    /// Worker threads inside one agent (cell K-means, prediction K-means, the map's similarity
    /// scan); 0 = all hardware threads. `search` sets 1 when it runs episodes in parallel.
    int threads = 0;
    // The semantic map (ProReFF, and the map-based baselines)
    double cellSize = 3.0;          ///< metres
    double visitRadius = 1.5;       ///< points this close to a visited viewpoint: visited
    double cellVisitedShare = 0.8;  ///< a cell is visited at this share of visited points
    double voxel = 0.10;            ///< merge points per voxel (metres); 0 keeps every one
    // Baselines
    double cowThreshold = 0.3;  ///< CLIP-on-Wheels: go to a frontier point above it
    uint64_t seed = 0;          ///< for random choices (per episode: mixed with it)
};

}  // namespace proreff
