#pragma once
// Episodes on a building's navigation graph. A step is one decision of the agent: it names a
// viewpoint, the simulator moves it along the graph's shortest path, and every viewpoint passed
// is visited (observed by a 360-degree spin if new). After every observation, success is tested:
// a goal viewpoint reached, or the best patch similarity of that observation to the target's
// query exceeding tau_stop in the stop encoder's space (the same test for every agent).
// An episode ends on success, when the agent stops, or after maxSteps decisions.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/search/agent.h"
#include "core/search/episode.h"

namespace proreff {

struct EpisodeOptions {
    int maxSteps = 100;                      ///< T. Default 100.
    double tauStop = 0.55;                   ///< Default 0.55.
    std::string stopEncoder = "synth-dino";  ///< space of the similarity stop test
    uint64_t seed = 0;                       ///< the run's --seed (mixed with the challenge id)
    bool recordCells = true;                 ///< keep every cell score in the log
};

/// Steps one episode; the studio drives it one decision at a time.
class EpisodeRunner {
  public:
    /// Resets the agent and performs the start viewpoint's spin (which may already succeed).
    /// Throws UsageError naming the challenge when its scan is not the world's, or its start or
    /// goals are not viewpoints of the graph.
    EpisodeRunner(const SearchWorld& world, const Challenge& challenge, Agent& agent,
                  const EpisodeOptions& options = {});

    bool done() const;
    /// One decision and the move it asks for. No-op when done().
    void step();
    /// Runs to the end.
    void run();
    int current() const;
    /// The record so far (complete once done()).
    const Episode& episode() const;

    EpisodeRunner(const EpisodeRunner&) = delete;
    EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  private:
    /// Visits `node` (observing it when new) and tests success; true when the episode ended.
    bool arrive(int node);
    void updateSpl();

    const SearchWorld& world_;
    Challenge challenge_;  ///< the agent's EpisodeContext points here
    Agent& agent_;
    EpisodeOptions options_;
    Episode episode_;
    int current_ = -1;
    bool done_ = false;
    std::vector<char> visited_, goal_;
    std::span<const float> stopSimilarity_;
};

/// The per-episode seed: a hash of the run's seed, the challenge id and the agent name.
uint64_t episodeSeed(uint64_t runSeed, const std::string& challengeId, const std::string& agent);

/// Runs one episode to the end.
Episode runEpisode(const SearchWorld& world, const Challenge& challenge, Agent& agent,
                   const EpisodeOptions& options = {});

}  // namespace proreff
