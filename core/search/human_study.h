#pragma once
// One participant's human-baseline study, GL-free: the locked session file, the assigned
// challenges and the HumanTrial of the current one. Every action is appended (fsynced) to the
// session before the state moves on; opening an existing session resumes where it stopped.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/search/challenge.h"
#include "core/search/human_agent.h"
#include "core/search/human_session.h"
#include "core/search/search_world.h"

namespace proreff {

struct HumanStudyOptions {
    std::filesystem::path data;      ///< data folder of the challenges
    std::filesystem::path sessions;  ///< folder of the session files ("<participant>.jsonl")
    std::string participant;         ///< letters, digits, '-', '_' (it names the file)
    int count = 20;                  ///< challenges assigned. Default 20.
    uint64_t seed = 0;               ///< assignment and episode seed of a new session
    EpisodeOptions episode;
};

/// A participant ID names a session file: 1 to 64 letters, digits, '-' or '_'.
bool validParticipantId(const std::string& id);

class HumanStudy {
  public:
    /// Opens or creates the participant's session (DataError when another studio holds it or it
    /// is corrupt before its last line; UsageError for a bad participant ID, or a session whose
    /// participant or challenges are not these), then begins the next challenge.
    HumanStudy(const ChallengeSet& challenges, const HumanStudyOptions& options);

    bool finished() const { return session_->progress().finished(); }
    /// The current challenge; nullptr when finished().
    const Challenge* challenge() const { return finished() ? nullptr : current_; }
    /// 0-based position of the current challenge among the assigned ones.
    int index() const { return session_->progress().completed; }
    int total() const { return int(session_->progress().challenges.size()); }
    /// Current viewpoint id, its graph neighbours (ids, graph order), the moves so far.
    std::string viewpoint() const;
    std::vector<std::string> neighbours() const;
    int steps() const;
    /// The viewpoint "back" returns to; "" at the challenge's start or when finished().
    std::string previous() const;
    /// The scored episode of the current challenge has ended (a goal reached): the participant
    /// goes on until "I found it" or give up. False when finished().
    bool scored() const { return trial_ && trial_->scored(); }
    /// The current challenge's last look (yaw, pitch in degrees), restored on resume; nullopt
    /// when it has none.
    std::optional<std::pair<double, double>> lastLook() const;
    const SearchWorld& world() const { return *world_; }
    /// The episodes ended in this process, in order (the export gives them all).
    const std::vector<Episode>& ended() const { return ended_; }
    const HumanSession& session() const { return *session_; }
    /// True when this opened a session begun earlier and not finished: a "resume" action was
    /// written, so the time no studio ran is not the challenge's.
    bool resumed() const { return resumed_; }
    /// When resumed: seconds between the last action before and the "resume" mark.
    double closedSeconds() const { return closedSeconds_; }

    /// Moves to a viewpoint of the current building (a neighbour, in the UI). When the episode
    /// ends, "done" is written and the next challenge begins. UsageError for an unknown
    /// viewpoint or when finished().
    void moveTo(const std::string& viewpoint);
    /// moveTo(neighbours()[k]); UsageError when k is out of range.
    void moveNeighbour(int k);
    /// Moves back to previous(); UsageError at the challenge's start.
    void back();
    /// Logs a look (the view's centre, degrees). UsageError when finished().
    void look(double yaw, double pitch);
    /// "I found it" pointing at (yaw, pitch): ends the current challenge (scored by the paper's
    /// rule, the declaration kept beside it), then begins the next one.
    void found(double yaw, double pitch);
    /// Ends the current challenge as given up, then begins the next one.
    void giveUp();
    /// Every ended challenge of the session (also those of earlier processes), replayed from
    /// the session file in order.
    std::vector<Episode> episodes() const;

  private:
    /// Loads a building once (the cache is not part of the study's state).
    const SearchWorld& worldOf(const std::string& scan) const;
    /// Writes what is owed after a resume or an ended episode ("done", the next "challenge").
    void settle();
    void openTrial(const Challenge& challenge);
    /// Seconds from the current challenge's start to the session's last action.
    double sinceStart() const;

    HumanStudyOptions options_;
    ChallengeSet challenges_;  ///< a copy: byId_ points into it
    std::map<std::string, const Challenge*> byId_;
    mutable std::map<std::string, std::unique_ptr<SearchWorld>> worlds_;
    std::unique_ptr<HumanSession> session_;
    const Challenge* current_ = nullptr;
    const SearchWorld* world_ = nullptr;
    std::unique_ptr<HumanTrial> trial_;
    bool resumed_ = false;
    double closedSeconds_ = 0;
    std::vector<Episode> ended_;
};

}  // namespace proreff
