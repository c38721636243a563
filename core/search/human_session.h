#pragma once
// A human participant's session file: append-only JSON Lines, one action a line, each with an ISO
// 8601 UTC timestamp "t", written and fsynced before the call returns:
//   {"type":"start","t",..,"participant":ID,"seed":S,"challenges":[ids]}
//   {"type":"challenge","t",..,"id":ID,"start":VIEWPOINT}   (a challenge begins)
//   {"type":"move","t",..,"from":VIEWPOINT,"to":VIEWPOINT}
//   {"type":"look","t",..,"yaw":DEG,"pitch":DEG}              (the view turned: its centre)
//   {"type":"found","t",..,"yaw":DEG,"pitch":DEG}             ("I found it", pointing there)
//   {"type":"give_up","t",..}
//   {"type":"done","t",..,"success":BOOL}                     (the challenge ended)
//   {"type":"resume","t",..}     (a studio reopened the session: the time since the action
//                                 before it, while no studio ran, is not the challenge's)
// yaw is the world azimuth in degrees (counter-clockwise from +x, z up), pitch the elevation.
// A challenge ends ("done") after "found", "give_up" or the step limit; arriving at a goal
// scores it (the paper's rule) but the participant goes on until declaring.
// Reading tells a partial or corrupt last line (an interrupted write: reported, cut off, the
// session resumes) from a corrupt line before it (DataError naming the file and line).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/file_lock.h"
#include "core/io/json_lines.h"

namespace proreff {

struct HumanAction {
    std::string
        type;  ///< "start", "challenge", "move", "look", "found", "give_up", "done", "resume"
    std::string time;                     ///< ISO 8601 UTC, e.g. "2026-12-13T21:20:05.123Z"
    std::string participant;              ///< start
    uint64_t seed = 0;                    ///< start
    std::vector<std::string> challenges;  ///< start: the assigned challenge ids, in order
    std::string challenge, start;         ///< challenge: its id and start viewpoint
    std::string from, to;                 ///< move
    double yaw = 0, pitch = 0;            ///< look, found: degrees
    bool success = false;                 ///< done
};

/// One JSON line, without the newline.
std::string formatHumanAction(const HumanAction& action);
/// Parses one line. Throws std::invalid_argument saying what is wrong (bad JSON, an unknown
/// "type", a missing or mistyped field).
HumanAction parseHumanAction(std::string_view line);

/// Where a session stands after its last complete action.
struct HumanProgress {
    std::string participant;  ///< empty before "start"
    uint64_t seed = 0;
    std::vector<std::string> challenges;  ///< assigned, in order
    int completed = 0;                    ///< challenges ended ("done")
    bool inChallenge = false;             ///< a challenge has begun and not ended
    bool gaveUp = false;                  ///< in the current challenge, give_up without done yet
    bool found = false;                   ///< in the current challenge, found without done yet
    bool looked = false;                  ///< the current challenge has a look: yaw, pitch hold it
    double yaw = 0, pitch = 0;            ///< the current challenge's last look (or found)
    std::string challenge;                ///< id of the current (or last) challenge
    std::string current;                  ///< current viewpoint in it
    int steps = 0;                        ///< moves made in it

    bool started() const { return !participant.empty(); }
    /// Every assigned challenge ended.
    bool finished() const { return started() && completed >= int(challenges.size()); }
    /// Id of the challenge to show next: the current one when inChallenge, else the next
    /// assigned one; "" when finished().
    std::string nextChallenge() const;
};

/// Seconds of the challenge under way at actions[upTo]: from its "challenge" action (the last at or
/// before upTo) to actions[upTo], less the time no studio ran (for each "resume" between them, the
/// gap since the action before it). 0 when no challenge began by then. Throws
/// std::invalid_argument on a bad time stamp.
double challengeSeconds(const std::vector<HumanAction>& actions, size_t upTo);

/// Replays actions in order. Throws std::invalid_argument("action <k>: ...") when they are out
/// of order (a move outside a challenge, a move not from the current viewpoint, a second start,
/// a challenge not the next assigned one, ...).
HumanProgress replayHumanSession(const std::vector<HumanAction>& actions);

struct HumanSessionFile {
    std::vector<HumanAction> actions;
    bool badLastLine = false;     ///< the last line is partial or corrupt (not in `actions`)
    std::string lastLineProblem;  ///< "line N: why", when badLastLine
    uint64_t goodBytes = 0;       ///< bytes up to the end of the last good line
};

/// Reads a session file (missing reads as empty). Throws DataError naming the file and line for
/// a corrupt line before the last one, or for actions out of order.
HumanSessionFile readHumanSession(const std::filesystem::path& file);

/// An open session: holds an exclusive lock (flock on "<file>.lock") while alive, resumes after
/// the last complete action (cutting a bad last line off the file), and appends actions, each
/// written and fsynced before the call returns.
class HumanSession {
  public:
    /// Creates the file (and its folder) if missing. Throws DataError naming the file when another
    /// process (or another HumanSession) holds the lock, or when the file is corrupt before its
    /// last line.
    explicit HumanSession(const std::filesystem::path& file);
    ~HumanSession();
    HumanSession(const HumanSession&) = delete;
    HumanSession& operator=(const HumanSession&) = delete;

    const std::filesystem::path& path() const { return path_; }
    const std::vector<HumanAction>& actions() const { return actions_; }
    const HumanProgress& progress() const { return progress_; }
    /// "line N: why" when opening cut a partial or corrupt last line off; else "".
    const std::string& repairedProblem() const { return repaired_; }
    /// True when the file existed but held no action (a session killed before its first one):
    /// it starts anew, and the studio says so.
    bool openedEmpty() const { return openedEmpty_; }

    /// The actions (the last one's "t" is the time it was written); each throws UsageError when out
    /// of order (see replayHumanSession) and DataError naming the file when the write or fsync
    /// fails.
    void start(const std::string& participant, uint64_t seed,
               const std::vector<std::string>& challenges);
    void beginChallenge(const std::string& id, const std::string& startViewpoint);
    void move(const std::string& from, const std::string& to);
    void look(double yaw, double pitch);
    void found(double yaw, double pitch);
    void giveUp();
    /// Marks that a studio reopened the session (its dead time is left out of the challenge's).
    void resume();
    void done(bool success);

  private:
    void append(HumanAction action);
    void appendDirection(const std::string& type, double yaw, double pitch);

    std::filesystem::path path_;
    std::optional<FileLock> lock_;             ///< held while the session is open
    std::optional<DurableLineWriter> writer_;  ///< opened after the file was read
    std::vector<HumanAction> actions_;
    HumanProgress progress_;
    std::string repaired_;
    bool openedEmpty_ = false;
};

/// The current time as ISO 8601 UTC with milliseconds.
std::string isoTimestampNow();
/// Seconds since the Unix epoch of "YYYY-MM-DDTHH:MM:SS[.fff]Z" (as isoTimestampNow writes).
/// Throws std::invalid_argument for any other form.
double isoSeconds(const std::string& timestamp);

}  // namespace proreff
