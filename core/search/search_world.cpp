#include "core/search/search_world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "core/data/data_profile.h"
#include "core/data/text_side.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/similarity.h"
#include "core/io/float16.h"
#include "core/matterport/house_lookup.h"
#include "core/util/parallel.h"
#include "core/world/building.h"
#include "core/world/data_folder.h"

namespace proreff {

namespace fs = std::filesystem;

struct SearchWorld::EncoderData {
    std::string name;
    fs::path dir;
    std::unique_ptr<StoredFeatureCloud> cloud;
    std::vector<PointRange> ranges;  ///< per graph node
    std::unique_ptr<TextSide> text;  ///< made on the first text query
    std::map<std::string, Eigen::VectorXf> texts;
    struct Similarities {
        std::once_flag once;
        std::vector<float> values;
    };
    std::map<std::string, std::shared_ptr<Similarities>> similarities;
    std::once_flag imagesOnce;
    ImageEmbeddings images;
};

namespace {

/// Point ranges per graph node from a cloud written viewpoint by viewpoint. Throws DataError
/// naming the cloud when a viewpoint id is not in the connectivity file, a graph node is missing
/// from the cloud, or a viewpoint's points are not contiguous.
std::vector<PointRange> pointRanges(const StoredFeatureCloud& cloud, const fs::path& dir,
                                    const NavGraph& graph,
                                    const std::vector<Viewpoint>& viewpoints) {
    const std::string name = (dir / "meta.json").string();
    std::set<std::string> fileIds;
    for (const Viewpoint& v : viewpoints) fileIds.insert(v.id);
    const auto& ids = cloud.meta().viewpoints;
    std::vector<int> nodeOfMeta(ids.size(), -1);
    std::vector<bool> listed(size_t(graph.nodeCount()), false);
    for (size_t i = 0; i < ids.size(); ++i) {
        if (!fileIds.count(ids[i]))
            throw DataError(name, "viewpoint '" + ids[i] +
                                      "' is not in the connectivity file (re-run extract)");
        nodeOfMeta[i] = graph.nodeOf(ids[i]);  // -1: an excluded viewpoint, its points unused
        if (nodeOfMeta[i] >= 0) listed[size_t(nodeOfMeta[i])] = true;
    }
    for (int n = 0; n < graph.nodeCount(); ++n)
        if (!listed[size_t(n)])
            throw DataError(name, "viewpoint '" + graph.id(n) +
                                      "' of the graph has no observation (re-run extract)");

    std::vector<PointRange> ranges(size_t(graph.nodeCount()));
    std::vector<bool> seen(ids.size(), false);
    const auto vp = cloud.viewpoints();
    size_t i = 0;
    while (i < vp.size()) {
        const int32_t v = vp[i];
        if (v < 0 || size_t(v) >= ids.size())
            throw DataError(name, "point " + std::to_string(i) + " has viewpoint index " +
                                      std::to_string(v) + " outside meta.viewpoints");
        if (seen[size_t(v)])
            throw DataError(name, "the points of viewpoint '" + ids[size_t(v)] +
                                      "' are not contiguous (re-run extract)");
        seen[size_t(v)] = true;
        size_t end = i;
        while (end < vp.size() && vp[end] == v) ++end;
        if (nodeOfMeta[size_t(v)] >= 0) ranges[size_t(nodeOfMeta[size_t(v)])] = {i, end};
        i = end;
    }
    return ranges;
}

}  // namespace

SearchWorld::SearchWorld(const fs::path& root, const std::string& scan,
                         const SearchWorldOptions& options)
    : root_(root), scan_(scan), profile_(root) {
    const Building building = loadBuilding(root, scan);
    const std::vector<Viewpoint>& viewpoints = building.viewpoints;
    const House& house = building.house;
    const bool hasHouse = building.hasHouse;
    const std::vector<int>& fileFloors = building.floors;
    graph_ = NavGraph(viewpoints);
    floors_.resize(size_t(graph_.nodeCount()));
    for (int n = 0; n < graph_.nodeCount(); ++n)
        floors_[size_t(n)] = fileFloors.at(size_t(graph_.fileIndex(n)));

    std::set<std::string> names;
    for (const HouseObject& o : house.objects)
        if (o.category >= 0 && size_t(o.category) < house.categories.size())
            names.insert(profile_.targetName(house.categories[size_t(o.category)]));
    names.erase("");
    categories_.assign(names.begin(), names.end());
    hasHouse_ = hasHouse;
    for (int n = 0; n < graph_.nodeCount(); ++n)
        nodePositions_.push_back(viewpoints[size_t(graph_.fileIndex(n))].position());
    std::set<std::string> targets;
    for (const HouseObject& o : house.objects)
        if (o.category >= 0 && size_t(o.category) < house.categories.size()) {
            const HouseCategory& category = house.categories[size_t(o.category)];
            const std::string name = profile_.targetName(category);
            objectsByCategory_[name].push_back(o);
            if (profile_.isTarget(category)) targets.insert(name);
        }
    targets.erase("");
    targetCategories_.assign(targets.begin(), targets.end());

    if (hasHouse && options.goals) {
        const auto perObject = goalViewpoints(root, scan, viewpoints, house, options.goalOptions);
        for (size_t o = 0; o < house.objects.size(); ++o) {
            const int c = house.objects[o].category;
            if (c < 0 || size_t(c) >= house.categories.size()) continue;
            const HouseCategory& category = house.categories[size_t(c)];
            if (!profile_.isTarget(category)) continue;
            for (int v : perObject[o]) {
                const int node = graph_.nodeOfFileIndex(v);
                if (node >= 0) goals_[profile_.targetName(category)].push_back(node);
            }
        }
        for (auto it = goals_.begin(); it != goals_.end();) {
            auto& nodes = it->second;
            std::sort(nodes.begin(), nodes.end());
            nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
            it = nodes.empty() ? goals_.erase(it) : std::next(it);
        }
    }

    for (const std::string& name : options.encoders) {
        const std::string role = roleOf(name);
        if (role.empty()) throw UsageError("'" + name + "' is not an encoder role (dino, clip)");
        if (encoders_.count(role)) continue;
        auto data = std::make_unique<EncoderData>();
        data->name = role;
        data->dir = featureDir(root, scan, role);
        if (!fs::exists(data->dir / "meta.json"))
            throw DataError(
                data->dir.string(),
                "no " + role + " feature cloud (run `proreff extract --data " + root.string() +
                    " --encoder " +
                    (profile_.kind() == DataKind::Synthetic ? role
                                                            : role + "=torchscript:MODULE.pt") +
                    "`)");
        data->cloud = std::make_unique<StoredFeatureCloud>(data->dir);
        data->ranges = pointRanges(*data->cloud, data->dir, graph_, viewpoints);
        encoders_[role] = std::move(data);
    }
}

SearchWorld::EncoderData& SearchWorld::encoderData(const std::string& role) const {
    const auto it = encoders_.find(roleOf(role));
    if (it == encoders_.end())
        throw UsageError("the search world of " + scan_ + " has no '" + role + "' cloud open");
    return *it->second;
}

SearchWorld::~SearchWorld() = default;

bool SearchWorld::hasEncoder(const std::string& role) const {
    return encoders_.count(roleOf(role)) > 0;
}

const StoredFeatureCloud& SearchWorld::cloud(const std::string& role) const {
    return *encoderData(role).cloud;
}

PointRange SearchWorld::observation(const std::string& role, int node) const {
    return encoderData(role).ranges.at(size_t(node));
}

double SearchWorld::distanceToCategory(const std::string& category, int node) const {
    if (!hasHouse_) return std::nan("");
    const auto it = objectsByCategory_.find(category);
    double best = std::numeric_limits<double>::infinity();
    if (it == objectsByCategory_.end()) return best;
    const Eigen::Vector3d p = nodePositions_.at(size_t(node));
    for (const HouseObject& o : it->second) best = std::min(best, boxDistance(o, p));
    return best;
}

const std::vector<HouseObject>& SearchWorld::objects(const std::string& category) const {
    static const std::vector<HouseObject> none;
    const auto it = objectsByCategory_.find(category);
    return it == objectsByCategory_.end() ? none : it->second;
}

void SearchWorld::dropResidentPages() const noexcept {
    for (const auto& [name, data] : encoders_) data->cloud->dropResidentPages();
}

const Eigen::VectorXf& SearchWorld::textQuery(const std::string& role,
                                              const std::string& target) const {
    EncoderData& data = encoderData(role);
    std::lock_guard lock(textMutex_);
    const auto it = data.texts.find(target);
    if (it != data.texts.end()) return it->second;
    if (!data.text) data.text = std::make_unique<TextSide>(profile_, data.cloud->meta());
    return data.texts.emplace(target, data.text->embed(target)).first->second;
}

std::span<const float> SearchWorld::similarities(const std::string& role,
                                                 const std::string& target) const {
    const Eigen::VectorXf& query = textQuery(role, target);
    EncoderData& data = encoderData(role);
    std::shared_ptr<EncoderData::Similarities> entry;
    {
        std::lock_guard lock(similarityMutex_);
        auto& slot = data.similarities[target];
        if (!slot) slot = std::make_shared<EncoderData::Similarities>();
        entry = slot;
    }
    std::call_once(entry->once, [&] {
        entry->values =
            cosineToQueryHalf(data.cloud->embeddings().data(), data.cloud->size(), query);
    });
    return entry->values;
}

const ImageEmbeddings& SearchWorld::imageEmbeddings(const std::string& role) const {
    EncoderData& data = encoderData(role);
    const StoredFeatureCloud& cloud = *data.cloud;
    std::call_once(data.imagesOnce, [&] {
        const size_t dim = size_t(std::max(1, cloud.dim()));
        const std::span<const uint16_t> embeddings = cloud.embeddings();
        const std::span<const uint8_t> cameras = cloud.cameras();
        std::vector<std::vector<float>> perNode(size_t(graph_.nodeCount()));
        parallelFor(perNode.size(), [&](size_t node) {
            const PointRange r = data.ranges[node];
            std::vector<int> slot(256, -1);  // camera index -> its sum among this node's
            std::vector<float> sums, row(dim);
            for (size_t i = r.begin; i < r.end; ++i) {
                int& s = slot[cameras[i]];
                if (s < 0) {
                    s = int(sums.size() / dim);
                    sums.resize(sums.size() + dim, 0.0f);
                }
                halvesToFloats(embeddings.data() + i * dim, row.data(), dim);
                float* sum = sums.data() + size_t(s) * dim;
                for (size_t k = 0; k < dim; ++k) sum[k] += row[k];
            }
            std::vector<float>& out = perNode[node];
            for (int s : slot) {  // in camera order
                if (s < 0) continue;
                const Eigen::Map<const Eigen::VectorXf> sum(sums.data() + size_t(s) * dim,
                                                            Eigen::Index(dim));
                const float norm = sum.norm();
                if (!(norm > 0)) continue;
                out.resize(out.size() + dim);
                Eigen::Map<Eigen::VectorXf>(out.data() + out.size() - dim, Eigen::Index(dim)) =
                    sum / norm;
            }
        });
        ImageEmbeddings& images = data.images;
        images.dim = int(dim);
        images.first.assign(1, 0);
        for (const std::vector<float>& node : perNode) {
            images.values.insert(images.values.end(), node.begin(), node.end());
            images.first.push_back(images.first.back() + node.size() / dim);
        }
    });
    return data.images;
}

}  // namespace proreff
