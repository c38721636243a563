#include "core/matterport/images.h"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "core/io/file_bytes.h"

namespace proreff {
namespace {

constexpr double kDepthUnitsPerMetre = 4000.0;
constexpr double kMaxDepthMetres = 16.38;

std::string imageName(const std::string& pano, char letter, int camera, int yaw, const char* ext) {
    return fmt::format("{}_{}{}_{}.{}", pano, letter, camera, yaw, ext);
}

std::string describe(const cv::Mat& m) {
    const int depth = m.depth();
    const char* d = depth == CV_8U    ? "8-bit"
                    : depth == CV_16U ? "16-bit"
                    : depth == CV_32F ? "32-bit float"
                                      : "other-depth";
    return fmt::format("{} channel(s), {}", m.channels(), d);
}

cv::Mat decode(const std::filesystem::path& path, const std::string& bytes) {
    cv::Mat img;
    try {
        const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                             const_cast<char*>(bytes.data()));
        img = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
        throw DataError(path.string(), std::string("cannot decode image: ") + e.what());
    }
    if (img.empty()) throw DataError(path.string(), "cannot decode image");
    return img;
}

void checkSize(const std::filesystem::path& path, const cv::Mat& img, cv::Size expected) {
    if ((expected.width > 0 || expected.height > 0) && img.size() != expected)
        throw DataError(path.string(), fmt::format("image is {}x{}, expected {}x{}", img.cols,
                                                   img.rows, expected.width, expected.height));
}

bool isPng(const std::string& bytes) {
    return bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

cv::Mat read16BitPng(const std::filesystem::path& path, cv::Size expected, const char* what) {
    const std::string bytes = readFileBytes(path);
    if (!isPng(bytes)) throw DataError(path.string(), fmt::format("{} image is not a PNG", what));
    const cv::Mat img = decode(path, bytes);
    if (img.type() != CV_16UC1)
        throw DataError(path.string(), fmt::format("{} PNG has {}, expected 1 channel, 16-bit",
                                                   what, describe(img)));
    checkSize(path, img, expected);
    return img;
}

void writeEncoded(const std::filesystem::path& path, const cv::Mat& img, const char* ext,
                  const std::vector<int>& params) {
    std::vector<uchar> buffer;
    bool ok = false;
    try {
        ok = cv::imencode(ext, img, buffer, params);
    } catch (const cv::Exception& e) {
        throw DataError(path.string(), std::string("cannot encode image: ") + e.what());
    }
    if (!ok) throw DataError(path.string(), "cannot encode image");
    // Not fsynced one by one: generate writes a staging folder and syncs it whole before its swap.
    writeFileAtomic(path,
                    std::string_view(reinterpret_cast<const char*>(buffer.data()), buffer.size()),
                    /*durable=*/false);
}

}  // namespace

std::filesystem::path colorImagePath(const std::filesystem::path& root, const std::string& scan,
                                     const std::string& pano, int camera, int yaw) {
    return root / scan / "undistorted_color_images" / imageName(pano, 'i', camera, yaw, "jpg");
}

std::filesystem::path depthImagePath(const std::filesystem::path& root, const std::string& scan,
                                     const std::string& pano, int camera, int yaw) {
    return root / scan / "undistorted_depth_images" / imageName(pano, 'd', camera, yaw, "png");
}

std::filesystem::path instanceImagePath(const std::filesystem::path& root, const std::string& scan,
                                        const std::string& pano, int camera, int yaw) {
    return root / scan / "synth_instance_images" / imageName(pano, 'n', camera, yaw, "png");
}

std::filesystem::path cameraConfPath(const std::filesystem::path& root, const std::string& scan) {
    return root / scan / "undistorted_camera_parameters" / (scan + ".conf");
}

std::filesystem::path houseFilePath(const std::filesystem::path& root, const std::string& scan) {
    return root / scan / "house_segmentations" / (scan + ".house");
}

cv::Mat readColorImage(const std::filesystem::path& path, cv::Size expected) {
    const std::string bytes = readFileBytes(path);
    const bool jpeg = bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
                      static_cast<unsigned char>(bytes[1]) == 0xD8;
    if (jpeg) {
        // A truncated JPEG still decodes (grey-filled); its missing end-of-image marker shows it.
        size_t end = bytes.size();
        while (end > 2 && bytes[end - 1] == '\0') --end;
        if (end < 4 || static_cast<unsigned char>(bytes[end - 2]) != 0xFF ||
            static_cast<unsigned char>(bytes[end - 1]) != 0xD9)
            throw DataError(path.string(), "truncated JPEG (no end-of-image marker)");
    }
    cv::Mat img = decode(path, bytes);
    if (img.type() != CV_8UC3)
        throw DataError(path.string(), fmt::format("colour image has {}, expected 3 channels, "
                                                   "8-bit",
                                                   describe(img)));
    checkSize(path, img, expected);
    cv::cvtColor(img, img, cv::COLOR_BGR2RGB);
    return img;
}

void writeColorImage(const std::filesystem::path& path, const cv::Mat& rgb, int quality) {
    if (rgb.empty() || rgb.type() != CV_8UC3)
        throw DataError(path.string(), "colour image to write must be a non-empty CV_8UC3 RGB");
    if (quality < 0 || quality > 100)
        throw DataError(path.string(), fmt::format("JPEG quality {} outside 0..100", quality));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    writeEncoded(path, bgr, ".jpg", {cv::IMWRITE_JPEG_QUALITY, quality});
}

cv::Mat readDepthImage(const std::filesystem::path& path, cv::Size expected) {
    const cv::Mat units = read16BitPng(path, expected, "depth");
    cv::Mat metres;
    units.convertTo(metres, CV_32F, 1.0 / kDepthUnitsPerMetre);
    return metres;
}

void writeDepthImage(const std::filesystem::path& path, const cv::Mat& metres) {
    if (metres.empty() || (metres.type() != CV_32FC1 && metres.type() != CV_64FC1))
        throw DataError(path.string(),
                        "depth image to write must be a non-empty CV_32FC1/CV_64FC1");
    cv::Mat m;
    metres.convertTo(m, CV_64F);
    cv::Mat units(m.size(), CV_16UC1);
    for (int y = 0; y < m.rows; ++y) {
        const double* in = m.ptr<double>(y);
        uint16_t* out = units.ptr<uint16_t>(y);
        for (int x = 0; x < m.cols; ++x) {
            const double d = in[x];
            out[x] = (d > 0 && d <= kMaxDepthMetres)
                         ? static_cast<uint16_t>(std::lround(d * kDepthUnitsPerMetre))
                         : 0;
        }
    }
    writeEncoded(path, units, ".png", {});
}

cv::Mat readInstanceImage(const std::filesystem::path& path, cv::Size expected) {
    return read16BitPng(path, expected, "instance");
}

void writeInstanceImage(const std::filesystem::path& path, const cv::Mat& ids) {
    if (ids.empty() || ids.type() != CV_16UC1)
        throw DataError(path.string(), "instance image to write must be a non-empty CV_16UC1");
    writeEncoded(path, ids, ".png", {});
}

}  // namespace proreff
