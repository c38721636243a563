#pragma once
// A benchmark run: validates a challenge set against the data and the agents before any episode,
// then runs its jobs (benchmark_plan.h) on worker threads, appending every finished episode to an
// episode log. Episodes are deterministic per job, so the tables do not depend on the threads.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/search/agent_params.h"
#include "core/search/benchmark_plan.h"
#include "core/search/challenge.h"
#include "core/search/episode_io.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"

namespace proreff {

struct BenchmarkConfig {
    std::filesystem::path data;
    ChallengeSet challenges;
    std::vector<std::string> agents;
    std::vector<double> taus{0.3};   ///< ProReFF's exploit thresholds (AgentParams::tau each)
    std::vector<uint64_t> seeds{0};  ///< run seeds, each job once per seed (episode.seed unused;
                                     ///< sorted and de-duplicated)
    AgentParams params;
    EpisodeOptions episode;
    int shardIndex = 0, shardCount = 1;
    int threads = 2;  ///< episodes in parallel. Default 2.
};

class Benchmark {
  public:
    /// Opens the worlds of the challenges' scans and checks everything: agent names (UsageError
    /// listing the known ones), each challenge's scan, start, goals and target (UsageError naming
    /// the challenge), the clouds and text queries of the encoders the agents need, and creates
    /// every agent once (a proreff model that is missing or of the wrong width: DataError).
    explicit Benchmark(BenchmarkConfig config);
    ~Benchmark();

    const BenchmarkConfig& config() const { return config_; }
    /// This shard's jobs.
    const std::vector<BenchmarkJob>& jobs() const { return jobs_; }
    /// Keys (jobKey) of this shard's jobs.
    const std::set<std::string>& keys() const { return keys_; }
    const SearchWorld& world(const std::string& scan) const { return *worlds_.at(scan); }

    /// Runs every job whose key is not in `done`, appending each episode to `log` as it finishes;
    /// `onEpisode` is called after each (one at a time). The first error stops the run and is
    /// rethrown once the workers stopped.
    void run(const std::set<std::string>& done, EpisodeLog& log,
             const std::function<void(const Episode&)>& onEpisode = {}) const;

    /// The episodes among `episodes` that belong to this shard's jobs (first one per key).
    std::vector<Episode> select(const std::vector<Episode>& episodes) const;

    /// The job key of a finished episode; its run seed, when the file lacks one, is the seed
    /// of config().seeds whose episodeSeed matches the episode's (else the episode is foreign:
    /// "").
    std::string jobKeyOf(const Episode& e) const;

  private:
    BenchmarkConfig config_;
    std::vector<BenchmarkJob> jobs_;
    std::set<std::string> keys_;
    std::map<std::string, std::unique_ptr<SearchWorld>> worlds_;
};

}  // namespace proreff
