#include "core/matterport/camera_conf.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/matterport/ascii_lines.h"

namespace proreff {
namespace {

constexpr size_t kScanFields = 19;
constexpr size_t kIntrinsicsFields = 10;

bool parseSmallIndex(std::string_view s, int& out) {
    if (s.empty() || s.size() > 4) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return parseInt(s, out);
}

Intrinsics parseIntrinsics(const AsciiLine& l) {
    l.expectFields(kIntrinsicsFields, "intrinsics_matrix");
    double k[9];
    for (int i = 0; i < 9; ++i) k[i] = l.number(1 + i, "intrinsics_matrix");
    const bool fixedOk = k[1] == 0 && k[3] == 0 && k[6] == 0 && k[7] == 0 && k[8] == 1;
    if (!fixedOk) l.fail("intrinsics_matrix must read 'fx 0 cx 0 fy cy 0 0 1'");
    if (!(k[0] > 0) || !(k[4] > 0)) l.fail("intrinsics_matrix focal lengths must be positive");
    Intrinsics in;
    in.fx = k[0];
    in.cx = k[2];
    in.fy = k[4];
    in.cy = k[5];
    return in;
}

ConfImage parseScan(const AsciiLine& l, const Intrinsics& intrinsics) {
    l.expectFields(kScanFields, "scan");
    ConfImage img;
    img.depthName = std::string(l.text(1));
    img.colorName = std::string(l.text(2));
    if (!splitImageName(img.depthName, 'd', "png", img.pano, img.camera, img.yaw))
        l.fail(fmt::format("depth image name '{}' is not <pano>_d<cam>_<yaw>.png",
                           img.depthName.substr(0, 80)));
    std::string pano;
    int cam = 0, yaw = 0;
    if (!splitImageName(img.colorName, 'i', "jpg", pano, cam, yaw))
        l.fail(fmt::format("color image name '{}' is not <pano>_i<cam>_<yaw>.jpg",
                           img.colorName.substr(0, 80)));
    if (pano != img.pano || cam != img.camera || yaw != img.yaw)
        l.fail(fmt::format("color image '{}' does not match depth image '{}'",
                           img.colorName.substr(0, 80), img.depthName.substr(0, 80)));
    img.intrinsics = intrinsics;
    for (int i = 0; i < 16; ++i) img.camToWorld(i / 4, i % 4) = l.number(3 + i, "camera-to-world");
    const Eigen::RowVector4d last = img.camToWorld.row(3);
    if (last != Eigen::RowVector4d(0, 0, 0, 1))
        l.fail("camera-to-world matrix: the last row must be 0 0 0 1");
    const Eigen::Matrix3d r = img.camToWorld.topLeftCorner<3, 3>();
    if (((r.transpose() * r) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
        r.determinant() < 0)
        l.fail("camera-to-world matrix: the rotation is not orthonormal and right-handed");
    return img;
}

}  // namespace

bool splitImageName(std::string_view name, char letter, std::string_view ext, std::string& pano,
                    int& camera, int& yaw) {
    const std::string suffix = "." + std::string(ext);
    if (name.size() <= suffix.size() || name.substr(name.size() - suffix.size()) != suffix)
        return false;
    const std::string_view stem = name.substr(0, name.size() - suffix.size());
    const size_t yawSep = stem.rfind('_');
    if (yawSep == std::string_view::npos) return false;
    const size_t camSep = stem.rfind('_', yawSep == 0 ? 0 : yawSep - 1);
    if (camSep == std::string_view::npos || camSep == 0 || camSep >= yawSep) return false;
    const std::string_view camField = stem.substr(camSep + 1, yawSep - camSep - 1);
    if (camField.size() < 2 || camField[0] != letter) return false;
    if (!parseSmallIndex(camField.substr(1), camera)) return false;
    if (!parseSmallIndex(stem.substr(yawSep + 1), yaw)) return false;
    pano = std::string(stem.substr(0, camSep));
    return true;
}

std::vector<const ConfImage*> CameraConf::imagesOf(const std::string& pano) const {
    std::vector<const ConfImage*> out;
    for (const ConfImage& img : images)
        if (img.pano == pano) out.push_back(&img);
    return out;
}

CameraConf parseCameraConf(std::string_view text, const std::string& nameForErrors) {
    AsciiLines lines(text, nameForErrors);
    CameraConf conf;
    bool haveIntrinsics = false, haveCount = false;
    bool haveDataset = false, haveDepthDir = false, haveColorDir = false;
    int count = 0, countLine = 0;
    Intrinsics intrinsics;
    auto single = [](const AsciiLine& l, bool& seen, std::string& value) {
        l.expectFields(2, l.text(0));
        if (seen) l.fail(fmt::format("a second {} line", l.text(0)));
        seen = true;
        value = std::string(l.text(1));
    };
    while (lines.next()) {
        const AsciiLine& l = lines.line();
        const std::string_view key = l.text(0);
        if (key == "scan") {
            if (!haveIntrinsics) l.fail("scan line before any intrinsics_matrix line");
            conf.images.push_back(parseScan(l, intrinsics));
        } else if (key == "intrinsics_matrix") {
            intrinsics = parseIntrinsics(l);
            haveIntrinsics = true;
        } else if (key == "n_images") {
            l.expectFields(2, "n_images");
            if (haveCount) l.fail("a second n_images line");
            count = l.integer(1, "n_images");
            if (count < 0) l.fail(fmt::format("negative n_images {}", count));
            haveCount = true;
            countLine = l.lineNumber();
        } else if (key == "dataset") {
            single(l, haveDataset, conf.dataset);
        } else if (key == "depth_directory") {
            single(l, haveDepthDir, conf.depthDirectory);
        } else if (key == "color_directory") {
            single(l, haveColorDir, conf.colorDirectory);
        } else {
            std::string shown;
            for (char c : key.substr(0, 40)) shown += (c >= 32 && c < 127) ? c : '?';
            l.fail(fmt::format("unknown keyword '{}'", shown));
        }
    }
    if (!haveCount) throw DataError(nameForErrors, "no n_images line");
    if (count != static_cast<int>(conf.images.size()))
        throw DataError(nameForErrors, fmt::format("line {}: n_images is {}, the file has {} scan"
                                                   " lines",
                                                   countLine, count, conf.images.size()));
    return conf;
}

CameraConf readCameraConf(const std::filesystem::path& path) {
    return parseCameraConf(readFileBytes(path), path.string());
}

std::string formatCameraConf(const CameraConf& conf, const std::string& nameForErrors) {
    auto token = [&](const std::string& s, std::string_view what) -> const std::string& {
        if (s.empty()) throw DataError(nameForErrors, fmt::format("empty {}", what));
        for (char c : s)
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f')
                throw DataError(nameForErrors, fmt::format("{} '{}' contains whitespace", what, s));
        return s;
    };
    auto num = [&](double v, std::string_view what) {
        if (!std::isfinite(v))
            throw DataError(nameForErrors, fmt::format("{} is not finite", what));
        return fmt::format("{}", v);
    };
    std::string out;
    out += fmt::format("dataset {}\n", token(conf.dataset, "dataset"));
    out += fmt::format("n_images {}\n", conf.images.size());
    out += fmt::format("depth_directory {}\n", token(conf.depthDirectory, "depth_directory"));
    out += fmt::format("color_directory {}\n", token(conf.colorDirectory, "color_directory"));
    const Intrinsics* last = nullptr;
    for (const ConfImage& img : conf.images) {
        const Intrinsics& k = img.intrinsics;
        if (!last || last->fx != k.fx || last->fy != k.fy || last->cx != k.cx || last->cy != k.cy) {
            out += fmt::format("\nintrinsics_matrix {} 0 {}  0 {} {}  0 0 1\n", num(k.fx, "fx"),
                               num(k.cx, "cx"), num(k.fy, "fy"), num(k.cy, "cy"));
            last = &k;
        }
        const std::string depth = img.depthName.empty()
                                      ? fmt::format("{}_d{}_{}.png", img.pano, img.camera, img.yaw)
                                      : img.depthName;
        const std::string color = img.colorName.empty()
                                      ? fmt::format("{}_i{}_{}.jpg", img.pano, img.camera, img.yaw)
                                      : img.colorName;
        std::string pano, colorPano;
        int cam = 0, yaw = 0, colorCam = 0, colorYaw = 0;
        if (!splitImageName(token(depth, "depth image name"), 'd', "png", pano, cam, yaw) ||
            !splitImageName(token(color, "color image name"), 'i', "jpg", colorPano, colorCam,
                            colorYaw) ||
            pano != colorPano || cam != colorCam || yaw != colorYaw)
            throw DataError(nameForErrors,
                            fmt::format("image names '{}' / '{}' are not <pano>_d<cam>_<yaw>.png /"
                                        " <pano>_i<cam>_<yaw>.jpg of one image",
                                        depth, color));
        out += fmt::format("scan {} {}", depth, color);
        for (int i = 0; i < 16; ++i)
            out += " " + num(img.camToWorld(i / 4, i % 4), "camera-to-world");
        out += '\n';
    }
    return out;
}

void writeCameraConf(const std::filesystem::path& path, const CameraConf& conf) {
    writeFileAtomic(path, formatCameraConf(conf, path.string()));
}

}  // namespace proreff
