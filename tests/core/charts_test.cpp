// Charts: nice tick steps, and line plots / bar charts that actually draw their series.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/viz/charts.h"

using namespace proreff;

namespace {

size_t pixelsOf(const cv::Mat& img, const cv::Scalar& rgb) {
    size_t n = 0;
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
            n += p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2];
        }
    return n;
}

}  // namespace

TEST(Charts, NiceTickSteps) {
    EXPECT_DOUBLE_EQ(niceTickStep(2.0, 8), 0.2);
    EXPECT_DOUBLE_EQ(niceTickStep(1.0, 5), 0.2);
    EXPECT_DOUBLE_EQ(niceTickStep(37.0, 5), 5.0);
    EXPECT_DOUBLE_EQ(niceTickStep(0.0, 5), 1.0);
}

TEST(Charts, LinePlotAndBarChartDrawTheirSeries) {
    ChartSeries a{"a", {-1, 0, 1}, {0, 2, 0}, chartColor(0)};
    ChartSeries b{"b", {-1, 0, 1}, {1, 1, 1}, chartColor(1)};
    ChartAxes axes;
    axes.xMin = -1;
    axes.xMax = 1;
    const cv::Mat plot = linePlot({a, b}, axes, 600, 400);
    EXPECT_EQ(plot.size(), cv::Size(600, 400));
    EXPECT_EQ(plot.type(), CV_8UC3);
    EXPECT_GT(pixelsOf(plot, chartColor(0)), 200u);
    EXPECT_GT(pixelsOf(plot, chartColor(1)), 200u);
    EXPECT_EQ(pixelsOf(plot, chartColor(2)), 0u);
    a.y.pop_back();
    EXPECT_THROW(linePlot({a}, axes), UsageError);
    axes.xMax = axes.xMin;
    EXPECT_THROW(linePlot({b}, axes), UsageError);
    EXPECT_THROW(linePlot({b}, ChartAxes{}, 100, 100), UsageError);

    const cv::Mat bars = barChart({{"x", 1.0, 0.1, chartColor(2)}, {"y", 0.5, 0, chartColor(3)}},
                                  "t", "D", 600, 400);
    const size_t tall = pixelsOf(bars, chartColor(2)), shortBar = pixelsOf(bars, chartColor(3));
    EXPECT_GT(shortBar, 1000u);
    EXPECT_NEAR(double(tall) / double(shortBar), 2.0, 0.15);  // heights in proportion
}

TEST(Charts, BarLabelsWiderThanTheirSlotAlternateBetweenTwoRows) {
    // Ink in the label band below the frame, as rows of pixels: one row of labels when they fit,
    // two (the odd bars' 20 px lower) when they do not.
    const auto inkRows = [](const cv::Mat& img) {
        const auto isDark = [&](int y, int x) {
            const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
            return p[0] < 100 && p[1] < 100 && p[2] < 100;
        };
        // The frame's left and bottom edges: the first column and the lowest row dark across
        // half the image; the y tick labels left of the frame are not bar labels.
        int left = 0, axis = 0;
        for (int x = 0; x < img.cols; ++x) {
            int n = 0;
            for (int y = 0; y < img.rows; ++y) n += isDark(y, x);
            if (n > img.rows / 2 && left == 0) left = x;
        }
        std::vector<int> dark(size_t(img.rows), 0);
        for (int y = 0; y < img.rows; ++y) {
            for (int x = left + 1; x < img.cols; ++x) dark[size_t(y)] += isDark(y, x);
            if (dark[size_t(y)] > img.cols / 2) axis = y;
        }
        return std::vector<int>(dark.begin() + axis + 2, dark.end());
    };
    const auto bands = [](const std::vector<int>& rows) {  // runs of rows with ink
        int n = 0;
        bool in = false;
        for (int r : rows) {
            if (r > 0 && !in) ++n;
            in = r > 0;
        }
        return n;
    };
    std::vector<ChartBar> shortLabels, longLabels;
    for (int i = 0; i < 10; ++i) {
        shortLabels.push_back({"b" + std::to_string(i), 1.0, 0, chartColor(size_t(i))});
        longLabels.push_back(
            {"aligned-shuffled-" + std::to_string(i), 1.0, 0, chartColor(size_t(i))});
    }
    const cv::Mat fits = barChart(shortLabels, "t", "D", 960, 560);
    const cv::Mat wide = barChart(longLabels, "t", "D", 960, 560);
    EXPECT_EQ(bands(inkRows(fits)), 1);
    EXPECT_EQ(bands(inkRows(wide)), 2) << "the long labels should take two rows";
}
