#include "app/studio/human_mode.h"

#include <fmt/core.h>
#include <imgui.h>

#include <cmath>

#include "app/studio/human_state.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/human_assign.h"

namespace proreff::app {

namespace {

/// How far below a neighbour's camera its marker sits: on the floor, as in street-view tools.
constexpr double kMarkerDrop = 1.2;

bool sessionStarted(const HumanState& s, const std::string& id) {
    return readHumanSession(s.options.sessions / (id + ".jsonl")).actions.size() > 0;
}

/// The practice challenge: the first of --practice's file (else of the study's) that lies in a
/// building the participant is not assigned, so the practice never shows a study building.
/// Throws UsageError saying so when every candidate lies in an assigned building.
Challenge practiceChallengeFor(const HumanState& s) {
    const std::vector<Challenge> assigned =
        assignChallenges(s.challenges.challenges, s.participant, s.options.count, s.options.seed);
    const auto assignedScan = [&](const Challenge& c) {
        for (const Challenge& a : assigned)
            if (a.scan == c.scan) return true;
        return false;
    };
    const bool own = !s.practiceChallenges.challenges.empty();
    const ChallengeSet& from = own ? s.practiceChallenges : s.challenges;
    for (const Challenge& c : from.challenges)
        if (!assignedScan(c)) return c;
    throw UsageError(fmt::format(
        "no practice building: every building of {} is one of the {} this participant is "
        "assigned; give a challenge file on another building with --practice FILE",
        (own ? s.options.practice : s.options.challenges).string(), assigned.size()));
}

/// Where the participant stands, from the study or the practice (job thread or UI thread while
/// no job runs).
HumanView currentView(const HumanState& s) {
    HumanView v;
    const SearchWorld* world = nullptr;
    int node = -1;
    if (s.phase == HumanPhase::Practice && s.practiceTrial) {
        world = s.practiceWorld.get();
        node = s.practiceTrial->current();
        v.practice = true;
        v.target = s.practiceChallenge.target;
        v.steps = s.practiceTrial->steps();
        if (s.practiceTrial->previous() >= 0)
            v.previous = world->graph().id(s.practiceTrial->previous());
    } else if (s.study && !s.study->finished()) {
        world = &s.study->world();
        node = world->graph().nodeOf(s.study->viewpoint());
        v.target = s.study->challenge()->target;
        v.index = s.study->index();
        v.total = s.study->total();
        v.steps = s.study->steps();
        v.previous = s.study->previous();
    }
    if (!world) return v;
    const NavGraph& g = world->graph();
    v.scan = world->scan();
    v.viewpoint = g.id(node);
    for (const auto& n : g.neighbours(node))
        v.neighbours.push_back(
            {g.id(n.node),
             g.position(n.node) - g.position(node) - Eigen::Vector3d(0, 0, kMarkerDrop),
             g.distance(node, n.node)});
    return v;
}

}  // namespace

const char* humanInstructions() {
    return "You will look for objects in houses you have not seen before.\n\n"
           "Each challenge names an object, for example \"a kettle\". You see what is around you "
           "from where you stand: drag the picture to look around, scroll to zoom in.\n"
           "The green circles are places you can walk to: click one to go there. \"Back\" "
           "returns to where you came from.\n\n"
           "When you see the object, click on it in the picture, then press \"I found it\". "
           "If you cannot find it, press \"Give up\".\n\n"
           "Walk as little as you can: the score rewards short paths, not time. There is no map.\n"
           "Keys: arrows look around, 1-9 walk to that circle, B goes back, F is \"I found "
           "it\", G gives up.";
}

HumanMode::HumanMode(const StudioOptions& options) : s_(std::make_unique<HumanState>()) {
    s_->options = options;
    s_->challenges = readChallenges(options.challenges);
    if (s_->challenges.challenges.empty())
        throw DataError(options.challenges.string(), "holds no challenges");
    // The whole file against the world before the first challenge is played.
    if (!options.data.empty()) checkChallenges(options.data, s_->challenges);
    if (!options.practice.empty()) {
        s_->practiceChallenges = readChallenges(options.practice);
        if (s_->practiceChallenges.challenges.empty())
            throw DataError(options.practice.string(), "holds no challenges");
        if (!options.data.empty()) checkChallenges(options.data, s_->practiceChallenges);
    }
}

HumanMode::~HumanMode() {
    if (s_->job.valid()) s_->job.wait();
}

const HumanState& HumanMode::state() const {
    return *s_;
}

std::string lastChallengeLine(const HumanState& s) {
    if (s.lastResult.empty() || s.view.practice || s.view.index == 0) return "";
    return "Last challenge: " + s.lastResult;
}

namespace {

/// Starts `action` and, after it, the stitching of the panorama where it leaves the
/// participant. The UI drops clicks until finishJob() has shown the result.
void startJob(HumanState& s, const std::string& label, std::function<void()> action) {
    s.jobLabel = label;
    s.job = std::async(std::launch::async, [&s, action = std::move(action)] {
        action();
        const HumanView v = currentView(s);
        if (v.scan.empty()) return;
        const std::string key = v.scan + "/" + v.viewpoint;
        if (key == s.shownKey) return;
        // Cut to the rows the rig covers: no black scallops between the tilted cameras.
        s.nextPanorama =
            coveredBand(stitchPanorama(readPanoramaImages(s.options.data, v.scan, v.viewpoint)));
        s.nextKey = key;
    });
}

std::string endedLine(const Episode& e) {
    const std::string declared = !e.human                       ? ""
                                 : e.human->declared == "found" ? "declared found"
                                 : e.human->declared.empty()    ? "step limit"
                                                                : "gave up";
    return fmt::format("{}: {}; {} ({} steps)", e.challenge, declared,
                       e.success ? "reached the object" : "not reached", e.steps);
}

/// Shows a finished job's result (UI thread). Rethrows its failure when `rethrow`, else puts it
/// in the status bar.
void finishJob(Studio& studio, HumanState& s, bool rethrow) {
    const bool opening = s.phase == HumanPhase::Study && s.view.viewpoint.empty();
    try {
        std::future<void> job = std::move(s.job);
        job.get();
    } catch (const std::exception& e) {
        s.nextPanorama.reset();
        if (s.phase == HumanPhase::Study && !s.study) s.phase = HumanPhase::Id;  // not opened
        if (s.phase == HumanPhase::Practice && !s.practiceTrial) s.phase = HumanPhase::Instructions;
        if (rethrow) throw;
        studio.notify(e.what());
    }
    if (opening && s.study) {
        if (s.study->session().openedEmpty())
            studio.notify(
                fmt::format("{}: the session file was empty (no action written); "
                            "starting at the first challenge",
                            s.study->session().path().string()));
        if (s.study->resumed())
            studio.notify(fmt::format(
                "resumed {}'s session at challenge {} of {}; the {:.0f} s the studio was closed "
                "do not count",
                s.participant, s.study->index() + 1, s.study->total(), s.study->closedSeconds()));
        if (!s.study->session().repairedProblem().empty())
            studio.notify(fmt::format("{}: {}: a partial last action was cut off; resuming",
                                      s.study->session().path().string(),
                                      s.study->session().repairedProblem()));
        if (const auto look = s.study->lastLook()) {  // resume: the view it was left at
            s.yaw = look->first;
            s.pitch = look->second;
        }
    }
    if (s.nextPanorama) {
        const cv::Mat& rgb = s.nextPanorama->rgb;
        s.texture.upload(rgb.cols, rgb.rows, rgb.data);
        s.panorama.layout = s.nextPanorama->layout;
        s.shownKey = s.nextKey;
        s.nextPanorama.reset();
    }
    const std::string before = s.view.scan + "/" + s.view.viewpoint;
    s.view = currentView(s);
    if (s.view.scan + "/" + s.view.viewpoint != before) s.aim.reset();
    if (s.study && s.study->ended().size() > s.endedShown) {
        s.endedShown = s.study->ended().size();
        s.lastResult = endedLine(s.study->ended().back());
        studio.notify(s.lastResult);
        s.aim.reset();
        s.yaw = s.pitch = 0;
        s.zoom = 1;
    }
    if (s.phase == HumanPhase::Practice && s.practiceTrial && s.practiceTrial->done()) {
        s.lastResult = "practice: " + endedLine(s.practiceTrial->episode());
        studio.notify(s.lastResult);
        s.practiceTrial.reset();
        s.practised = true;
        s.phase = HumanPhase::Instructions;
    }
    if (s.study && s.study->finished() && s.phase == HumanPhase::Study) {
        s.summary = s.study->episodes();
        s.phase = HumanPhase::Summary;
        studio.notify(fmt::format("session {} finished ({} challenges)",
                                  s.study->session().path().string(), s.study->total()));
    } else if (s.study && s.phase == HumanPhase::Study && !s.view.viewpoint.empty()) {
        studio.notify(fmt::format("challenge {}/{}: find a {}; at {}, {} steps", s.view.index + 1,
                                  s.view.total, s.view.target, s.view.viewpoint, s.view.steps));
    }
}

void needStudy(const HumanState& s) {
    if (s.phase == HumanPhase::Practice) return;
    if (!s.study) throw UsageError("enter a participant ID and begin the study first");
    if (s.study->finished()) throw UsageError("the session is finished");
}

}  // namespace

void HumanMode::settle(Studio& studio) {
    if (s_->job.valid()) finishJob(studio, *s_, true);
}

void HumanMode::setParticipant(Studio& studio, const std::string& id) {
    settle(studio);
    if (s_->phase != HumanPhase::Id) throw UsageError("a participant is entered already");
    if (!validParticipantId(id))
        throw UsageError("participant ID '" + id + "': use 1 to 64 letters, digits, '-' or '_'");
    s_->participant = id;
    s_->assigned =
        assignChallenges(s_->challenges.challenges, id, s_->options.count, s_->options.seed).size();
    s_->phase = HumanPhase::Instructions;
    if (sessionStarted(*s_, id)) beginStudy(studio);  // a resumed session: no instructions again
}

void HumanMode::practice(Studio& studio) {
    settle(studio);
    if (s_->phase != HumanPhase::Instructions)
        throw UsageError("the practice starts from the instructions");
    s_->practiceChallenge = practiceChallengeFor(*s_);
    s_->phase = HumanPhase::Practice;
    studio.notify(fmt::format("practice in {} (not a study building): find a {}",
                              s_->practiceChallenge.scan, s_->practiceChallenge.target));
    startJob(*s_, "loading the practice house", [this] {
        SearchWorldOptions o;
        o.encoders = {EpisodeOptions{}.stopEncoder};
        o.goals = false;
        s_->practiceWorld =
            std::make_unique<SearchWorld>(s_->options.data, s_->practiceChallenge.scan, o);
        s_->practiceTrial = std::make_unique<HumanTrial>(*s_->practiceWorld, s_->practiceChallenge,
                                                         EpisodeOptions{});
    });
}

void HumanMode::beginStudy(Studio& studio) {
    settle(studio);
    if (s_->study) return;
    if (s_->phase == HumanPhase::Id) throw UsageError("enter a participant ID first");
    if (s_->phase == HumanPhase::Practice) throw UsageError("finish the practice first");
    s_->phase = HumanPhase::Study;
    startJob(*s_, "loading the first house", [this] {
        HumanStudyOptions o;
        o.data = s_->options.data;
        o.sessions = s_->options.sessions;
        o.participant = s_->participant;
        o.count = s_->options.count;
        o.seed = s_->options.seed;
        s_->study = std::make_unique<HumanStudy>(s_->challenges, o);
    });
}

void HumanMode::moveTo(Studio& studio, const std::string& viewpoint) {
    settle(studio);
    needStudy(*s_);
    startJob(*s_, "walking", [this, viewpoint] {
        if (s_->phase == HumanPhase::Practice) {
            const int node = s_->practiceWorld->graph().nodeOf(viewpoint);
            if (node < 0) throw UsageError("'" + viewpoint + "' is not a viewpoint here");
            s_->practiceTrial->moveTo(node);
        } else {
            s_->study->moveTo(viewpoint);
        }
    });
}

void HumanMode::moveNeighbour(Studio& studio, int k) {
    settle(studio);
    needStudy(*s_);
    const auto& n = s_->view.neighbours;
    if (k < 0 || k >= int(n.size()))
        throw UsageError(fmt::format("neighbour {}: the viewpoint has {}", k, n.size()));
    moveTo(studio, n[size_t(k)].id);
}

void HumanMode::back(Studio& studio) {
    settle(studio);
    needStudy(*s_);
    if (s_->view.previous.empty())
        throw UsageError("at the challenge's start: there is no way back");
    moveTo(studio, s_->view.previous);
}

void HumanMode::look(Studio& studio, double yaw, double pitch) {
    settle(studio);
    needStudy(*s_);
    s_->yaw = std::remainder(yaw, 360.0);
    s_->pitch = std::clamp(pitch, -90.0, 90.0);
    if (s_->phase == HumanPhase::Practice) return;
    s_->study->look(s_->yaw, s_->pitch);
}

void HumanMode::found(Studio& studio, double yaw, double pitch) {
    settle(studio);
    needStudy(*s_);
    yaw = std::remainder(yaw, 360.0);
    startJob(*s_, "saving", [this, yaw, pitch] {
        if (s_->phase == HumanPhase::Practice)
            s_->practiceTrial->declareFound(yaw, pitch);
        else
            s_->study->found(yaw, pitch);
    });
}

void HumanMode::giveUp(Studio& studio) {
    settle(studio);
    needStudy(*s_);
    startJob(*s_, "saving", [this] {
        if (s_->phase == HumanPhase::Practice)
            s_->practiceTrial->giveUp();
        else
            s_->study->giveUp();
    });
}

void HumanMode::drawPanels(Studio& studio) {
    if (s_->job.valid() && s_->job.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
        finishJob(studio, *s_, false);
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, io.DisplaySize.y - 24));
    ImGui::Begin("Human baseline", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoTitleBar |
                     ImGuiWindowFlags_NoScrollWithMouse);
    switch (s_->phase) {
        case HumanPhase::Id:
            drawIdScreen(studio, *s_);
            break;
        case HumanPhase::Instructions:
            drawInstructionScreen(studio, *s_);
            break;
        case HumanPhase::Practice:
        case HumanPhase::Study:
            drawChallengeScreen(studio, *s_);
            break;
        case HumanPhase::Summary:
            drawSummaryScreen(studio, *s_);
            break;
    }
    ImGui::End();
}

