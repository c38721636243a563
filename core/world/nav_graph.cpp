#include "core/world/nav_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <queue>
#include <stdexcept>

namespace proreff {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

struct NavGraph::Cache {
    explicit Cache(int n) : once(new std::once_flag[n]), distance(n), predecessor(n) {}
    std::unique_ptr<std::once_flag[]> once;
    std::vector<std::vector<double>> distance;
    std::vector<std::vector<int>> predecessor;  ///< previous node on a shortest path; -1 none
};

NavGraph::NavGraph(const std::vector<Viewpoint>& viewpoints) {
    const int count = static_cast<int>(viewpoints.size());
    nodeOfFileIndex_.assign(count, -1);
    for (int i = 0; i < count; ++i) {
        if (!viewpoints[i].included) continue;
        nodeOfFileIndex_[i] = static_cast<int>(ids_.size());
        nodeOfId_.emplace(viewpoints[i].id, static_cast<int>(ids_.size()));
        ids_.push_back(viewpoints[i].id);
        positions_.push_back(viewpoints[i].position());
        fileIndex_.push_back(i);
    }
    const int n = nodeCount();
    auto links = [&](int i, int j) {
        const auto& u = viewpoints[i].unobstructed;
        return j < static_cast<int>(u.size()) && u[j];
    };
    adjacency_.resize(n);
    for (int a = 0; a < n; ++a) {
        for (int b = a + 1; b < n; ++b) {
            const bool ab = links(fileIndex_[a], fileIndex_[b]);
            const bool ba = links(fileIndex_[b], fileIndex_[a]);
            if (ab != ba) ++asymmetricPairs_;
            if (!ab && !ba) continue;
            const double length = (positions_[a] - positions_[b]).norm();
            edges_.push_back({a, b, length});
            adjacency_[a].push_back({b, length});
            adjacency_[b].push_back({a, length});
        }
    }
    for (auto& list : adjacency_)
        std::sort(list.begin(), list.end(),
                  [](const Neighbour& x, const Neighbour& y) { return x.node < y.node; });

    components_.assign(n, -1);
    std::vector<int> stack;
    for (int start = 0; start < n; ++start) {
        if (components_[start] >= 0) continue;
        components_[start] = componentCount_;
        stack.push_back(start);
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            for (const Neighbour& nb : adjacency_[u]) {
                if (components_[nb.node] >= 0) continue;
                components_[nb.node] = componentCount_;
                stack.push_back(nb.node);
            }
        }
        ++componentCount_;
    }
    if (n > 0) cache_ = std::make_shared<Cache>(n);
}

void NavGraph::checkNode(int node) const {
    if (node < 0 || node >= nodeCount())
        throw std::out_of_range("NavGraph: node " + std::to_string(node) + " out of range (" +
                                std::to_string(nodeCount()) + " nodes)");
}

bool NavGraph::adjacent(int a, int b) const {
    return std::isfinite(edgeLength(a, b));
}

double NavGraph::edgeLength(int a, int b) const {
    checkNode(a);
    checkNode(b);
    const auto& list = adjacency_[a];
    auto it = std::lower_bound(list.begin(), list.end(), b,
                               [](const Neighbour& x, int node) { return x.node < node; });
    return it != list.end() && it->node == b ? it->length : kInf;
}

int NavGraph::nodeOf(std::string_view id) const {
    auto it = nodeOfId_.find(std::string(id));
    return it == nodeOfId_.end() ? -1 : it->second;
}

int NavGraph::nodeOfFileIndex(int index) const {
    if (index < 0 || index >= static_cast<int>(nodeOfFileIndex_.size())) return -1;
    return nodeOfFileIndex_[index];
}

const std::vector<double>& NavGraph::distanceRow(int source) const {
    checkNode(source);
    Cache& c = *cache_;
    std::call_once(c.once[source], [&] {
        const int n = nodeCount();
        std::vector<double> dist(n, kInf);
        std::vector<int> pred(n, -1);
        using Item = std::pair<double, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
        dist[source] = 0;
        heap.push({0.0, source});
        while (!heap.empty()) {
            const auto [d, u] = heap.top();
            heap.pop();
            if (d > dist[u]) continue;
            for (const Neighbour& nb : adjacency_[u]) {
                const double candidate = d + nb.length;
                if (candidate < dist[nb.node]) {
                    dist[nb.node] = candidate;
                    pred[nb.node] = u;
                    heap.push({candidate, nb.node});
                }
            }
        }
        c.distance[source] = std::move(dist);
        c.predecessor[source] = std::move(pred);
    });
    return c.distance[source];
}

std::vector<int> NavGraph::shortestPath(int a, int b) const {
    checkNode(b);
    if (!std::isfinite(distanceRow(a)[b])) return {};
    const std::vector<int>& pred = cache_->predecessor[a];
    std::vector<int> path{b};
    while (path.back() != a) path.push_back(pred[path.back()]);
    std::reverse(path.begin(), path.end());
    return path;
}

double NavGraph::pathLength(const std::vector<int>& path) const {
    for (int node : path)
        if (node < 0 || node >= nodeCount())
            throw std::invalid_argument("NavGraph::pathLength: node " + std::to_string(node) +
                                        " out of range");
    double total = 0;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
        if (path[k] == path[k + 1]) continue;
        const double length = edgeLength(path[k], path[k + 1]);
        if (!std::isfinite(length))
            throw std::invalid_argument("NavGraph::pathLength: nodes " + std::to_string(path[k]) +
                                        " and " + std::to_string(path[k + 1]) +
                                        " are not adjacent");
        total += length;
    }
    return total;
}

std::vector<double> NavGraph::edgeLengths() const {
    std::vector<double> out;
    out.reserve(edges_.size());
    for (const Edge& e : edges_) out.push_back(e.length);
    return out;
}

std::vector<int> NavGraph::degrees() const {
    std::vector<int> out;
    out.reserve(adjacency_.size());
    for (const auto& list : adjacency_) out.push_back(static_cast<int>(list.size()));
    return out;
}

}  // namespace proreff
