#pragma once
// A hand-made data folder for the search tests: a few viewpoints on a graph, a .house with target
// objects (goal viewpoints by the distance rule), and tiny synth-dino / synth-clip feature clouds
// whose points have chosen cosine similarities to a target's text embedding.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/features/feature_store.h"
#include "core/io/float16.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/search/challenge.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "world_test_util.h"

namespace proreff::test {

class SearchTestWorld {
  public:
    struct Point {
        int viewpoint;
        Eigen::Vector3f position;
        float similarity;  ///< cosine to the text embedding of `target`
        std::string target;
        int camera;  ///< rig image (camera.npy); the background point is image 0
    };
    struct Object {
        std::string category;
        Eigen::Vector3d center;
        int level;
    };

    SearchTestWorld(std::filesystem::path root, std::string scan = "mini")
        : root_(std::move(root)), scan_(std::move(scan)) {}

    /// Viewpoint "v<i>" at (x, y, z) where z is the floor height (the camera is 1.5 m above).
    int addViewpoint(double x, double y, double floorZ = 0) {
        positions_.emplace_back(x, y, floorZ + 1.5);
        return int(positions_.size()) - 1;
    }
    void link(int a, int b) { links_.emplace_back(a, b); }
    /// A point seen from `viewpoint` in both encoders (or only `encoder` when given), in rig
    /// image `camera`.
    void addPoint(int viewpoint, Eigen::Vector3f position, float similarity,
                  const std::string& target = "kettle", const std::string& encoder = "",
                  int camera = 1) {
        for (const char* e : {"synth-dino", "synth-clip"})
            if (encoder.empty() || encoder == e)
                points_[e].push_back({viewpoint, position, similarity, target, camera});
    }
    void addObject(const std::string& category, Eigen::Vector3d center, int level = 0) {
        objects_.push_back({category, center, level});
    }
    void excludeViewpoint(int v) { excluded_.push_back(v); }

    /// Writes scans.txt, the connectivity file, the .house (when objects were added) and both
    /// clouds (every viewpoint gets one background point of similarity 0 first).
    void write(bool house = true) const {
        std::filesystem::create_directories(root_);
        writeScanList(scanListPath(root_), {scan_});
        std::vector<Viewpoint> viewpoints = makeViewpoints(positions_);
        for (auto [a, b] : links_) proreff::test::link(viewpoints, a, b);
        for (int v : excluded_) viewpoints[size_t(v)].included = false;
        writeConnectivity(connectivityPath(root_, scan_), viewpoints);
        if (house && !objects_.empty()) writeHouseFile(houseFilePath(root_, scan_), makeHouse());
        for (const char* e : {"synth-dino", "synth-clip"}) writeCloud(e, viewpoints);
    }

    Challenge challenge(const std::string& start, std::vector<std::string> goals,
                        const std::string& target = "kettle") const {
        Challenge c;
        c.id = scan_ + "-0";
        c.scan = scan_;
        c.start = start;
        c.target = target;
        c.goals = std::move(goals);
        c.goalFloors.assign(c.goals.size(), 0);
        return c;
    }

    /// A unit vector with cosine `s` to `query` (the rest random, orthogonal to it).
    static Eigen::VectorXf withSimilarity(const Eigen::VectorXf& query, float s,
                                          std::mt19937& rng) {
        std::normal_distribution<float> normal;
        Eigen::VectorXf u(query.size());
        for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = normal(rng);
        const Eigen::VectorXf q = query.normalized();
        u -= u.dot(q) * q;
        u.normalize();
        return s * q + std::sqrt(std::max(0.0f, 1 - s * s)) * u;
    }

    const std::filesystem::path& root() const { return root_; }
    const std::string& scan() const { return scan_; }

  private:
    House makeHouse() const {
        House h;
        h.name = scan_;
        int levels = 1;
        for (const Object& o : objects_) levels = std::max(levels, o.level + 1);
        for (int l = 0; l < levels; ++l) {
            HouseLevel level;
            level.index = l;
            level.position = {0, 0, 3.0 * l};
            level.boxMin = {-50, -50, 3.0 * l - 0.2};
            level.boxMax = {50, 50, 3.0 * l + 2.8};
            h.levels.push_back(level);
            HouseRegion region;
            region.index = l;
            region.level = l;
            region.label = "k";
            region.boxMin = level.boxMin;
            region.boxMax = level.boxMax;
            region.height = 2.5;
            h.regions.push_back(region);
        }
        std::map<std::string, int> categoryOf;
        for (const Object& o : objects_) {
            if (categoryOf.count(o.category)) continue;
            HouseCategory c;
            c.index = int(h.categories.size());
            c.mappingIndex = c.index + 1;
            c.name = o.category;
            // Asked by this name (Matterport data names targets by their mpcat40 label).
            c.mpcat40Index = 39;
            c.mpcat40Name = o.category;
            categoryOf[o.category] = c.index;
            h.categories.push_back(c);
        }
        for (const Object& o : objects_) {
            HouseObject obj;
            obj.index = int(h.objects.size());
            obj.region = o.level;
            obj.category = categoryOf[o.category];
            obj.center = o.center;
            obj.radii = {0.1, 0.1, 0.1};
            h.objects.push_back(obj);
        }
        return h;
    }

    void writeCloud(const std::string& encoder, const std::vector<Viewpoint>& viewpoints) const {
        const auto enc = createWorldEncoder(encoder);
        FeatureMeta meta;
        meta.encoder = encoder;
        meta.dim = enc->dim();
        meta.gridRows = meta.gridCols = 2;
        for (const Viewpoint& v : viewpoints) meta.viewpoints.push_back(v.id);
        FeatureCloud cloud;
        cloud.dim = enc->dim();
        std::mt19937 rng(17);
        const auto it = points_.find(encoder);
        for (size_t v = 0; v < viewpoints.size(); ++v) {
            const Eigen::VectorXf background = withSimilarity(enc->encodeText("kettle"), 0.0f, rng);
            cloud.append(viewpoints[v].position().cast<float>(), background.data(), int32_t(v), 0);
            if (it == points_.end()) continue;
            for (const Point& p : it->second) {
                if (p.viewpoint != int(v)) continue;
                const Eigen::VectorXf e =
                    withSimilarity(enc->encodeText(p.target), p.similarity, rng);
                cloud.append(p.position, e.data(), int32_t(v), uint8_t(p.camera));
            }
        }
        FeatureCloudWriter writer(featureDir(root_, scan_, encoder), meta);
        writer.append(cloud);
        writer.finish();
    }

    std::filesystem::path root_;
    std::string scan_;
    std::vector<Eigen::Vector3d> positions_;
    std::vector<std::pair<int, int>> links_;
    std::vector<int> excluded_;
    std::map<std::string, std::vector<Point>> points_;
    std::vector<Object> objects_;
};

}  // namespace proreff::test
