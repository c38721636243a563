#include "core/viz/image_ops.h"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/viz/colormap.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

cv::Mat toRgb(const cv::Mat& img) {
    if (img.type() == CV_8UC3) return img;
    cv::Mat out;
    if (img.type() == CV_8UC1) {
        cv::cvtColor(img, out, cv::COLOR_GRAY2RGB);
    } else if (img.type() == CV_8UC4) {
        cv::cvtColor(img, out, cv::COLOR_RGBA2RGB);
    } else {
        throw UsageError(fmt::format("expected an 8-bit image, got OpenCV type {}", img.type()));
    }
    return out;
}

}  // namespace

void writePng(const std::string& path, const cv::Mat& image) {
    cv::Mat file;
    switch (image.type()) {
        case CV_8UC1:
        case CV_16UC1:
            file = image;
            break;
        case CV_8UC3:
            cv::cvtColor(image, file, cv::COLOR_RGB2BGR);
            break;
        case CV_8UC4:
            cv::cvtColor(image, file, cv::COLOR_RGBA2BGRA);
            break;
        default:
            throw DataError(path, fmt::format("cannot write OpenCV type {} as PNG", image.type()));
    }
    if (image.empty()) throw DataError(path, "cannot write an empty image");
    std::vector<uchar> bytes;
    if (!cv::imencode(".png", file, bytes)) throw DataError(path, "PNG encoding failed");
    writeFileAtomic(path,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

cv::Mat readPng(const std::string& path) {
    const std::string file = readFileBytes(path);
    if (file.empty()) throw DataError(path, "an empty file, not an image");
    const cv::Mat raw =
        cv::imdecode(cv::Mat(1, int(file.size()), CV_8UC1, const_cast<char*>(file.data())),
                     cv::IMREAD_UNCHANGED);
    if (raw.empty()) throw DataError(path, "not a readable image");
    cv::Mat bgr = raw;
    if (raw.depth() == CV_16U) raw.convertTo(bgr, CV_8U, 1.0 / 257.0);
    cv::Mat rgb;
    switch (bgr.channels()) {
        case 1:
            cv::cvtColor(bgr, rgb, cv::COLOR_GRAY2RGB);
            break;
        case 3:
            cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
            break;
        case 4:
            cv::cvtColor(bgr, rgb, cv::COLOR_BGRA2RGB);
            break;
        default:
            throw DataError(path, fmt::format("{} channels", bgr.channels()));
    }
    return rgb;
}

void drawColorBar(cv::Mat& image, const cv::Rect& rect, const std::string& map, float minValue,
                  float maxValue, int ticks, const std::string& caption) {
    if (image.type() != CV_8UC3) throw UsageError("drawColorBar needs an RGB (CV_8UC3) image");
    ticks = std::max(ticks, 2);
    const auto lut = colormapLut(map);  // throws for an unknown map before drawing anything
    const bool vertical = rect.height > rect.width;
    const cv::Rect inside = rect & cv::Rect(0, 0, image.cols, image.rows);
    const int length = std::max(vertical ? rect.height : rect.width, 2);
    for (int y = inside.y; y < inside.y + inside.height; ++y) {
        for (int x = inside.x; x < inside.x + inside.width; ++x) {
            const int along = vertical ? (rect.y + rect.height - 1 - y) : (x - rect.x);
            const int i = std::clamp(along * 255 / (length - 1), 0, 255);
            image.at<cv::Vec3b>(y, x) = cv::Vec3b(lut[i][0], lut[i][1], lut[i][2]);
        }
    }
    cv::rectangle(image, rect, cv::Scalar(0, 0, 0), 1);
    const double fontScale = 0.35;
    if (!caption.empty())
        cv::putText(image, caption, {rect.x, rect.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                    cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (int k = 0; k < ticks; ++k) {
        const float f = static_cast<float>(k) / static_cast<float>(ticks - 1);
        const float value = minValue + f * (maxValue - minValue);
        const std::string label = fmt::format("{:.3g}", value);
        const int offset = static_cast<int>(std::lround(f * static_cast<float>(length - 1)));
        if (vertical) {
            const int y = rect.y + rect.height - 1 - offset;
            const int x = rect.x + rect.width;
            cv::line(image, {x, y}, {x + 4, y}, cv::Scalar(0, 0, 0), 1);
            cv::putText(image, label, {x + 6, y + 4}, cv::FONT_HERSHEY_SIMPLEX, fontScale,
                        cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        } else {
            const int x = rect.x + offset, y = rect.y + rect.height;
            cv::line(image, {x, y}, {x, y + 4}, cv::Scalar(0, 0, 0), 1);
            int baseline = 0;
            const cv::Size size =
                cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, fontScale, 1, &baseline);
            cv::putText(image, label, {x - size.width / 2, y + 6 + size.height},
                        cv::FONT_HERSHEY_SIMPLEX, fontScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        }
    }
}

cv::Mat sideBySide(const std::vector<cv::Mat>& images, int gap, const cv::Scalar& background) {
    if (images.empty()) return {};
    int width = 0, height = 0;
    for (const auto& img : images) {
        width += img.cols;
        height = std::max(height, img.rows);
    }
    width += gap * static_cast<int>(images.size() - 1);
    cv::Mat out(height, width, CV_8UC3, background);
    int x = 0;
    for (const auto& img : images) {
        if (!img.empty()) toRgb(img).copyTo(out(cv::Rect(x, 0, img.cols, img.rows)));
        x += img.cols + gap;
    }
    return out;
}

cv::Mat withTitle(const cv::Mat& image, const std::string& title, int height) {
    const cv::Mat rgb = toRgb(image);
    cv::Mat out(rgb.rows + height, rgb.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    rgb.copyTo(out(cv::Rect(0, height, rgb.cols, rgb.rows)));
    const double scale = std::max(0.3, 0.5 * height / 22.0);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
    cv::putText(out, title, {std::max(2, (rgb.cols - size.width) / 2), (height + size.height) / 2},
                cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    return out;
}

}  // namespace proreff
