#pragma once
// Helpers for the world tests: the real connectivity files, fresh temp folders, small graphs.
#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/world/viewpoint.h"
#include "tests/real_data.h"

namespace proreff::test {

inline std::filesystem::path realConnectivityDir() {
    return realDataDir() / "matterport_connectivity";
}

inline std::filesystem::path realConnectivityFile(const std::string& scan) {
    return realConnectivityDir() / (scan + "_connectivity.json");
}

/// Every real *_connectivity.json, sorted.
inline std::vector<std::filesystem::path> realConnectivityFiles() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(realConnectivityDir()))
        if (entry.path().string().ends_with("_connectivity.json")) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/// A fresh, empty folder under the system temp folder, removed when it goes out of scope.
class TempDir {
  public:
    TempDir() {
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() /
                ("proreff_world_test_" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  private:
    std::filesystem::path path_;
};

/// Viewpoints "v0".."v<n-1>" at the given positions (camera 1.5 m above a floor at z - 1.5),
/// with no links; link() adds symmetric ones.
inline std::vector<Viewpoint> makeViewpoints(const std::vector<Eigen::Vector3d>& positions) {
    std::vector<Viewpoint> out(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        out[i].id = "v" + std::to_string(i);
        out[i].pose.block<3, 1>(0, 3) = positions[i];
        out[i].height = 1.5;
        out[i].visible.assign(positions.size(), false);
        out[i].unobstructed.assign(positions.size(), false);
    }
    return out;
}

inline void link(std::vector<Viewpoint>& viewpoints, int a, int b) {
    viewpoints[a].unobstructed[b] = viewpoints[b].unobstructed[a] = true;
    viewpoints[a].visible[b] = viewpoints[b].visible[a] = true;
}

}  // namespace proreff::test
