#include "core/search/search_episode.h"

#include "core/search/agent_factory.h"

namespace proreff {

std::unique_ptr<Agent> makeEpisodeAgent(const EpisodeSpec& spec, const AgentParams& params) {
    AgentParams p = params;
    p.tau = spec.tau;
    p.seed = spec.seed;
    return createAgent(spec.agent, p);
}

EpisodeOptions episodeOptionsFor(const EpisodeSpec& spec, const EpisodeOptions& options) {
    EpisodeOptions o = options;
    o.seed = spec.seed;
    return o;
}

SearchEpisode::SearchEpisode(const SearchWorld& world, const Challenge& challenge,
                             const EpisodeSpec& spec, const AgentParams& params,
                             const EpisodeOptions& options)
    : spec_(spec), agent_(makeEpisodeAgent(spec, params)) {
    runner_ = std::make_unique<EpisodeRunner>(world, challenge, *agent_,
                                              episodeOptionsFor(spec, options));
}

SearchEpisode::SearchEpisode(const SearchWorld& world, const Challenge& challenge,
                             const EpisodeSpec& spec, Agent& agent, const EpisodeOptions& options)
    : spec_(spec),
      runner_(std::make_unique<EpisodeRunner>(world, challenge, agent,
                                              episodeOptionsFor(spec, options))) {}

SearchEpisode::~SearchEpisode() = default;

Episode SearchEpisode::episode() const {
    Episode e = runner_->episode();
    e.tau = spec_.tau;
    return e;
}

Episode runSearchEpisode(const SearchWorld& world, const Challenge& challenge,
                         const EpisodeSpec& spec, Agent& agent, const EpisodeOptions& options) {
    SearchEpisode episode(world, challenge, spec, agent, options);
    episode.run();
    return episode.episode();
}

}  // namespace proreff
