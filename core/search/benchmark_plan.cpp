#include "core/search/benchmark_plan.h"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "core/errors.h"

namespace proreff {

bool agentUsesTau(const std::string& agent) {
    return agent.rfind("proreff", 0) == 0;  // the method and its controls
}

double primaryTau(const std::vector<double>& taus) {
    for (double t : taus)
        if (std::abs(t - 0.3) < 1e-9) return t;
    return taus.at(0);
}

std::pair<int, int> parseShard(const std::string& text) {
    const size_t slash = text.find('/');
    int i = -1, n = -1;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        size_t used = 0;
        i = std::stoi(text.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("junk");
        const std::string rest = text.substr(slash + 1);
        n = std::stoi(rest, &used);
        if (used != rest.size()) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
        throw UsageError("--shard must be I/N (e.g. 0/4), got '" + text + "'");
    }
    if (n < 1 || i < 0 || i >= n)
        throw UsageError("--shard I/N needs 0 <= I < N, got '" + text + "'");
    return {i, n};
}

std::vector<BenchmarkJob> planJobs(const ChallengeSet& set, const std::vector<std::string>& agents,
                                   const std::vector<double>& taus,
                                   const std::vector<uint64_t>& seeds, int shardIndex,
                                   int shardCount) {
    std::vector<BenchmarkJob> jobs;
    const double primary = primaryTau(taus);
    for (size_t c = 0; c < set.challenges.size(); ++c) {
        if (int(c % size_t(shardCount)) != shardIndex) continue;
        for (const std::string& agent : agents) {
            for (double tau : agentUsesTau(agent) ? taus : std::vector<double>{primary})
                for (uint64_t seed : seeds) jobs.push_back({c, agent, tau, seed});
        }
    }
    return jobs;
}

std::string episodeIdentity(const Episode& e) {
    return jobKey(e.agent, e.challenge, e.tau, e.seed);
}

std::string jobKey(const std::string& agent, const std::string& challenge, double tau,
                   uint64_t seed) {
    if (!agentUsesTau(agent)) return fmt::format("{}\t{}\tseed {}", agent, challenge, seed);
    return fmt::format("{}\t{}\t{:.6f}\tseed {}", agent, challenge, tau, seed);
}

}  // namespace proreff
