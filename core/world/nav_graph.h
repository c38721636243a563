#pragma once
// The navigation graph of one building: nodes are the INCLUDED viewpoints of a connectivity
// file, undirected edges join two included viewpoints with a walkable straight link
// (`unobstructed`, symmetrised with OR), weighted by the Euclidean distance of their positions.
// Immutable after construction; all const members are safe to call from several threads.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/world/viewpoint.h"

namespace proreff {

class NavGraph {
  public:
    struct Neighbour {
        int node;
        double length;  ///< metres
    };
    struct Edge {
        int a, b;  ///< a < b
        double length;
    };

    NavGraph() = default;
    /// Viewpoints in file order (their `unobstructed` lists index the same order); a link to an
    /// index outside the list or to an excluded viewpoint is ignored, self-links too.
    explicit NavGraph(const std::vector<Viewpoint>& viewpoints);

    int nodeCount() const { return static_cast<int>(ids_.size()); }
    int edgeCount() const { return static_cast<int>(edges_.size()); }
    /// Included pairs whose `unobstructed` flags disagree (each counted once).
    int asymmetricPairs() const { return asymmetricPairs_; }

    /// Neighbours of `node`, sorted by node index. Precondition: 0 <= node < nodeCount().
    const std::vector<Neighbour>& neighbours(int node) const { return adjacency_.at(node); }
    /// Whether a and b share an edge.
    bool adjacent(int a, int b) const;
    /// Length of the edge a-b; +inf when they are not adjacent.
    double edgeLength(int a, int b) const;

    /// The node of an image_id; -1 if unknown or not included.
    int nodeOf(std::string_view id) const;
    /// The node of a viewpoint given by its index in the file; -1 if not included / out of range.
    int nodeOfFileIndex(int fileIndex) const;
    /// The viewpoint's index in the file.
    int fileIndex(int node) const { return fileIndex_.at(node); }
    const std::string& id(int node) const { return ids_.at(node); }
    const Eigen::Vector3d& position(int node) const { return positions_.at(node); }

    /// Shortest-path distance (metres) from `node` to every node; +inf where unreachable.
    /// Rows are computed once (Dijkstra, binary heap) and cached.
    std::vector<double> distancesFrom(int node) const { return distanceRow(node); }
    /// The cached row of distancesFrom(node), valid as long as the graph.
    const std::vector<double>& distanceRow(int node) const;
    /// Shortest-path distance a -> b; +inf when unreachable.
    double distance(int a, int b) const { return distanceRow(a).at(b); }
    /// Nodes of a shortest path from a to b, both included ({a} when a == b); empty if
    /// unreachable.
    std::vector<int> shortestPath(int a, int b) const;
    /// Sum of the edge lengths along `path` (0 for fewer than 2 nodes; a node repeated in a row
    /// adds 0). Throws std::invalid_argument when two consecutive nodes are not adjacent or a
    /// node is out of range.
    double pathLength(const std::vector<int>& path) const;

    /// Connected-component label per node: 0..componentCount()-1, numbered in order of each
    /// component's lowest node.
    const std::vector<int>& componentLabels() const { return components_; }
    int componentCount() const { return componentCount_; }

    const std::vector<Edge>& edges() const { return edges_; }
    /// Length of every edge, in edges() order.
    std::vector<double> edgeLengths() const;
    /// Degree of every node.
    std::vector<int> degrees() const;

  private:
    struct Cache;
    void checkNode(int node) const;

    std::vector<std::string> ids_;
    std::vector<Eigen::Vector3d> positions_;
    std::vector<int> fileIndex_;
    std::vector<int> nodeOfFileIndex_;
    std::unordered_map<std::string, int> nodeOfId_;
    std::vector<std::vector<Neighbour>> adjacency_;
    std::vector<Edge> edges_;
    std::vector<int> components_;
    int componentCount_ = 0;
    int asymmetricPairs_ = 0;
    /// Lazily filled shortest-path rows; shared by copies (the graph is immutable).
    std::shared_ptr<Cache> cache_;
};

}  // namespace proreff
