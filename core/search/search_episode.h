#pragma once
// One episode as `proreff search` makes it: the agent of a name with ProReFF's tau and the run
// seed over the run's agent parameters, and its runner with the run seed over the run's episode
// options. The benchmark (benchmark_run.cpp) and the studio's live agents
// (app/studio/agents_session.cpp) both make their episodes here, so the same run seed gives the
// same decisions in both.
#include <cstdint>
#include <memory>
#include <string>

#include "core/search/agent.h"
#include "core/search/agent_params.h"
#include "core/search/challenge.h"
#include "core/search/episode.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"

namespace proreff {

/// What tells one run's episodes of a challenge apart: the agent, ProReFF's exploit threshold
/// and the run seed (`search --seeds`).
struct EpisodeSpec {
    std::string agent;
    double tau = 0.3;
    uint64_t seed = 0;
};

/// The agent `search` runs for `spec`: `params` with spec's tau and seed. Throws as createAgent
/// (UsageError for an unknown name, DataError for a missing or foreign ProReFF model).
std::unique_ptr<Agent> makeEpisodeAgent(const EpisodeSpec& spec, const AgentParams& params);

/// `options` with spec's run seed.
EpisodeOptions episodeOptionsFor(const EpisodeSpec& spec, const EpisodeOptions& options);

/// A search episode stepped by its owner: the agent (owned, or lent by the caller) and its runner.
class SearchEpisode {
  public:
    /// Makes spec's agent (makeEpisodeAgent) and starts its episode on `world` (which must
    /// outlive it). Throws as makeEpisodeAgent and EpisodeRunner.
    SearchEpisode(const SearchWorld& world, const Challenge& challenge, const EpisodeSpec& spec,
                  const AgentParams& params, const EpisodeOptions& options = {});
    /// With `agent`, made by makeEpisodeAgent for spec and kept by the caller (the benchmark
    /// reuses one agent for its episodes; the runner resets it).
    SearchEpisode(const SearchWorld& world, const Challenge& challenge, const EpisodeSpec& spec,
                  Agent& agent, const EpisodeOptions& options = {});
    ~SearchEpisode();
    SearchEpisode(const SearchEpisode&) = delete;
    SearchEpisode& operator=(const SearchEpisode&) = delete;

    bool done() const { return runner_->done(); }
    /// One decision and its move; no-op when done().
    void step() { runner_->step(); }
    /// Runs to the end.
    void run() { runner_->run(); }
    /// The record so far (complete once done()), with spec's tau.
    Episode episode() const;
    const EpisodeSpec& spec() const { return spec_; }

  private:
    EpisodeSpec spec_;
    std::unique_ptr<Agent> agent_;  ///< when owned
    std::unique_ptr<EpisodeRunner> runner_;
};

/// Runs spec's episode to the end with `agent` (see the second SearchEpisode constructor).
Episode runSearchEpisode(const SearchWorld& world, const Challenge& challenge,
                         const EpisodeSpec& spec, Agent& agent, const EpisodeOptions& options = {});

}  // namespace proreff
