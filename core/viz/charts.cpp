#include "core/viz/charts.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"

namespace proreff {
namespace {

const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kWhite(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kBarLabelScale = 0.45;
constexpr int kBarLabelRow = 20;  ///< pixels between the two rows of staggered bar labels

/// Plot area and the mapping of data to pixels.
struct Frame {
    cv::Rect area;
    double x0, x1, y0, y1;
    int px(double x) const { return area.x + int(std::lround((x - x0) / (x1 - x0) * area.width)); }
    int py(double y) const {
        return area.y + area.height - int(std::lround((y - y0) / (y1 - y0) * area.height));
    }
};

void checkSize(int width, int height) {
    if (width < 200 || height < 150)
        throw UsageError(fmt::format("chart size {} x {} is below 200 x 150", width, height));
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, int anchorX, int anchorY,
          const cv::Scalar& color = kBlack, int thickness = 1) {
    int base = 0;
    const cv::Size size = cv::getTextSize(s, kFont, scale, thickness, &base);
    at.x -= anchorX == 0 ? 0 : anchorX == 1 ? size.width / 2 : size.width;
    at.y += anchorY == 0 ? size.height : anchorY == 1 ? size.height / 2 : 0;
    cv::putText(img, s, at, kFont, scale, color, thickness, cv::LINE_AA);
}

std::string tickLabel(double v, double step) {
    const int decimals = std::max(0, int(std::ceil(-std::log10(step) - 1e-9)));
    return fmt::format("{:.{}f}", std::abs(v) < step * 1e-6 ? 0.0 : v, decimals);
}

/// Title, axes, grid, ticks and labels; returns the frame.
Frame drawFrame(cv::Mat& img, const std::string& title, const std::string& xLabel,
                const std::string& yLabel, double x0, double x1, double y0, double y1,
                bool xTicks) {
    const cv::Rect area(86, 50, img.cols - 86 - 24, img.rows - 50 - (xTicks ? 70 : 90));
    Frame f{area, x0, x1, y0, y1};
    text(img, title, {img.cols / 2, 14}, 0.6, 1, 0, kBlack, 1);
    const double ys = niceTickStep(y1 - y0, 6);
    for (double y = std::ceil(y0 / ys) * ys; y <= y1 + ys * 1e-6; y += ys) {
        cv::line(img, {area.x, f.py(y)}, {area.x + area.width, f.py(y)}, kGrid, 1);
        cv::line(img, {area.x - 5, f.py(y)}, {area.x, f.py(y)}, kBlack, 1);
        text(img, tickLabel(y, ys), {area.x - 8, f.py(y)}, 0.42, 2, 1);
    }
    if (xTicks) {
        const double xs = niceTickStep(x1 - x0, 8);
        for (double x = std::ceil(x0 / xs) * xs; x <= x1 + xs * 1e-6; x += xs) {
            cv::line(img, {f.px(x), area.y + area.height}, {f.px(x), area.y + area.height + 5},
                     kBlack, 1);
            text(img, tickLabel(x, xs), {f.px(x), area.y + area.height + 9}, 0.42, 1, 0);
        }
        text(img, xLabel, {area.x + area.width / 2, img.rows - 26}, 0.5, 1, 0);
    }
    cv::rectangle(img, area, kBlack, 1);
    // The y label, rotated: drawn horizontally into a strip, then turned.
    int base = 0;
    const cv::Size size = cv::getTextSize(yLabel, kFont, 0.5, 1, &base);
    cv::Mat strip(size.height + base + 6, size.width + 6, CV_8UC3, kWhite);
    cv::putText(strip, yLabel, {3, size.height + 3}, kFont, 0.5, kBlack, 1, cv::LINE_AA);
    cv::Mat turned;
    cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int top = std::max(0, area.y + area.height / 2 - turned.rows / 2);
    const cv::Rect dst(6, top, turned.cols, std::min(turned.rows, img.rows - top));
    turned(cv::Rect(0, 0, dst.width, dst.height)).copyTo(img(dst));
    return f;
}

}  // namespace

cv::Scalar chartColor(size_t i) {
    static const cv::Scalar palette[] = {{31, 119, 180},  {214, 39, 40},   {44, 160, 44},
                                         {255, 127, 14},  {148, 103, 189}, {127, 127, 127},
                                         {140, 86, 75},   {23, 190, 207},  {188, 189, 34},
                                         {227, 119, 194}, {96, 64, 32},    {120, 180, 255}};
    return palette[i % 12];
}

double niceTickStep(double range, int ticks) {
    if (!(range > 0) || ticks < 1) return 1.0;
    const double raw = range / ticks;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

cv::Mat linePlot(const std::vector<ChartSeries>& series, const ChartAxes& axes, int width,
                 int height) {
    checkSize(width, height);
    if (!(axes.xMax > axes.xMin)) throw UsageError("line plot: empty x range");
    double yMin = axes.yMin, yMax = axes.yMax;
    if (!(yMax > yMin)) {
        yMin = 0;
        yMax = 0;
        for (const ChartSeries& s : series)
            for (double y : s.y)
                if (std::isfinite(y)) yMax = std::max(yMax, y);
        yMax = yMax > 0 ? yMax * 1.05 : 1.0;
    }
    for (const ChartSeries& s : series)
        if (s.x.size() != s.y.size())
            throw UsageError("line plot: series " + s.name + " has " + std::to_string(s.x.size()) +
                             " x and " + std::to_string(s.y.size()) + " y values");
    cv::Mat img(height, width, CV_8UC3, kWhite);
    const Frame f = drawFrame(img, axes.title, axes.xLabel, axes.yLabel, axes.xMin, axes.xMax, yMin,
                              yMax, true);
    cv::Mat plot = img(f.area);
    for (const ChartSeries& s : series) {
        std::vector<cv::Point> pts;
        for (size_t i = 0; i < s.x.size(); ++i)
            pts.emplace_back(f.px(s.x[i]) - f.area.x,
                             f.py(std::clamp(s.y[i], yMin, yMax)) - f.area.y);
        if (pts.size() > 1) cv::polylines(plot, pts, false, s.color, 2, cv::LINE_AA);
        if (axes.markers)
            for (const cv::Point& p : pts) cv::circle(plot, p, 4, s.color, cv::FILLED, cv::LINE_AA);
    }
    if (axes.legend)
        for (size_t i = 0; i < series.size(); ++i) {
            const cv::Point at(f.area.x + 14, f.area.y + 16 + 22 * int(i));
            cv::line(img, at, at + cv::Point(26, 0), series[i].color, 3, cv::LINE_AA);
            text(img, series[i].name, at + cv::Point(34, 0), 0.5, 0, 1);
        }
    return img;
}

cv::Mat chartLegend(const std::vector<ChartSeries>& series, int width, int height) {
    checkSize(width, height);
    cv::Mat img(height, width, CV_8UC3, kWhite);
    for (size_t i = 0; i < series.size(); ++i) {
        const cv::Point at(14, 60 + 26 * int(i));
        cv::line(img, at, at + cv::Point(26, 0), series[i].color, 3, cv::LINE_AA);
        text(img, series[i].name, at + cv::Point(34, 0), 0.5, 0, 1);
    }
    return img;
}

cv::Mat barChart(const std::vector<ChartBar>& bars, const std::string& title,
                 const std::string& yLabel, int width, int height) {
    checkSize(width, height);
    double yMax = 0;
    for (const ChartBar& b : bars)
        if (std::isfinite(b.value)) yMax = std::max(yMax, b.value + std::max(0.0, b.error));
    yMax = yMax > 0 ? yMax * 1.15 : 1.0;
    cv::Mat img(height, width, CV_8UC3, kWhite);
    const Frame f = drawFrame(img, title, "", yLabel, 0, double(std::max<size_t>(1, bars.size())),
                              0, yMax, false);
    // Labels wider than their slot alternate between two rows, so neighbours never overlap.
    const double slot = double(f.area.width) / double(std::max<size_t>(1, bars.size()));
    bool stagger = false;
    for (const ChartBar& b : bars) {
        int base = 0;
        stagger |= cv::getTextSize(b.label, kFont, kBarLabelScale, 1, &base).width > slot - 6;
    }
    for (size_t i = 0; i < bars.size(); ++i) {
        const ChartBar& b = bars[i];
        const int left = f.px(double(i) + 0.18), right = f.px(double(i) + 0.82);
        const int mid = (left + right) / 2;
        const double v = std::isfinite(b.value) ? std::max(0.0, b.value) : 0.0;
        cv::rectangle(img, cv::Point(left, f.py(v)), cv::Point(right, f.py(0)), b.color,
                      cv::FILLED);
        cv::rectangle(img, cv::Point(left, f.py(v)), cv::Point(right, f.py(0)), kBlack, 1);
        int labelTop = f.py(v);
        if (b.error > 0) {
            const int hi = f.py(std::min(yMax, v + b.error)), lo = f.py(std::max(0.0, v - b.error));
            cv::line(img, {mid, hi}, {mid, lo}, kBlack, 2, cv::LINE_AA);
            cv::line(img, {mid - 8, hi}, {mid + 8, hi}, kBlack, 2, cv::LINE_AA);
            cv::line(img, {mid - 8, lo}, {mid + 8, lo}, kBlack, 2, cv::LINE_AA);
            labelTop = hi;
        }
        text(img, fmt::format("{:.3f}", b.value), {mid, labelTop - 6}, 0.45, 1, 2);
        const int row = stagger && i % 2 == 1 ? kBarLabelRow : 0;
        text(img, b.label, {mid, f.area.y + f.area.height + 10 + row}, kBarLabelScale, 1, 0);
    }
    return img;
}

}  // namespace proreff
