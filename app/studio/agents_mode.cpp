// The agents mode's logic and viewports: opening challenges or a run folder, stepping the live
// agents, the timeline over the episode logs, and each agent's observed cloud and path on the GPU.
#include "app/studio/agents_mode.h"

#include "app/studio/background_job.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <tuple>

#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/search/agent_factory.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/episode_replay.h"

namespace proreff::app {

namespace {

constexpr size_t kMaxAgents = AgentsMode::kMaxAgentsShown;

const Eigen::Vector3f kPathColors[kMaxAgents] = {
    {1.f, 0.55f, 0.1f}, {0.2f, 0.9f, 0.4f}, {0.3f, 0.6f, 1.f}, {0.95f, 0.3f, 0.8f}};
const Eigen::Vector3f kGoalColor{1.f, 0.15f, 0.15f}, kStartColor{1.f, 1.f, 1.f};

std::vector<std::filesystem::path> episodeFiles(const std::filesystem::path& runs) {
    if (!std::filesystem::is_directory(runs))
        throw DataError(runs.string(), "not a run folder of proreff search");
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(runs)) {
        const std::string n = e.path().filename().string();
        if (e.is_regular_file() && n.rfind("episodes", 0) == 0 && e.path().extension() == ".jsonl")
            out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    if (out.empty()) throw DataError(runs.string(), "no episodes*.jsonl in the run folder");
    return out;
}

Challenge challengeOf(const Episode& e) {
    Challenge c;
    c.id = e.challenge;
    c.scan = e.scan;
    c.start = e.start;
    c.target = e.target;
    c.goals = e.goals;
    c.multiFloor = e.multiFloor;
    return c;
}

std::vector<std::string> defaultAgents(const StudioOptions& o) {
    if (!o.agents.empty()) return o.agents;
    return o.model.empty() ? std::vector<std::string>{"qf-dino", "bfs"}
                           : std::vector<std::string>{"qf-dino", "proreff"};
}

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
    for (size_t i = 0; i < tracks_.size(); ++i)
        out.push_back({kPathColors[i % kMaxAgents], false,
                       tracks_[i].name + ": path (arrows), viewpoints seen (squares), now (disc)"});
    out.push_back({kStartColor, true, "start viewpoint"});
    out.push_back({kGoalColor, true, "goal viewpoints (the success region's)"});
    return out;
}

void AgentsMode::requireOpened() const {
    if (!opening_.empty())
        throw UsageError(
            fmt::format("still opening challenge {} (its building is loading)", opening_));
    if (!opened())
        throw UsageError(
            "the agents mode needs `proreff view --data DATA --challenges C.json` or --runs RUNS");
}

const Challenge* AgentsMode::challenge() const {
    return challenge_ < challenges_.size() ? &challenges_[challenge_] : nullptr;
}

void AgentsMode::open(Studio& s) {
    wait(s);
    const StudioOptions& o = s.options();
    if (o.data.empty()) throw UsageError("the agents mode needs --data DATA");
    if (!o.runs.empty() && !o.challenges.empty())
        throw UsageError("give --challenges (live agents) or --runs (replay), not both");
    // Read everything first: a bad file leaves the mode as it was.
    std::vector<Challenge> challenges;
    std::vector<Episode> runEpisodes;
    std::vector<std::string> agentNames;
    const bool replay = !o.runs.empty();
    if (replay) {
        std::set<std::string> seen;
        for (const auto& file : episodeFiles(o.runs)) {
            EpisodeFile read = readEpisodeFile(file);
            if (read.blankLines)
                fmt::print(stderr, "{}: {} blank line{} skipped\n", file.string(), read.blankLines,
                           read.blankLines == 1 ? "" : "s");
            if (read.badLastLine)
                fmt::print(stderr, "{}: {} (left out; a run still writing, or interrupted)\n",
                           file.string(), read.lastLineProblem);
            for (Episode& e : read.episodes) {
                if (seen.insert(e.challenge).second) challenges.push_back(challengeOf(e));
                runEpisodes.push_back(std::move(e));
            }
        }
        if (runEpisodes.empty()) throw DataError(o.runs.string(), "the run has no episodes");
        agentNames = o.agents.empty() ? replayOpeningAgents(runEpisodes) : o.agents;
    } else {
        const ChallengeSet set = readChallenges(o.challenges);
        checkChallenges(o.data, set);
        challenges = set.challenges;
        agentNames = defaultAgents(o);
        if (agentNames.size() < 2 || agentNames.size() > kMaxAgents)
            throw UsageError(fmt::format("--agents takes 2 to {} agents, got {}", kMaxAgents,
                                         agentNames.size()));
    }
    replay_ = replay;
    seed_ = o.seed;
    challenges_ = std::move(challenges);
    runEpisodes_ = std::move(runEpisodes);
    agentNames_ = std::move(agentNames);
    selectChallenge(s, o.challenge.empty() ? challenges_.front().id : o.challenge);
}

void AgentsMode::selectChallenge(Studio& s, const std::string& id) {
    if (challenges_.empty()) requireOpened();
    wait(s);
    size_t found = challenges_.size();
    std::string known;
    for (size_t i = 0; i < challenges_.size(); ++i) {
        if (challenges_[i].id == id) found = i;
        if (i < 20) known += (known.empty() ? "" : ", ") + challenges_[i].id;
    }
    if (found == challenges_.size())
        throw UsageError(fmt::format("unknown challenge '{}' (known: {}{})", id, known,
                                     challenges_.size() > 20 ? ", ..." : ""));
    if (s.data().scan == challenges_[found].scan) {
        opening_ = id;
        return startWorld(s, found);
    }
    // Another building: it loads off the UI thread (the view keeps drawing), then its world.
    s.selectScan(challenges_[found].scan, [this, &s, found] { startWorld(s, found); });
    rememberStyles();
    tracks_.clear();  // they belong to the building shown until then
    opening_ = id;
}

std::string AgentsMode::busyWith() const {
    if (!opening_.empty()) return "opening challenge " + opening_;
    return busy() ? "agents deciding" : "";
}

std::pair<std::vector<std::string>, std::string> AgentsMode::worldKey(const Studio& s,
                                                                      const Challenge& c) const {
    if (s.data().scan != c.scan)
        throw UsageError(fmt::format("challenge {} is in scan {}, not in the loaded {}", c.id,
                                     c.scan, s.data().scan));
    if (s.data().encoder.empty())
        throw UsageError(fmt::format("scan {} has no feature cloud to show", c.scan));
    std::vector<std::string> encoders{kDinoRole, s.data().encoder};
    if (!replay_)
        for (const std::string& a : agentNames_)
            for (const std::string& e : agentEncoders(a)) encoders.push_back(e);
    std::sort(encoders.begin(), encoders.end());
    encoders.erase(std::unique(encoders.begin(), encoders.end()), encoders.end());
    return {encoders, c.scan + "|" + fmt::format("{}", fmt::join(encoders, ","))};
}

void AgentsMode::startWorld(Studio& s, size_t challenge) {
    const Challenge& c = challenges_[challenge];
    auto [encoders, key] = worldKey(s, c);
    if (world_ && worldScan_ == key) return finishOpening(s, challenge);
    // The world's clouds and index load off the UI thread; poll() or wait() take it in.
    WorldJob job;
    job.challenge = challenge;
    job.key = key;
    job.result = std::async(std::launch::async,
                            [data = s.options().data, scan = c.scan, encoders = encoders] {
                                SearchWorldOptions wo;
                                wo.encoders = encoders;
                                wo.goals = false;
                                return std::make_unique<SearchWorld>(data, scan, wo);
                            });
    worldJob_ = std::move(job);
}

void AgentsMode::finishWorld(Studio& s, bool wait) {
    if (!opening_.empty() && !worldJob_ && !s.loading()) {
        opening_.clear();  // its building failed to load (the studio said why)
        return;
    }
    std::optional<WorldJob> job = takeFinished(worldJob_, wait);
    if (!job) return;
    // The tracks' runners hold the world they were made on: they go before it does.
    rememberStyles();
    tracks_.clear();
    try {
        world_ = job->result.get();
    } catch (...) {
        opening_.clear();
        world_.reset();
        worldScan_.clear();
        throw;
    }
    worldScan_ = job->key;
    finishOpening(s, job->challenge);
}

void AgentsMode::finishOpening(Studio& s, size_t challenge) {
    opening_.clear();
    challenge_ = challenge;
    reopen(s);  // the world fits: only the target's similarity
}

void AgentsMode::reopen(Studio& s) {
    openWorld(s, challenges_[challenge_]);
    makeTracks(s);
}

void AgentsMode::openWorld(Studio& s, const Challenge& c) {
    auto [encoders, key] = worldKey(s, c);
    if (!world_ || worldScan_ != key) {
        SearchWorldOptions wo;
        wo.encoders = encoders;
        wo.goals = false;
        world_.reset();
        world_ = std::make_unique<SearchWorld>(s.options().data, c.scan, wo);
        worldScan_ = key;
    }
    encoder_ = s.data().encoder;
    const auto sim = world_->similarities(encoder_, c.target);
    similarity_.assign(sim.begin(), sim.end());
}

void AgentsMode::makeTracks(Studio& s) {
    wait(s);
    const Challenge& c = challenges_[challenge_];
    rememberStyles();
    tracks_.clear();
    playing = false;
    if (replay_) {
        for (const Episode& e : runEpisodes_) {
            if (e.challenge != c.id) continue;
            if (!agentNames_.empty() &&
                std::find(agentNames_.begin(), agentNames_.end(), e.agent) == agentNames_.end())
                continue;
            if (tracks_.size() == kMaxAgents) {
                s.notify(
                    fmt::format("challenge {}: showing {} of the run's agents ({}); pick others "
                                "with `agents` or the Agents panel",
                                c.id, kMaxAgents, fmt::join(runAgents(), ", ")));
                break;
            }
            AgentTrack t;
            t.name = e.agent;
            for (const AgentTrack& o : tracks_)
                if (o.name == e.agent) t.name = fmt::format("{} tau={:g}", e.agent, e.tau);
            t.replay = e;
            tracks_.push_back(std::move(t));
        }
        if (tracks_.empty())
            throw UsageError(
                fmt::format("the run has no episode of challenge {} for the agents "
                            "asked",
                            c.id));
        timeline_ = 0;
    } else {
        // As `search` makes them (benchmark_run.cpp): the same seed gives the same decisions.
        AgentParams params;
        params.model = s.options().model.string();
        params.seed = seed_;
        params.tau = tau_;
        EpisodeOptions options;
        options.seed = seed_;
        for (const std::string& name : agentNames_) {
            AgentTrack t;
            t.name = name;
            t.agent = createAgent(name, params);
            t.runner = std::make_unique<EpisodeRunner>(*world_, c, *t.agent, options);
            tracks_.push_back(std::move(t));
        }
        takeIn();
        timeline_ = 0;
    }
    for (AgentTrack& t : tracks_) {  // the user's colour map and range outlive the tracks
        t.similarity.copyStyle(similarityStyle_);
        t.cells.copyStyle(cellsStyle_);
    }
    s.notify(fmt::format("agents: challenge {} ({} in {}, from {}){}, {}", c.id, c.target, c.scan,
                         c.start, replay_ ? "" : fmt::format(", seed {}", seed_), summary()));
}

std::vector<std::string> AgentsMode::runAgents() const {
    std::vector<std::string> out;
    const Challenge* c = challenge();
    if (!c) return out;
    for (const Episode& e : runEpisodes_)
        if (e.challenge == c->id && std::find(out.begin(), out.end(), e.agent) == out.end())
            out.push_back(e.agent);
    return out;
}

void AgentsMode::setSeed(Studio& s, uint64_t seed) {
    requireOpened();
    if (replay_) throw UsageError("a replay shows the run's seed: go live first (`live`)");
    seed_ = seed;
    makeTracks(s);
}

void AgentsMode::live(Studio& s) {
    requireOpened();
    wait(s);
    if (!replay_) return;
    std::vector<std::string> names;
    std::optional<uint64_t> seed;
    double tau = tau_;
    for (const AgentTrack& t : tracks_) {
        if (std::find(names.begin(), names.end(), t.replay.agent) == names.end())
            names.push_back(t.replay.agent);
        if (!seed && t.replay.runSeed) seed = t.replay.runSeed;
        if (t.replay.agent == "proreff") tau = t.replay.tau;
    }
    if (names.size() < 2)
        throw UsageError("live needs 2 to 4 different agents shown (pick them with `agents`)");
    const auto saved = std::tuple(agentNames_, seed_, tau_);
    replay_ = false;
    agentNames_ = names;
    seed_ = seed.value_or(0);
    tau_ = tau;
    try {
        reopen(s);
    } catch (...) {
        replay_ = true;
        std::tie(agentNames_, seed_, tau_) = saved;
        reopen(s);
        throw;
    }
    if (!seed) s.notify("live: the run's episodes carry no run seed; seed 0");
}

void AgentsMode::setAgents(Studio& s, const std::vector<std::string>& names) {
    requireOpened();
    wait(s);
    if (names.empty() || names.size() > kMaxAgents)
        throw UsageError(fmt::format("agents takes 1 to {} names", kMaxAgents));
    if (!replay_ && names.size() < 2)
        throw UsageError(fmt::format("agents takes 2 to {} names", kMaxAgents));
    const std::vector<std::string> old = agentNames_;
    agentNames_ = names;
    if (!replay_ && worldKey(s, challenges_[challenge_]).second != worldScan_) {
        // Agents of another encoder: their world loads off the UI thread (the view keeps
        // drawing the shown agents), then poll() makes the tracks.
        opening_ = challenges_[challenge_].id;
        startWorld(s, challenge_);
        return;
    }
    try {
        reopen(s);
    } catch (...) {
        agentNames_ = old;
        reopen(s);
        throw;
    }
}

void AgentsMode::rememberStyles() {
    if (tracks_.empty()) return;
    similarityStyle_.copyStyle(tracks_.front().similarity);
    cellsStyle_.copyStyle(tracks_.front().cells);
}

int AgentsMode::maxStep() const {
    int n = 0;
    for (const AgentTrack& t : tracks_) n = std::max(n, int(t.episode().decisions.size()));
    return n;
}

AgentsMode::~AgentsMode() {
    if (work_.valid()) work_.wait();
    if (worldJob_) worldJob_->result.wait();
}

void AgentsMode::settle(Studio& s) {
    wait(s);
}

void AgentsMode::launch(Studio& s, std::function<void()> work, bool wait) {
    if (busy()) {
        if (!wait) {
            s.notify("agents: still deciding (the last step has not finished)");
            return;
        }
        this->wait(s);
    }
    // The worker touches only the agents and runners; the UI reads the tracks' copies.
    work_ = std::async(std::launch::async, std::move(work));
    if (wait) {
        this->wait(s);
    } else {
        s.notify("agents: deciding ...");
    }
}

void AgentsMode::poll(Studio& s) {
    finishWorld(s, false);
    if (!busy() || work_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    auto finished = std::move(work_);
    takeIn();
    timeline_ = maxStep();
    finished.get();  // rethrows the worker's error, after taking in what it did
    s.notify(summary());
}

void AgentsMode::wait(Studio& s) {
    finishWorld(s, true);
    if (!busy()) return;
    work_.wait();
    poll(s);
}

void AgentsMode::takeIn() {
    for (AgentTrack& t : tracks_)
        if (t.runner) {
            t.shown = t.runner->episode();
            t.shownDone = t.runner->done();
        }
}

void AgentsMode::step(Studio& s, int n, bool wait) {
    requireOpened();
    if (replay_) {
        setTimeline(s, timeline_ + n);
        return;
    }
    launch(
        s,
        [this, n] {
            for (int k = 0; k < n; ++k)
                for (AgentTrack& t : tracks_)
                    if (!t.runner->done()) t.runner->step();
        },
        wait);
}

void AgentsMode::runAll(Studio& s, bool wait) {
    requireOpened();
    if (replay_) {
        setTimeline(s, maxStep());
        return;
    }
    launch(
        s,
        [this] {
            for (AgentTrack& t : tracks_) t.runner->run();
        },
        wait);
}

void AgentsMode::setTimeline(Studio& s, int step) {
    requireOpened();
    timeline_ = std::clamp(step, 0, maxStep());
    s.notify(summary());
}

void AgentsMode::reset(Studio& s) {
    requireOpened();
    if (replay_) {
        setTimeline(s, 0);
        return;
    }
    makeTracks(s);
}

std::string AgentsMode::summary() const {
    std::string out = fmt::format("step {} of {}:", timeline_, maxStep());
    for (const AgentTrack& t : tracks_) {
        const Episode& e = t.episode();
        const std::vector<std::string> visited = visitedPrefix(e, timeline_);
        size_t points = 0;
        if (world_)
            for (const std::string& id : visited)
                if (const int node = world_->graph().nodeOf(id); node >= 0)
                    points += world_->observation(encoder_, node).size();
        out += fmt::format(" {} path {} visited {} points {}", t.name,
                           pathPrefix(e, timeline_).size(), visited.size(), points);
        if (t.done() && timeline_ >= int(e.decisions.size()))
            out += fmt::format(" ({}{})", e.success ? "success, " : "", e.stopReason);
        out += ";";
    }
    if (!out.empty() && out.back() == ';') out.pop_back();
    return out;
}

int AgentsMode::viewportCount(const Studio&) const {
    return std::max<int>(1, int(tracks_.size()));
}

std::string AgentsMode::viewportTitle(const Studio& s, int i) const {
    if (size_t(i) >= tracks_.size()) return "agents: no challenge open";
    const AgentTrack& t = tracks_[size_t(i)];
    const Episode& e = t.episode();
    std::string title =
        fmt::format("{}: step {}/{}", t.name, clampSteps(e, timeline_), e.decisions.size());
    if (t.done() && timeline_ >= int(e.decisions.size()))
        title += e.success ? " success" : " failed (" + e.stopReason + ")";
    if (s.coloring() == cellsColoring_.get()) {
        const StepRecord* d = cellDecision(s, size_t(i));
        const size_t l = size_t(s.state().level);
        if (!d)
            title += " | no cell scores";
        else if (l < s.levelRadii().size())
            title += fmt::format(" | D of step {}, r = {:.1f} m", d->step, s.levelRadii()[l]);
        else
            title += fmt::format(" | D of step {}, level {}", d->step, l);
    }
    return title;
}

void AgentsMode::upload(Studio& s, size_t i) {
    AgentTrack& t = tracks_[i];
    const Episode& e = t.episode();
    const std::string name = replay_ ? s.options().runs.string() : t.name;
    const std::vector<int> visited = nodesOf(*world_, visitedPrefix(e, timeline_), name);
    const std::vector<PointRange> ranges = observedRanges(*world_, s.data().encoder, visited);
    std::vector<uint8_t> mask = rangeMask(ranges, s.data().positions.size());
    t.observedPoints = size_t(std::count(mask.begin(), mask.end(), uint8_t(1)));
    const std::vector<uint8_t>& shown = s.visibility();  // the floor filter and ceiling cut
    if (shown.size() == mask.size())
        for (size_t k = 0; k < mask.size(); ++k) mask[k] &= shown[k];
    t.mask = std::move(mask);
    t.maskKey = ++masks_;

    const Eigen::Vector3f color = kPathColors[i % kMaxAgents];
    const NavGraph& g = world_->graph();
    const std::vector<int> path = nodesOf(*world_, pathPrefix(e, timeline_), name);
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
    if (!t.path) t.path = std::make_unique<LineRenderer>();
    t.path->setLineWidth(2.f);
    t.path->setSegments(segments);
    t.path->setMarkers(markers);
    t.uploadedStep = timeline_;
    t.uploadedVisibility = s.visibilityVersion();
}

void AgentsMode::drawViewport(Studio& s, int i, const Viewport& vp) {
    const StudioState& st = s.state();
    if (size_t(i) >= tracks_.size()) {
        s.view().draw(vp, st.camera, st.layers, nullptr, s.visibility(), s.visibilityVersion(),
                      st.pointSize);
        return;
    }
    const AgentTrack& t = tracks_[size_t(i)];
    if (t.uploadedStep != timeline_ || t.uploadedVisibility != s.visibilityVersion())
        upload(s, size_t(i));
    Coloring* c = s.coloring();
    s.view().draw(vp, st.camera, st.layers, c ? c->quantity(s, i) : nullptr, t.mask, t.maskKey,
                  st.pointSize);
    tracks_[size_t(i)].path->draw(
        st.camera.view(), st.camera.projection(float(vp.width) / float(std::max(vp.height, 1))));
}

}  // namespace proreff::app
