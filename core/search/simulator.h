#pragma once
// Episodes on a building's navigation graph. By default a step is one decision of the agent: it
// names a viewpoint, the simulator moves it along the graph's shortest path, and every viewpoint
// passed is visited (observed by a 360-degree spin if new). After every observation, success is
// tested: a goal viewpoint reached, or the best patch similarity of that observation to the
// target's query exceeding tau_stop in the stop encoder's space (the same test for every agent).
// An episode ends on success, when the agent stops, or after maxSteps steps. The start's spin is
// observed and tested before the first step (it costs none) under every protocol choice.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/features/encoder_role.h"
#include "core/search/agent.h"
#include "core/search/episode.h"
#include "core/search/episode_protocol.h"

namespace proreff {

class SpinScorer;

/// The protocol's three choices (search --step, --observe, --stop-test, recorded in run.json).
/// The defaults, decision / path / patch, are the benchmark as every earlier table was run (the
/// protocol's "a step is a move between viewpoints"); the others are stated alternatives:
///  - step: Decision: one decision is one step however far it moves (a stop or a wasted step,
///    naming the current, an unknown or an unreachable viewpoint, too). Edge: every graph edge
///    moved is one step, a decision that moves none (a stop, a wasted step) one; a move is cut
///    where the budget of maxSteps runs out: the episode ends there ("max_steps", unless that
///    arrival succeeded), its path and path length stop there.
///  - observe: Path: every viewpoint passed is visited (observed if new) and tested.
///    Destination: only the decision's destination is (not the viewpoint where a cut move ends);
///    the viewpoints on the way are in the path and its length, neither observed nor a success.
///  - stopTest: Patch: the best patch (point) similarity of the spin to the query. Image: the
///    best over the spin's rig images of the cosine of the image's global embedding (the
///    normalised mean of its patch embeddings) to the query. SPL (region) uses the same test.
struct EpisodeOptions {
    int maxSteps = 100;                       ///< T. Default 100.
    StepCount step = StepCount::Decision;     ///< what T counts. Default decision.
    ObserveRule observe = ObserveRule::Path;  ///< what a move observes. Default path.
    StopTest stopTest = StopTest::Patch;      ///< the similarity stop test. Default patch.
    double tauStop = 0.55;                    ///< Default 0.55.
    std::string stopEncoder = kDinoRole;      ///< role of the similarity stop test's space
    uint64_t seed = 0;                        ///< the run's --seed (mixed with the challenge id)
    bool recordCells = true;                  ///< keep every cell score in the log
};

/// Steps one episode; the studio drives it one decision at a time.
class EpisodeRunner {
  public:
    /// Resets the agent and performs the start viewpoint's spin (which may already succeed).
    /// Throws UsageError naming the challenge when its scan is not the world's, or its start or
    /// goals are not viewpoints of the graph.
    EpisodeRunner(const SearchWorld& world, const Challenge& challenge, Agent& agent,
                  const EpisodeOptions& options = {});
    ~EpisodeRunner();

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
    /// Moves along the shortest path to `target` as options_ say (step count, observations,
    /// the budget cut), recording the viewpoints moved to in `record`.
    void move(int target, StepRecord& record);
    void updateSpl();

    const SearchWorld& world_;
    Challenge challenge_;  ///< the agent's EpisodeContext points here
    Agent& agent_;
    EpisodeOptions options_;
    Episode episode_;
    int current_ = -1;
    bool done_ = false;
    std::vector<char> visited_, goal_;
    std::unique_ptr<SpinScorer> stopScore_;
};

/// The per-episode seed: a hash of the run's seed, the challenge id and the agent name.
uint64_t episodeSeed(uint64_t runSeed, const std::string& challengeId, const std::string& agent);

/// Runs one episode to the end.
Episode runEpisode(const SearchWorld& world, const Challenge& challenge, Agent& agent,
                   const EpisodeOptions& options = {});

}  // namespace proreff
