#pragma once
// Spherical K-means: K-means on the unit sphere with cosine similarity. Points are rows of an
// n x E row-major matrix (float32, or float16 bit patterns converted in blocks); each row is
// used as x / |x|, so inputs need not be exactly unit (float16 rounding).
//
// Algorithm (deterministic for a seed, independent of the thread count):
//  1. Sample: when n > sampleCap, a seeded uniform subsample of max(sampleCap, K) distinct rows
//     (in index order) is clustered; otherwise all rows are.
//  2. Seeding, unless initial centroids are given: greedy k-means++ with the cosine distance
//     d(x, c) = 1 - <x, c>, on a seeded uniform subset of min(sample, max(1024, 32 K)) sample
//     points (it stays in cache). The first centre is a uniform draw; for each next one the
//     candidates are the point farthest from the chosen centres (largest d, lowest index) and
//     2 + floor(ln K) points drawn with probability proportional to d to the nearest chosen
//     centre, and the candidate giving the lowest sum of those d is kept. For unit vectors
//     |x - c|^2 = 2 d, so this is scikit-learn's greedy k-means++ in the chordal metric plus
//     the farthest point, which keeps two centres from landing in one diffuse cluster while a
//     lone outlier still loses to a candidate inside a cluster. When every d is 0
//     (duplicates) the draws are uniform.
//  3. Lloyd iterations: assign each point to the centroid of largest dot product (lowest index
//     on ties), then centroid = normalised mean of its points. A cluster left empty (or whose
//     mean is the zero vector) is re-seeded with the point farthest (largest angle) from its
//     own centroid among clusters with more than one point. Stops when at most
//     tolerance * (sample size) points changed cluster in an assignment, or after maxIterations
//     updates. With restarts > 1, steps 2-3 are repeated (the seed stream continues) and the
//     run with the lowest sum over the sample of 1 - <x, c> is kept (the first on ties).
//  4. Every one of the n rows is assigned to the final centroids (centroids are not recomputed
//     from the full set); with assignAll = false only the sample's assignment is kept.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace proreff {

struct KMeansOptions {
    /// Number of clusters. Default 10.
    int k = 10;
    /// Maximum number of centroid updates. Default 50.
    int maxIterations = 50;
    /// Seed of the subsample and of the k-means++ draws. Default 0.
    uint64_t seed = 0;
    /// Stop when at most this fraction of the clustered points changed cluster. Default 0
    /// (stop only when no point changed).
    double tolerance = 0.0;
    /// Cluster a subsample of at most this many points, then assign all; 0 = no cap.
    /// Default 4096.
    size_t sampleCap = 4096;
    /// Seedings (each followed by Lloyd iterations on the sample); the run with the lowest sum
    /// of 1 - cos over the sample is kept. Default 1. Ignored with initialCentroids.
    int restarts = 1;
    /// Worker threads; <= 0: hardware threads. Results do not depend on it.
    int threads = 0;
    /// Optional K x E starting centroids (normalised before use) instead of k-means++, e.g. to
    /// warm-start from a previous clustering. Empty (default): k-means++.
    Eigen::MatrixXf initialCentroids;
    /// True: assignment, angles and sizes cover all n rows. False: when a subsample was
    /// clustered they cover only its rows (KMeansResult::sampled of them, in index order),
    /// skipping a pass over the whole set; rows outside the sample are then not checked for a
    /// zero or non-finite norm. Default true.
    bool assignAll = true;
};

struct KMeansResult {
    /// K x E, unit rows.
    Eigen::MatrixXf centroids;
    /// Cluster of each of the n input rows (of the sample rows only with assignAll = false).
    std::vector<int> assignment;
    /// Geodesic angle (radians) between each input row x / |x| and its centroid (accurate to
    /// ~1e-5, exact near 0; see cluster_kernel.h).
    std::vector<float> angles;
    /// Number of assigned rows per cluster (sums to n, or to `sampled` with assignAll = false;
    /// a cluster may be empty only when the data has fewer than K distinct directions).
    std::vector<int> sizes;
    /// Sum over the clustered sample of 1 - <x, c> in the kept run (its objective).
    double inertia = 0.0;
    /// Centroid updates performed (in the kept run).
    int iterations = 0;
    /// True when the stopping rule was met before maxIterations.
    bool converged = false;
    /// Number of points clustered in steps 2-3.
    size_t sampled = 0;
};

/// Clusters n rows of dim floats (row-major, contiguous). Throws std::invalid_argument on
/// n == 0, dim < 1, K < 1, K > n, maxIterations < 1, restarts < 1, tolerance outside [0, 1),
/// initial centroids not K x E or with a zero row, or a row of zero or non-finite norm (the message
/// names the row).
KMeansResult sphericalKMeans(const float* rows, size_t n, int dim, const KMeansOptions& options);
/// The same on float16 bit patterns; converted to float in blocks (equal to converting the
/// whole array first and calling the float overload).
KMeansResult sphericalKMeans(const uint16_t* halves, size_t n, int dim,
                             const KMeansOptions& options);
/// The same on the n columns of an E x n matrix (column-major storage is exactly the n x E
/// row-major block the float overload reads: no copy).
KMeansResult sphericalKMeans(const Eigen::MatrixXf& columns, const KMeansOptions& options);

}  // namespace proreff
