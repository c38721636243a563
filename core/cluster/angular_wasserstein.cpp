#include "core/cluster/angular_wasserstein.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/cluster/hungarian.h"

namespace proreff {
namespace {

void check(const ClusterSummary& s, const char* name) {
    if (s.centroids.rows() == 0)
        throw std::invalid_argument(std::string("angular Wasserstein: summary ") + name +
                                    " has no clusters");
    if (s.sigma.size() != s.centroids.rows())
        throw std::invalid_argument(std::string("angular Wasserstein: summary ") + name + " has " +
                                    std::to_string(s.sigma.size()) + " sigmas for " +
                                    std::to_string(s.centroids.rows()) + " centroids");
}

/// angle(i, j) = 2 atan2(|a_i - b_j|, |a_i + b_j|) on the rows normalised in double: equal to
/// arccos(<a_i, b_j>) but exact near 0 and pi, so identical centroids give exactly 0. The rows
/// are transposed into columns first, so every difference and sum runs over contiguous memory.
Eigen::MatrixXd centroidAngles(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
    const Eigen::MatrixXd ua = a.transpose().cast<double>().colwise().normalized();
    const Eigen::MatrixXd ub = b.transpose().cast<double>().colwise().normalized();
    Eigen::MatrixXd angle(ua.cols(), ub.cols());
    for (Eigen::Index j = 0; j < ub.cols(); ++j)
        for (Eigen::Index i = 0; i < ua.cols(); ++i)
            angle(i, j) =
                2.0 * std::atan2((ua.col(i) - ub.col(j)).norm(), (ua.col(i) + ub.col(j)).norm());
    return angle;
}

}  // namespace

WassersteinMatch angularWassersteinMatch(const ClusterSummary& a, const ClusterSummary& b) {
    check(a, "A");
    check(b, "B");
    if (a.centroids.cols() != b.centroids.cols())
        throw std::invalid_argument("angular Wasserstein: embedding widths differ (" +
                                    std::to_string(a.centroids.cols()) + " vs " +
                                    std::to_string(b.centroids.cols()) + ")");
    const Eigen::MatrixXd angle = centroidAngles(a.centroids, b.centroids);
    const Assignment match = hungarian(angle);

    WassersteinMatch out;
    out.aToB = match.rowToCol;
    double centroids = 0, spreads = 0;
    int pairs = 0;
    for (size_t i = 0; i < match.rowToCol.size(); ++i) {
        const int j = match.rowToCol[i];
        if (j < 0) continue;
        const auto ii = static_cast<Eigen::Index>(i);
        centroids += angle(ii, j);
        spreads += std::abs(static_cast<double>(a.sigma(ii)) - b.sigma(j));
        ++pairs;
    }
    out.centroidTerm = centroids / pairs;
    out.spreadTerm = spreads / pairs;
    out.distance = (centroids + spreads) / pairs;
    return out;
}

double angularWasserstein(const ClusterSummary& a, const ClusterSummary& b) {
    return angularWassersteinMatch(a, b).distance;
}

}  // namespace proreff
