#include "core/synthhouse/prior_agreement.h"

#include <cmath>
#include <map>

#include "core/synthhouse/catalogue.h"

namespace proreff {

namespace {

using Row = std::map<std::string, double>;

std::map<std::string, Row> asRows(const LanguagePrior& table) {
    std::map<std::string, Row> out;
    for (const auto& [category, rooms] : table)
        for (const auto& [room, weight] : rooms)
            if (room != "*") out[category][room] += weight;
    return out;
}

}  // namespace

PriorAgreement measurePriorAgreement(const LanguagePrior& prior) {
    const Catalogue& catalogue = synthCatalogue();
    PriorAgreement a;
    a.categories = catalogue.targetCategories();
    for (const RoomType& r : catalogue.rooms) a.rooms.push_back(r.code);
    const auto placed = asRows(catalogue.categoryRoomPrior());
    const auto written = asRows(prior);
    std::vector<double> x, y;
    double cosines = 0;
    for (const std::string& c : a.categories) {
        const auto pi = placed.find(c);
        const auto wi = written.find(c);
        double dot = 0, nx = 0, ny = 0;
        for (const std::string& r : a.rooms) {
            const double p = pi == placed.end() || !pi->second.count(r) ? 0 : pi->second.at(r);
            const double w = wi == written.end() || !wi->second.count(r) ? 0 : wi->second.at(r);
            x.push_back(p);
            y.push_back(w);
            dot += p * w, nx += p * p, ny += w * w;
            a.placed += p > 0;
            a.written += w > 0;
            a.shared += p > 0 && w > 0;
            a.missing += p > 0 && w == 0;
            a.spurious += w > 0 && p == 0;
        }
        cosines += nx > 0 && ny > 0 ? dot / std::sqrt(nx * ny) : 0;
    }
    a.meanRowCosine = a.categories.empty() ? 0 : cosines / double(a.categories.size());
    const double n = double(x.size());
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    a.correlation = sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
    return a;
}

}  // namespace proreff