void HumanMode::drawViewport(Studio&, int, const Viewport&) {}  // no map, no scene

namespace {

using Args = std::vector<std::string>;

/// The human mode, entered (UsageError without --human).
HumanMode& active(Studio& s) {
    HumanMode& m = s.human();
    s.enterMode(m);
    return m;
}

}  // namespace

void addHumanActions(ActionRegistry& r) {
    r.add("participant", 1, 1, "ID (human mode: resume that session, or show the instructions)",
          [](Studio& s, const Args& a) { active(s).setParticipant(s, a[0]); });
    r.add("practice", 0, 0, "(human mode: the unscored practice challenge)",
          [](Studio& s, const Args&) { active(s).practice(s); });
    r.add("begin-study", 0, 0, "(human mode: open the session; no-op when open)",
          [](Studio& s, const Args&) { active(s).beginStudy(s); });
    r.add("move-to", 1, 1, "VIEWPOINT (human mode)",
          [](Studio& s, const Args& a) { active(s).moveTo(s, a[0]); });
    r.add(
        "move-neighbour", 1, 1, "K (human mode: the K-th neighbour, 0-based)",
        [](Studio& s, const Args& a) {
            active(s).moveNeighbour(s, int(scriptInteger(a[0], 0, 1000)));
        },
        [](const Args& a) { scriptInteger(a[0], 0, 1000); });
    r.add("back", 0, 0, "(human mode: to the previous viewpoint)",
          [](Studio& s, const Args&) { active(s).back(s); });
    r.add("give-up", 0, 0, "(human mode)", [](Studio& s, const Args&) { active(s).giveUp(s); });
    // Yaw any turn (it wraps), pitch up or down to the vertical, degrees.
    const auto direction = [](const Args& a) {
        return std::pair<double, double>(scriptNumber(a[0], -100000.f, 100000.f),
                                         scriptNumber(a[1], -90.f, 90.f));
    };
    r.add(
        "look", 2, 2, "YAW PITCH (human mode: view centre, degrees)",
        [direction](Studio& s, const Args& a) {
            const auto [yaw, pitch] = direction(a);
            active(s).look(s, yaw, pitch);
        },
        [direction](const Args& a) { direction(a); });
    r.add(
        "found", 2, 2, "YAW PITCH (human mode: I found it, pointing there, degrees)",
        [direction](Studio& s, const Args& a) {
            const auto [yaw, pitch] = direction(a);
            active(s).found(s, yaw, pitch);
        },
        [direction](const Args& a) { direction(a); });
}

}  // namespace proreff::app
