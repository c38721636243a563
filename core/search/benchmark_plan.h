#pragma once
// The episodes a benchmark run consists of: every (agent, challenge, tau, seed) job, ProReFF once
// per tau and every other agent once (tau does not change them; they run at the primary tau),
// once per run seed, cut into disjoint shards by challenge, and matched against finished episodes
// for resuming.
#include <string>
#include <utility>
#include <vector>

#include "core/search/challenge.h"
#include "core/search/episode.h"

namespace proreff {

struct BenchmarkJob {
    size_t challenge = 0;  ///< index into the challenge set
    std::string agent;
    double tau = 0.3;
    uint64_t seed = 0;  ///< the run seed (EpisodeOptions::seed, AgentParams::seed)
};

/// Whether an agent's behaviour depends on tau (only "proreff").
bool agentUsesTau(const std::string& agent);

/// 0.3 when among `taus`, else the first. Precondition: taus not empty.
double primaryTau(const std::vector<double>& taus);

/// "I/N" with 0 <= I < N. Throws UsageError otherwise.
std::pair<int, int> parseShard(const std::string& text);

/// Jobs in challenge order, then agent, tau and seed order; only challenges c with
/// c % shardCount == shardIndex.
std::vector<BenchmarkJob> planJobs(const ChallengeSet& set, const std::vector<std::string>& agents,
                                   const std::vector<double>& taus,
                                   const std::vector<uint64_t>& seeds, int shardIndex = 0,
                                   int shardCount = 1);

/// The identity of a job or episode: agent, challenge id, (for tau agents) tau, and run seed.
std::string jobKey(const std::string& agent, const std::string& challenge, double tau,
                   uint64_t seed);

/// An episode's job identity without knowing the run's seeds: its own seed (a hash of the run
/// seed, challenge and agent) stands for the run seed. Equal for two runs of one job.
std::string episodeIdentity(const Episode& e);

}  // namespace proreff
