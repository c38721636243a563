#include "core/cluster/angular_stats.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/cluster/cluster_kernel.h"

namespace proreff {
namespace {

void checkAssignment(int a, int k) {
    if (a < 0 || a >= k)
        throw std::invalid_argument("angular sigma: assignment " + std::to_string(a) +
                                    " is outside [0, " + std::to_string(k) + ")");
}

}  // namespace

Eigen::VectorXf angularSigmaFromAngles(const std::vector<float>& angles,
                                       const std::vector<int>& assignment, int k) {
    if (angles.size() != assignment.size())
        throw std::invalid_argument("angular sigma: " + std::to_string(angles.size()) +
                                    " angles for " + std::to_string(assignment.size()) +
                                    " assignments");
    if (k < 0) throw std::invalid_argument("angular sigma: K must be >= 0");
    std::vector<double> sum(static_cast<size_t>(k), 0.0);
    std::vector<size_t> count(static_cast<size_t>(k), 0);
    for (size_t i = 0; i < angles.size(); ++i) {
        const int a = assignment[i];
        checkAssignment(a, k);
        const double theta = angles[i];
        sum[a] += theta * theta;
        ++count[a];
    }
    Eigen::VectorXf sigma(k);
    for (int j = 0; j < k; ++j)
        sigma(j) = count[j] ? static_cast<float>(std::sqrt(sum[j] / count[j])) : 0.f;
    return sigma;
}

Eigen::VectorXf angularSigma(const float* rows, size_t n, int dim, const Eigen::MatrixXf& centroids,
                             const std::vector<int>& assignment) {
    if (assignment.size() != n)
        throw std::invalid_argument("angular sigma: " + std::to_string(assignment.size()) +
                                    " assignments for " + std::to_string(n) + " rows");
    if (centroids.cols() != dim)
        throw std::invalid_argument("angular sigma: centroids have " +
                                    std::to_string(centroids.cols()) + " columns, rows " +
                                    std::to_string(dim));
    const int k = static_cast<int>(centroids.rows());
    using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    RowMat unit = centroids;
    if (cluster_kernel::normalizeRows(unit.data(), static_cast<size_t>(k), dim) <
        static_cast<size_t>(k))
        throw std::invalid_argument("angular sigma: a centroid has a zero or non-finite norm");
    std::vector<float> x(static_cast<size_t>(dim)), angles(n);
    for (size_t i = 0; i < n; ++i) {
        checkAssignment(assignment[i], k);
        std::copy_n(rows + i * static_cast<size_t>(dim), dim, x.begin());
        if (cluster_kernel::normalizeRows(x.data(), 1, dim) != 1)
            throw std::invalid_argument("angular sigma: row " + std::to_string(i) +
                                        " has a zero or non-finite norm");
        angles[i] = cluster_kernel::unitAngle(x.data(), unit.row(assignment[i]).data(), dim);
    }
    return angularSigmaFromAngles(angles, assignment, k);
}

}  // namespace proreff
