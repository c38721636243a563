#include "app/studio/agents_session.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <tuple>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/search/agent_factory.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_replay.h"

namespace proreff::app {

namespace {

constexpr size_t kMaxAgents = AgentsSession::kMaxAgents;

template <class T>
bool ready(const std::future<T>& f) {
    return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

AgentsSession::AgentsSession(Inputs inputs, Notify notify)
    : inputs_(std::move(inputs)), notify_(std::move(notify)) {}

AgentsSession::~AgentsSession() {
    if (work_.valid()) work_.wait();
    if (worldJob_) worldJob_->result.wait();
}

void AgentsSession::connect(Inputs inputs, Notify notify) {
    inputs_ = std::move(inputs);
    notify_ = std::move(notify);
}

AgentsInputs AgentsSession::inputs() const {
    return inputs_ ? inputs_() : AgentsInputs{};
}

void AgentsSession::say(const std::string& message) const {
    if (notify_) notify_(message);
}

void AgentsSession::requireOpened() const {
    if (!opening_.empty())
        throw UsageError(
            fmt::format("still opening challenge {} (its building is loading)", opening_));
    if (!opened())
        throw UsageError(
            "the agents mode needs `proreff view --data DATA --challenges C.json` or --runs RUNS");
}

const Challenge* AgentsSession::challenge() const {
    return challenge_ < challenges_.size() ? &challenges_[challenge_] : nullptr;
}

std::vector<std::string> AgentsSession::open(const AgentsSource& source) {
    wait();
    const AgentsInputs in = inputs();
    if (in.data.empty()) throw UsageError("the agents mode needs --data DATA");
    if (!source.runs.empty() && !source.challenges.empty())
        throw UsageError("give --challenges (live agents) or --runs (replay), not both");
    if (source.runs.empty() && source.challenges.empty())
        throw UsageError(
            "the agents mode needs `proreff view --data DATA --challenges C.json` or --runs RUNS");
    // Read everything first: a bad file leaves the session as it was.
    std::vector<Challenge> challenges;
    std::vector<Episode> runEpisodes;
    std::vector<std::string> agentNames, notes;
    const bool replay = !source.runs.empty();
    if (replay) {
        RunReplay run = readRunReplay(source.runs);
        challenges = std::move(run.challenges);
        runEpisodes = std::move(run.episodes);
        notes = std::move(run.notes);
        agentNames = source.agents.empty() ? replayOpeningAgents(runEpisodes) : source.agents;
    } else {
        const ChallengeSet set = readChallenges(source.challenges);
        checkChallenges(in.data, set);
        challenges = set.challenges;
        agentNames = source.agents;
        if (agentNames.empty())
            agentNames = in.model.empty() ? std::vector<std::string>{"qf-dino", "bfs"}
                                          : std::vector<std::string>{"qf-dino", "proreff"};
        if (agentNames.size() < 2 || agentNames.size() > kMaxAgents)
            throw UsageError(fmt::format("--agents takes 2 to {} agents, got {}", kMaxAgents,
                                         agentNames.size()));
    }
    if (challenges.empty())
        throw DataError((replay ? source.runs : source.challenges).string(), "no challenges");
    replay_ = replay;
    runFolder_ = replay ? source.runs : std::filesystem::path();
    seed_ = source.seed;
    tau_ = 0.3;
    challenges_ = std::move(challenges);
    runEpisodes_ = std::move(runEpisodes);
    agentNames_ = std::move(agentNames);
    challenge_ = 0;
    clearRuns();
    return notes;
}

size_t AgentsSession::findChallenge(const std::string& id) const {
    if (challenges_.empty()) requireOpened();
    std::string known;
    for (size_t i = 0; i < challenges_.size(); ++i) {
        if (challenges_[i].id == id) return i;
        if (i < 20) known += (known.empty() ? "" : ", ") + challenges_[i].id;
    }
    throw UsageError(fmt::format("unknown challenge '{}' (known: {}{})", id, known,
                                 challenges_.size() > 20 ? ", ..." : ""));
}

void AgentsSession::beginOpening(size_t challenge) {
    wait();
    clearRuns();  // they belong to the building shown until then
    opening_ = challenges_.at(challenge).id;
}

void AgentsSession::openChallenge(size_t challenge) {
    wait();
    opening_ = challenges_.at(challenge).id;
    try {
        startWorld(challenge);
    } catch (...) {
        if (!worldJob_) opening_.clear();
        throw;
    }
}

void AgentsSession::selectChallenge(const std::string& id) {
    openChallenge(findChallenge(id));
}

void AgentsSession::cancelOpening() {
    if (!worldJob_) opening_.clear();
}

std::string AgentsSession::busyWith() const {
    if (!opening_.empty()) return "opening challenge " + opening_;
    return busy() ? "agents deciding" : "";
}

std::pair<std::vector<std::string>, std::string> AgentsSession::worldKey(const AgentsInputs& in,
                                                                         const Challenge& c) const {
    if (in.scan != c.scan)
        throw UsageError(
            fmt::format("challenge {} is in scan {}, not in the loaded {}", c.id, c.scan, in.scan));
    if (in.encoder.empty())
        throw UsageError(fmt::format("scan {} has no feature cloud to show", c.scan));
    std::vector<std::string> encoders{kDinoRole, in.encoder};
    if (!replay_)
        for (const std::string& a : agentNames_)
            for (const std::string& e : agentEncoders(a)) encoders.push_back(e);
    std::sort(encoders.begin(), encoders.end());
    encoders.erase(std::unique(encoders.begin(), encoders.end()), encoders.end());
    return {encoders,
            in.data.string() + "|" + c.scan + "|" + fmt::format("{}", fmt::join(encoders, ","))};
}

void AgentsSession::startWorld(size_t challenge) {
    const AgentsInputs in = inputs();
    const Challenge& c = challenges_[challenge];
    auto [encoders, key] = worldKey(in, c);
    if (world_ && worldKey_ == key) return finishOpening(challenge);
    // The world's clouds and index load off the calling thread; poll() or wait() take it in.
    WorldJob job;
    job.challenge = challenge;
    job.key = key;
    job.result =
        std::async(std::launch::async, [data = in.data, scan = c.scan, encoders = encoders] {
            SearchWorldOptions wo;
            wo.encoders = encoders;
            wo.goals = false;
            return std::make_unique<SearchWorld>(data, scan, wo);
        });
    worldJob_ = std::move(job);
}

void AgentsSession::finishWorld(bool wait) {
    if (!worldJob_) return;
    if (!wait && !ready(worldJob_->result)) return;
    WorldJob job = std::move(*worldJob_);
    worldJob_.reset();
    clearRuns();  // the live runs hold the world they were made on: they go before it does
    try {
        world_ = job.result.get();
    } catch (...) {
        opening_.clear();
        world_.reset();
        worldKey_.clear();
        throw;
    }
    worldKey_ = job.key;
    finishOpening(job.challenge);
}

void AgentsSession::finishOpening(size_t challenge) {
    opening_.clear();
    challenge_ = challenge;
    reopen();
}

void AgentsSession::reopen() {
    const AgentsInputs in = inputs();
    const Challenge& c = challenges_[challenge_];
    auto [encoders, key] = worldKey(in, c);
    if (!world_ || worldKey_ != key) {
        clearRuns();
        world_.reset();
        worldKey_.clear();
        SearchWorldOptions wo;
        wo.encoders = encoders;
        wo.goals = false;
        world_ = std::make_unique<SearchWorld>(in.data, c.scan, wo);
        worldKey_ = key;
    }
    encoder_ = in.encoder;
    const auto sim = world_->similarities(encoder_, c.target);
    similarity_.assign(sim.begin(), sim.end());
    makeRuns();
}

void AgentsSession::clearRuns() {
    runs_.clear();
    ++runsVersion_;
}

void AgentsSession::makeRuns() {
    wait();
    const Challenge& c = challenges_[challenge_];
    clearRuns();
    timeline_ = 0;
    if (replay_) {
        for (const Episode& e : runEpisodes_) {
            if (e.challenge != c.id) continue;
            if (!agentNames_.empty() &&
                std::find(agentNames_.begin(), agentNames_.end(), e.agent) == agentNames_.end())
                continue;
            if (runs_.size() == kMaxAgents) {
                say(fmt::format(
                    "challenge {}: showing {} of the run's agents ({}); pick others with "
                    "`agents` or the Agents panel",
                    c.id, kMaxAgents, fmt::join(runAgents(), ", ")));
                break;
            }
            AgentRun r;
            r.name = e.agent;
            for (const AgentRun& o : runs_)
                if (o.name == e.agent) r.name = fmt::format("{} tau={:g}", e.agent, e.tau);
            r.replay = e;
            runs_.push_back(std::move(r));
        }
        if (runs_.empty())
            throw UsageError(
                fmt::format("the run has no episode of challenge {} for the agents asked", c.id));
    } else {
        AgentParams params;
        params.model = inputs().model.string();
        for (const std::string& name : agentNames_) {
            AgentRun r;
            r.name = name;
            r.live =
                std::make_unique<SearchEpisode>(*world_, c, EpisodeSpec{name, tau_, seed_}, params);
            runs_.push_back(std::move(r));
        }
        takeIn();
    }
    say(fmt::format("agents: challenge {} ({} in {}, from {}){}, {}", c.id, c.target, c.scan,
                    c.start, replay_ ? "" : fmt::format(", seed {}", seed_), summary()));
}

std::vector<std::string> AgentsSession::runAgents() const {
    std::vector<std::string> out;
    const Challenge* c = challenge();
    if (!c) return out;
    for (const Episode& e : runEpisodes_)
        if (e.challenge == c->id && std::find(out.begin(), out.end(), e.agent) == out.end())
            out.push_back(e.agent);
    return out;
}

void AgentsSession::setSeed(uint64_t seed) {
    requireOpened();
    if (replay_) throw UsageError("a replay shows the run's seed: go live first (`live`)");
    seed_ = seed;
    makeRuns();
}

void AgentsSession::live() {
    requireOpened();
    wait();
    if (!replay_) return;
    std::vector<std::string> names;
    std::optional<uint64_t> seed;
    double tau = tau_;
    for (const AgentRun& r : runs_) {
        if (std::find(names.begin(), names.end(), r.replay.agent) == names.end())
            names.push_back(r.replay.agent);
        if (!seed && r.replay.runSeed) seed = r.replay.runSeed;
        if (r.replay.agent == "proreff") tau = r.replay.tau;
    }
    if (names.size() < 2)
        throw UsageError("live needs 2 to 4 different agents shown (pick them with `agents`)");
    const auto saved = std::tuple(agentNames_, seed_, tau_);
    replay_ = false;
    agentNames_ = names;
    seed_ = seed.value_or(0);
    tau_ = tau;
    try {
        reopen();
    } catch (...) {
        replay_ = true;
        std::tie(agentNames_, seed_, tau_) = saved;
        reopen();
        throw;
    }
    if (!seed) say("live: the run's episodes carry no run seed; seed 0");
}

void AgentsSession::setAgents(const std::vector<std::string>& names) {
    requireOpened();
    wait();
    if (names.empty() || names.size() > kMaxAgents)
        throw UsageError(fmt::format("agents takes 1 to {} names", kMaxAgents));
    if (!replay_ && names.size() < 2)
        throw UsageError(fmt::format("agents takes 2 to {} names", kMaxAgents));
    if (!replay_) {
        const std::vector<std::string> known = knownAgentNames();
        for (const std::string& n : names)
            if (std::find(known.begin(), known.end(), n) == known.end())
                createAgent(n, AgentParams{});  // throws, listing the known names
    }
    const std::vector<std::string> old = agentNames_;
    agentNames_ = names;
    std::string key;
    try {
        key = worldKey(inputs(), challenges_[challenge_]).second;
    } catch (...) {
        agentNames_ = old;
        throw;
    }
    if (!replay_ && key != worldKey_) {
        // Agents of another encoder: their world builds off the calling thread (the shown runs
        // stay meanwhile), then poll() makes the runs.
        opening_ = challenges_[challenge_].id;
        startWorld(challenge_);
        return;
    }
    try {
        reopen();
    } catch (...) {
        agentNames_ = old;
        reopen();
        throw;
    }
}

int AgentsSession::maxStep() const {
    int n = 0;
    for (const AgentRun& r : runs_) n = std::max(n, int(r.episode().decisions.size()));
    return n;
}

void AgentsSession::launch(std::function<void()> work, bool wait) {
    if (busy()) {
        if (!wait) {
            say("agents: still deciding (the last step has not finished)");
            return;
        }
        this->wait();
    }
    // The worker touches only the live episodes; readers read the runs' copies.
    work_ = std::async(std::launch::async, std::move(work));
    if (wait)
        this->wait();
    else
        say("agents: deciding ...");
}

void AgentsSession::poll() {
    finishWorld(false);
    if (!busy() || !ready(work_)) return;
    auto finished = std::move(work_);
    takeIn();
    timeline_ = maxStep();
    finished.get();  // rethrows the worker's error, after taking in what it did
    say(summary());
}

void AgentsSession::wait() {
    finishWorld(true);
    if (!busy()) return;
    work_.wait();
    poll();
}

void AgentsSession::takeIn() {
    for (AgentRun& r : runs_)
        if (r.live) {
            r.shown = r.live->episode();
            r.shownDone = r.live->done();
        }
}

void AgentsSession::step(int n, bool wait) {
    requireOpened();
    if (replay_) return setTimeline(timeline_ + n);
    launch(
        [this, n] {
            for (int k = 0; k < n; ++k)
                for (AgentRun& r : runs_)
                    if (!r.live->done()) r.live->step();
        },
        wait);
}

void AgentsSession::runAll(bool wait) {
    requireOpened();
    if (replay_) return setTimeline(maxStep());
    launch(
        [this] {
            for (AgentRun& r : runs_) r.live->run();
        },
        wait);
}

void AgentsSession::setTimeline(int step) {
    requireOpened();
    timeline_ = std::clamp(step, 0, maxStep());
    say(summary());
}

void AgentsSession::reset() {
    requireOpened();
    if (replay_) return setTimeline(0);
    makeRuns();
}

std::string AgentsSession::sourceOf(size_t run) const {
    return replay_ ? runFolder_.string() : runs_.at(run).name;
}

std::string AgentsSession::summary() const {
    std::string out = fmt::format("step {} of {}:", timeline_, maxStep());
    for (const AgentRun& r : runs_) {
        const Episode& e = r.episode();
        const std::vector<std::string> visited = visitedPrefix(e, timeline_);
        size_t points = 0;
        if (world_)
            for (const std::string& id : visited)
                if (const int node = world_->graph().nodeOf(id); node >= 0)
                    points += world_->observation(encoder_, node).size();
        out += fmt::format(" {} path {} visited {} points {}", r.name,
                           pathPrefix(e, timeline_).size(), visited.size(), points);
        if (r.done() && timeline_ >= int(e.decisions.size()))
            out += fmt::format(" ({}{})", e.success ? "success, " : "", e.stopReason);
        out += ";";
    }
    if (out.back() == ';') out.pop_back();
    return out;
}

}  // namespace proreff::app
