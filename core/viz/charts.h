#pragma once
// Simple publication charts drawn with OpenCV into RGB images (CV_8UC3): a line plot of several
// series (density curves) and a bar chart with error bars, each with axes, ticks, axis labels,
// a title and (line plot) a legend.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace proreff {

/// The i-th colour of a qualitative palette (RGB, cycles after 12).
cv::Scalar chartColor(size_t i);

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `ticks` steps over `range`.
/// Returns 1 for a non-positive range.
double niceTickStep(double range, int ticks = 5);

struct ChartSeries {
    std::string name;
    std::vector<double> x, y;  ///< same size
    cv::Scalar color;          ///< RGB
};

struct ChartAxes {
    std::string title, xLabel, yLabel;
    double xMin = 0, xMax = 1;  ///< the x range shown
    double yMin = 0, yMax = 0;  ///< yMax <= yMin: from the data (0 to the largest value + 5%)
    bool legend = true;         ///< the legend at the top left (else: none; see chartLegend)
    bool markers = false;       ///< a dot at every data point
};

/// The series as lines over the axes, legend at the top left. Throws UsageError when a
/// series' x and y differ in size, the x range is empty, or the size is below 200 x 150.
cv::Mat linePlot(const std::vector<ChartSeries>& series, const ChartAxes& axes, int width = 960,
                 int height = 560);

/// The legend of `series` alone (colour line + name per row), for a figure that places it beside
/// its panels. Throws UsageError below 200 x 150.
cv::Mat chartLegend(const std::vector<ChartSeries>& series, int width = 320, int height = 560);

struct ChartBar {
    std::string label;
    double value = 0, error = 0;  ///< error: half-length of the error bar (0: none)
    cv::Scalar color;             ///< RGB
};

/// Vertical bars from 0 with error bars and the value printed above each, labels below (in two
/// alternating rows when one is wider than its bar's slot).
/// Throws UsageError like linePlot (an empty list gives an empty chart frame).
cv::Mat barChart(const std::vector<ChartBar>& bars, const std::string& title,
                 const std::string& yLabel, int width = 960, int height = 560);

}  // namespace proreff
