#pragma once
// The human mode's state, shared by its logic (human_mode.cpp) and its screens
// (human_screens.cpp). Only the UI thread touches it, except the study and the practice trial,
// which a background job owns while it runs (`job` valid).
#include <Eigen/Core>
#include <array>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/studio_options.h"
#include "core/search/challenge.h"
#include "core/search/episode.h"
#include "core/search/human_agent.h"
#include "core/search/human_study.h"
#include "core/search/move_gate.h"
#include "core/search/search_world.h"
#include "core/world/panorama.h"
#include "renderer/image_texture.h"

namespace proreff::app {

class Studio;

enum class HumanPhase { Id, Instructions, Practice, Study, Summary };

/// What the screen shows of where the participant stands, copied from the study (or the
/// practice) when no job runs.
struct HumanView {
    std::string scan, viewpoint, target, previous;
    int index = 0, total = 0, steps = 0;
    bool practice = false;
    struct Neighbour {
        std::string id;
        Eigen::Vector3d offset;  ///< from the current viewpoint to its marker on the floor
        double metres = 0;       ///< graph edge length
    };
    std::vector<Neighbour> neighbours;
};

struct HumanState {
    StudioOptions options;
    ChallengeSet challenges;
    ChallengeSet practiceChallenges;  ///< --practice's file; empty: the study's file
    HumanPhase phase = HumanPhase::Id;
    std::string participant;
    size_t assigned = 0;  ///< the participant's challenges (one per building, at most --count)
    std::array<char, 65> idBuffer{};
    bool practised = false;

    std::unique_ptr<HumanStudy> study;
    Challenge practiceChallenge;
    std::unique_ptr<SearchWorld> practiceWorld;
    std::unique_ptr<HumanTrial> practiceTrial;

    // The background job: an action and the panorama of where it leaves the participant.
    std::future<void> job;
    std::string jobLabel;                  ///< "moving", "loading the building", ...
    std::optional<Panorama> nextPanorama;  ///< stitched by the job, uploaded by the UI thread
    std::string nextKey;                   ///< its "<scan>/<viewpoint>"

    HumanView view;
    ImageTexture texture;
    Panorama panorama;  ///< the shown one's layout (its pixels live in `texture`)
    std::string shownKey;
    double yaw = 0, pitch = 0, zoom = 1;  ///< view centre (degrees) and zoom (>= 1)
    std::optional<Eigen::Vector2d> aim;   ///< the clicked panorama pixel, for "I found it"
    bool dragging = false;
    MoveGate gate;
    bool confirmGiveUp = false;
    std::string lastResult;
    std::vector<Episode> summary;  ///< the session's episodes, when finished
    size_t endedShown = 0;         ///< study->ended() already announced

    bool busy() const { return job.valid(); }
};

/// How the last challenge ended ("Last challenge: <id>: declared found; reached the object (5
/// steps)"), as the challenge screen shows it until the shown one ends; empty in the practice, in
/// the first challenge and before any challenge ended.
std::string lastChallengeLine(const HumanState& s);

/// The instruction screen's text.
const char* humanInstructions();

/// The screens (human_screens.cpp); each draws inside the mode's full-window ImGui window.
void drawIdScreen(Studio& studio, HumanState& s);
void drawInstructionScreen(Studio& studio, HumanState& s);
void drawChallengeScreen(Studio& studio, HumanState& s);
void drawSummaryScreen(Studio& studio, HumanState& s);

}  // namespace proreff::app
