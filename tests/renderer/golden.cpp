#include "golden.h"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/viz/image_ops.h"

namespace proreff::test {

namespace fs = std::filesystem;

namespace {

cv::Mat asRgb(const cv::Mat& img) {
    if (img.type() == CV_8UC3) return img;
    cv::Mat out;
    cv::cvtColor(img, out, img.type() == CV_8UC4 ? cv::COLOR_RGBA2RGB : cv::COLOR_GRAY2RGB);
    return out;
}

}  // namespace

void expectMatchesGolden(const std::string& name, const cv::Mat& image, int maxChannelDiff,
                         double maxMeanDiff, int maxBadPixels) {
    expectMatchesGoldenIn(PROREFF_TEST_GOLDEN_DIR, name, image, maxChannelDiff, maxMeanDiff,
                          maxBadPixels);
}

void expectMatchesGoldenIn(const std::string& goldenDir, const std::string& name,
                           const cv::Mat& image, int maxChannelDiff, double maxMeanDiff,
                           int maxBadPixels) {
    const fs::path dir = goldenDir;
    const fs::path ref = dir / (name + ".png");
    const fs::path actualPath = dir / (name + ".actual.png");
    const fs::path diffPath = dir / (name + ".diff.png");
    const cv::Mat img = asRgb(image);
    const char* update = std::getenv("UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        writePng(ref.string(), img);
        fs::remove(actualPath);
        fs::remove(diffPath);
        std::printf("[ golden   ] wrote %s\n", ref.c_str());
        return;
    }
    if (!fs::exists(ref)) {
        writePng(actualPath.string(), img);
        ADD_FAILURE() << "no golden image " << ref << "; wrote the actual one to " << actualPath
                      << ". Create the reference with UPDATE_GOLDEN=1 and commit it after "
                         "looking at it.";
        return;
    }
    const cv::Mat expected = readPng(ref.string());
    if (expected.size() != img.size()) {
        writePng(actualPath.string(), img);
        ADD_FAILURE() << name << ": size " << img.cols << "x" << img.rows << " but the golden is "
                      << expected.cols << "x" << expected.rows << "; actual: " << actualPath;
        return;
    }
    cv::Mat diff;
    cv::absdiff(img, expected, diff);
    const cv::Scalar meanPerChannel = cv::mean(diff);
    const double meanDiff = (meanPerChannel[0] + meanPerChannel[1] + meanPerChannel[2]) / 3.0;
    cv::Mat maxPerPixel;
    cv::Mat channels[3];
    cv::split(diff, channels);
    cv::max(channels[0], channels[1], maxPerPixel);
    cv::max(maxPerPixel, channels[2], maxPerPixel);
    double maxDiff = 0;
    cv::minMaxLoc(maxPerPixel, nullptr, &maxDiff);
    const int bad = cv::countNonZero(maxPerPixel > maxChannelDiff);
    if (bad > maxBadPixels || meanDiff > maxMeanDiff) {
        writePng(actualPath.string(), img);
        cv::Mat amplified;
        diff.convertTo(amplified, CV_8UC3, 8.0);
        writePng(diffPath.string(), amplified);
        ADD_FAILURE() << fmt::format(
            "{}: {} pixels differ by more than {} (allowed {}), mean difference {:.3f} (allowed "
            "{:.3f}), largest {}; see {} and {}",
            name, bad, maxChannelDiff, maxBadPixels, meanDiff, maxMeanDiff, maxDiff,
            actualPath.string(), diffPath.string());
    } else {
        fs::remove(actualPath);
        fs::remove(diffPath);
    }
}

void expectNotBlank(const cv::Mat& image, int minDistinct, double minShare) {
    const cv::Mat img = asRgb(image);
    std::map<uint32_t, int> counts;
    for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x) {
            const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
            ++counts[(uint32_t(c[0]) << 16) | (uint32_t(c[1]) << 8) | c[2]];
        }
    }
    int most = 0;
    for (const auto& [c, n] : counts) most = std::max(most, n);
    const double share = 1.0 - static_cast<double>(most) / std::max<double>(img.total(), 1);
    EXPECT_GE(static_cast<int>(counts.size()), minDistinct) << "image has too few colours";
    EXPECT_GE(share, minShare) << "image is almost one colour";
}

}  // namespace proreff::test
