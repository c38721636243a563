#include "core/search/benchmark_run.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>

#include "core/errors.h"
#include "core/search/agent_factory.h"
#include "core/search/challenge_check.h"
#include "core/search/search_episode.h"
#include "core/world/data_folder.h"

namespace proreff {

Benchmark::Benchmark(BenchmarkConfig config) : config_(std::move(config)) {
    std::vector<std::string> unique;  // an agent named twice runs once
    for (const std::string& a : config_.agents)
        if (std::find(unique.begin(), unique.end(), a) == unique.end()) unique.push_back(a);
    config_.agents = unique;
    std::sort(config_.taus.begin(), config_.taus.end());
    config_.taus.erase(std::unique(config_.taus.begin(), config_.taus.end()), config_.taus.end());
    std::sort(config_.seeds.begin(), config_.seeds.end());
    config_.seeds.erase(std::unique(config_.seeds.begin(), config_.seeds.end()),
                        config_.seeds.end());
    const BenchmarkConfig& c = config_;
    if (c.agents.empty()) throw UsageError("no agents given (--agents)");
    if (c.taus.empty()) throw UsageError("no tau given (--tau)");
    if (c.seeds.empty()) throw UsageError("no seed given (--seeds)");
    const std::vector<std::string> known = knownAgentNames();
    std::set<std::string> encoders{c.episode.stopEncoder};
    for (const std::string& a : c.agents) {
        if (std::find(known.begin(), known.end(), a) == known.end()) createAgent(a, c.params);
        for (const std::string& e : agentEncoders(a)) encoders.insert(e);
    }
    if (c.shardCount < 1 || c.shardIndex < 0 || c.shardIndex >= c.shardCount)
        throw UsageError("--shard I/N needs 0 <= I < N");

    const DataFolder folder = openDataFolder(c.data);
    SearchWorldOptions options;
    options.encoders.assign(encoders.begin(), encoders.end());
    options.goals = false;
    for (const Challenge& ch : c.challenges.challenges) {
        requireChallengeScan(folder, c.data, ch);
        auto& world = worlds_[ch.scan];
        if (!world) world = std::make_unique<SearchWorld>(c.data, ch.scan, options);
        checkChallenge(*world, ch);
        for (const std::string& e : encoders) world->textQuery(e, ch.target);
    }
    for (const std::string& a : c.agents) {
        AgentParams p = c.params;
        for (double tau : agentUsesTau(a) ? c.taus : std::vector<double>{primaryTau(c.taus)}) {
            p.tau = tau;
            createAgent(a, p);
        }
    }
    jobs_ = planJobs(c.challenges, c.agents, c.taus, c.seeds, c.shardIndex, c.shardCount);
    for (const BenchmarkJob& j : jobs_)
        keys_.insert(jobKey(j.agent, c.challenges.challenges[j.challenge].id, j.tau, j.seed));
}

Benchmark::~Benchmark() = default;

void Benchmark::run(const std::set<std::string>& done, EpisodeLog& log,
                    const std::function<void(const Episode&)>& onEpisode) const {
    std::vector<const BenchmarkJob*> todo;
    for (const BenchmarkJob& j : jobs_)
        if (!done.count(
                jobKey(j.agent, config_.challenges.challenges[j.challenge].id, j.tau, j.seed)))
            todo.push_back(&j);
    // Jobs come in challenge order, so a building's jobs finish together: then its clouds'
    // pages are dropped, and a long run holds only the buildings in progress in memory.
    std::map<std::string, size_t> remaining;
    for (const BenchmarkJob* j : todo)
        ++remaining[config_.challenges.challenges[j->challenge].scan];
    std::atomic<size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex mutex;
    auto worker = [&] {
        std::map<std::tuple<std::string, double, uint64_t>, std::unique_ptr<Agent>> agents;
        while (!failed) {
            const size_t k = next++;
            if (k >= todo.size()) return;
            const BenchmarkJob& job = *todo[k];
            try {
                const EpisodeSpec spec{job.agent, job.tau, job.seed};
                auto& agent = agents[{job.agent, job.tau, job.seed}];
                if (!agent) agent = makeEpisodeAgent(spec, config_.params);
                const Challenge& challenge = config_.challenges.challenges[job.challenge];
                const Episode e = runSearchEpisode(*worlds_.at(challenge.scan), challenge, spec,
                                                   *agent, config_.episode);
                log.append(e);
                std::lock_guard lock(mutex);
                if (onEpisode) onEpisode(e);
                if (--remaining[challenge.scan] == 0)
                    worlds_.at(challenge.scan)->dropResidentPages();
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    const int threads = std::max(1, std::min<int>(config_.threads, int(todo.size())));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

std::vector<Episode> Benchmark::select(const std::vector<Episode>& episodes) const {
    std::vector<Episode> out;
    std::set<std::string> seen;
    for (const Episode& e : episodes) {
        const std::string key = jobKeyOf(e);
        if (keys_.count(key) && seen.insert(key).second) out.push_back(e);
    }
    return out;
}

std::string Benchmark::jobKeyOf(const Episode& e) const {
    std::optional<uint64_t> seed = e.runSeed;
    for (size_t k = 0; !seed && k < config_.seeds.size(); ++k)
        if (episodeSeed(config_.seeds[k], e.challenge, e.agent) == e.seed) seed = config_.seeds[k];
    return seed ? jobKey(e.agent, e.challenge, e.tau, *seed) : std::string();
}

}  // namespace proreff
