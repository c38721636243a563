// The agents mode's views: the session opened from the studio's options, each run's observed
// cloud and path on the GPU, the viewports and their titles.
#include "app/studio/agents_mode.h"
#include "app/studio/cells_coloring.h"

#include <fmt/core.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "app/studio/studio.h"
#include "core/search/episode_replay.h"

namespace proreff::app {

namespace {

constexpr size_t kMaxAgents = AgentsMode::kMaxAgentsShown;

const Eigen::Vector3f kPathColors[kMaxAgents] = {
    {1.f, 0.55f, 0.1f}, {0.2f, 0.9f, 0.4f}, {0.3f, 0.6f, 1.f}, {0.95f, 0.3f, 0.8f}};
const Eigen::Vector3f kGoalColor{1.f, 0.15f, 0.15f}, kStartColor{1.f, 1.f, 1.f};

void appendArrow(std::vector<LineSegment>& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                 const Eigen::Vector3f& color) {
    out.push_back({a, b, color});
    const Eigen::Vector3f d = b - a;
    const float len = d.norm();
    if (len < 1e-4f) return;
    const Eigen::Vector3f u = d / len;
    Eigen::Vector3f side = u.cross(Eigen::Vector3f::UnitZ());
    if (side.norm() < 1e-3f) side = Eigen::Vector3f::UnitX();
    side.normalize();
    const float head = std::min(0.35f, 0.4f * len);
    const Eigen::Vector3f tip = a + 0.6f * d;  // mid-edge arrowheads stay clear of the markers
    out.push_back({tip, tip - head * u + 0.5f * head * side, color});
    out.push_back({tip, tip - head * u - 0.5f * head * side, color});
}

}  // namespace

std::vector<AgentsMode::LegendEntry> AgentsMode::legend() const {
    std::vector<LegendEntry> out;
    const std::vector<AgentRun>& runs = session_.runs();
    for (size_t i = 0; i < runs.size(); ++i)
        out.push_back({kPathColors[i % kMaxAgents], false,
                       runs[i].name + ": path (arrows), viewpoints seen (squares), now (disc)"});
    out.push_back({kStartColor, true, "start viewpoint"});
    out.push_back({kGoalColor, true, "goal viewpoints (the success region's)"});
    return out;
}

AgentsMode::~AgentsMode() = default;

void AgentsMode::connect(Studio& s) {
    session_.connect(
        [&s] {
            AgentsInputs in;
            in.data = s.options().data;
            in.model = s.options().model;
            in.scan = s.data().scan;
            in.encoder = s.data().encoder;
            return in;
        },
        [&s](const std::string& message) { s.notify(message); });
}

void AgentsMode::open(Studio& s) {
    connect(s);
    const StudioOptions& o = s.options();
    AgentsSource source;
    source.challenges = o.challenges;
    source.runs = o.runs;
    source.agents = o.agents;
    source.seed = o.seed;
    for (const std::string& note : session_.open(source)) fmt::print(stderr, "{}\n", note);
    selectChallenge(s, o.challenge.empty() ? session_.challenges().front().id : o.challenge);
}

void AgentsMode::selectChallenge(Studio& s, const std::string& id) {
    wait(s);
    const size_t i = session_.findChallenge(id);
    const Challenge& c = session_.challenges()[i];
    if (s.data().scan == c.scan) return session_.openChallenge(i);
    // Another building: it loads off the UI thread (the view keeps drawing), then its world.
    s.selectScan(c.scan, [this, i] { session_.openChallenge(i); });
    session_.beginOpening(i);
}

std::string AgentsMode::busyWith() const {
    return session_.busyWith();
}

void AgentsMode::setAgents(Studio& s, const std::vector<std::string>& names) {
    wait(s);
    session_.setAgents(names);
}

void AgentsMode::step(Studio&, int n, bool wait) {
    session_.step(n, wait);
}

void AgentsMode::runAll(Studio&, bool wait) {
    session_.runAll(wait);
}

void AgentsMode::endFailedOpening(const Studio& s) {
    if (session_.opening() && !session_.worldBuilding() && !s.loading())
        session_.cancelOpening();  // its building failed to load (the studio said why)
}

void AgentsMode::poll(Studio& s) {
    endFailedOpening(s);
    session_.poll();
}

void AgentsMode::wait(Studio& s) {
    endFailedOpening(s);
    session_.wait();
}

void AgentsMode::settle(Studio& s) {
    wait(s);
}

void AgentsMode::setTimeline(Studio&, int step) {
    session_.setTimeline(step);
}

void AgentsMode::reset(Studio&) {
    session_.reset();
}

void AgentsMode::setSeed(Studio&, uint64_t seed) {
    session_.setSeed(seed);
}

void AgentsMode::live(Studio& s) {
    wait(s);
    session_.live();
}

void AgentsMode::syncViews() {
    if (viewsFor_ == session_.runsVersion() && views_.size() == session_.runs().size()) return;
    if (!views_.empty()) {  // the user's colour map and range outlive the runs
        similarityStyle_.copyStyle(views_.front().similarity);
        cellsStyle_.copyStyle(views_.front().cells);
    }
    views_.clear();
    views_.resize(session_.runs().size());
    for (AgentView& v : views_) {
        v.similarity.copyStyle(similarityStyle_);
        v.cells.copyStyle(cellsStyle_);
    }
    viewsFor_ = session_.runsVersion();
    playing = false;
}

int AgentsMode::viewportCount(const Studio&) const {
    return std::max<int>(1, int(session_.runs().size()));
}

std::string AgentsMode::viewportTitle(const Studio& s, int i) const {
    const std::vector<AgentRun>& runs = session_.runs();
    if (size_t(i) >= runs.size()) return "agents: no challenge open";
    const AgentRun& t = runs[size_t(i)];
    const Episode& e = t.episode();
    const int timeline = session_.timeline();
    std::string title =
        fmt::format("{}: step {}/{}", t.name, clampSteps(e, timeline), e.decisions.size());
    if (t.done() && timeline >= int(e.decisions.size()))
        title += e.success ? " success" : " failed (" + e.stopReason + ")";
    if (s.coloring() == cellsColoring_.get()) {
        const StepRecord* d = cellDecision(s, size_t(i));
        const size_t l = size_t(s.state().level);
        if (!d)
            title += " | no cell scores";
        else if (l < cellParams().radii.size())
            title += fmt::format(" | D of step {}, r = {:.1f} m", d->step, cellParams().radii[l]);
        else
            title += fmt::format(" | D of step {}, level {}", d->step, l);
    }
    return title;
}

void AgentsMode::upload(Studio& s, size_t i) {
    AgentView& v = views_[i];
    const Episode& e = session_.runs()[i].episode();
    const SearchWorld& world = *session_.world();
    const int timeline = session_.timeline();
    const std::string name = session_.sourceOf(i);
    const std::vector<int> visited = nodesOf(world, visitedPrefix(e, timeline), name);
    const std::vector<PointRange> ranges = observedRanges(world, s.data().encoder, visited);
    std::vector<uint8_t> mask = rangeMask(ranges, s.data().positions.size());
    const std::vector<uint8_t>& shown = s.visibility();  // the floor filter and ceiling cut
    if (shown.size() == mask.size())
        for (size_t k = 0; k < mask.size(); ++k) mask[k] &= shown[k];
    v.mask = std::move(mask);
    v.maskKey = ++masks_;

    const Eigen::Vector3f color = kPathColors[i % kMaxAgents];
    const NavGraph& g = world.graph();
    const std::vector<int> path = nodesOf(world, pathPrefix(e, timeline), name);
    std::vector<LineSegment> segments;
    std::vector<Marker> markers;
    auto at = [&](int node) { return Eigen::Vector3f(g.position(node).cast<float>()); };
    for (size_t k = 1; k < path.size(); ++k)
        appendArrow(segments, at(path[k - 1]), at(path[k]), color);
    for (int node : visited) markers.push_back({at(node), color, 7.f, MarkerShape::Square});
    for (const std::string& id : e.goals)
        if (const int node = g.nodeOf(id); node >= 0)
            markers.push_back({at(node), kGoalColor, 9.f, MarkerShape::Sphere});
    if (!path.empty()) {
        markers.push_back({at(path.front()), kStartColor, 10.f, MarkerShape::Sphere});
        markers.push_back({at(path.back()), color, 14.f, MarkerShape::Sphere});
    }
    if (!v.path) v.path = std::make_unique<LineRenderer>();
    v.path->setLineWidth(2.f);
    v.path->setSegments(segments);
    v.path->setMarkers(markers);
    v.uploadedStep = timeline;
    v.uploadedVisibility = s.visibilityVersion();
}

void AgentsMode::drawViewport(Studio& s, int i, const Viewport& vp) {
    const StudioState& st = s.state();
    syncViews();
    if (size_t(i) >= views_.size() || !session_.world()) {
        s.view().draw(vp, st.camera, st.layers, nullptr, s.visibility(), s.visibilityVersion(),
                      st.pointSize);
        return;
    }
    AgentView& v = views_[size_t(i)];
    if (v.uploadedStep != session_.timeline() || v.uploadedVisibility != s.visibilityVersion())
        upload(s, size_t(i));
    Coloring* c = s.coloring();
    s.view().draw(vp, st.camera, st.layers, c ? c->quantity(s, i) : nullptr, v.mask, v.maskKey,
                  st.pointSize);
    v.path->draw(st.camera.view(),
                 st.camera.projection(float(vp.width) / float(std::max(vp.height, 1))));
}

}  // namespace proreff::app
