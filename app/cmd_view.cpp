// proreff view: the studio. In a window (GLFW) when a display is there; headless through OSMesa
// without one or with --screenshot / --script, for tests and figures.
#include <fmt/core.h>

#include <regex>

#include "app/commands.h"
#include "app/option_checks.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/io/output_policy.h"
#include "core/search/agent_factory.h"
#include "renderer/gl_context.h"

namespace proreff::app {
namespace {

struct ViewArgs {
    StudioOptions options;
    std::string size = "1280x720";
};

void parseSize(const std::string& text, StudioOptions& o) {
    static const std::regex form(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, form))
        throw UsageError(fmt::format("--size takes WIDTHxHEIGHT, got '{}'", text));
    o.width = std::stoi(m[1]);
    o.height = std::stoi(m[2]);
    if (o.width < 64 || o.height < 64 || o.width > 8192 || o.height > 8192)
        throw UsageError(fmt::format("--size {}: each side must be 64 to 8192", text));
}

void run(ViewArgs& a) {
    StudioOptions& o = a.options;
    parseSize(a.size, o);
    declareInputTree(o.data, "the data folder");
    declareInputFile(o.model, "the model");
    declareInputFile(o.base, "the base model");
    declareInputTree(o.runs, "the run folder");
    declareInputFile(o.challenges, "the challenge file");
    declareInputFile(o.practice, "the practice challenge file");
    declareInputFile(o.script, "the script");
    claimOutput(o.screenshot, "--screenshot");
    if (o.human) claimOutput(o.sessions, "--sessions");
    if (!o.script.empty()) {  // a bad script fails before any GL or data loading
        for (const ScriptLine& line : readScript(o.script)) studioActions().check(o.script, line);
    }
    if (o.human && (o.data.empty() || o.challenges.empty()))
        throw UsageError("--human needs --data DATA and --challenges C.json");
    if (!o.human && !o.practice.empty()) throw UsageError("--practice is for --human sessions");
    const bool scripted = !o.script.empty() || !o.screenshot.empty();
    const bool headless =
        o.backend == "osmesa" || (o.backend == "auto" && (scripted || !displayAvailable()));
    Studio studio(o, headless);
    if (!o.script.empty()) runScript(studio, o.script);
    if (!o.screenshot.empty()) {
        studio.screenshot(o.screenshot);
    } else if (!scripted) {
        if (studio.context().name() == "glfw") {
            studio.runWindow();
        } else {
            studio.settle();  // a bad building still fails
            fmt::print(stderr, "no display: give --screenshot OUT.png or --script FILE\n");
        }
    }
}

void setup(CLI::App& root) {
    auto a = std::make_shared<ViewArgs>();
    auto* cmd = root.add_subcommand("view", "The studio: scene, feature clouds, heatmaps");
    StudioOptions& o = a->options;
    cmd->add_option("--data", o.data, "Data folder");
    cmd->add_option("--scan", o.scan, "Scan to open (default: the first of scans.txt)");
    addCloudChoice(*cmd, "--encoder", o.encoder, "Feature cloud to show, by role (default dino)")
        ->capture_default_str();
    cmd->add_option("--model", o.model, "Trained field (.safetensors)");
    cmd->add_option("--base", o.base, "A second field shown beside --model (e.g. --no-align)");
    cmd->add_option("--runs", o.runs, "Run folder of proreff search: replay its episodes");
    cmd->add_option("--challenges", o.challenges,
                    "Challenge file: run --agents on it live (or, with --human, assign from it)");
    cmd->add_option("--challenge", o.challenge, "Challenge id (default: the first)");
    std::vector<std::string> agents = knownAgentNames();
    agents.push_back("human");  // a replayed run may hold human-export's episodes
    addChoice(*cmd, "--agents", o.agents, agents, "2-4 agents side by side (e.g. qf-dino,proreff)")
        ->delimiter(',');
    addChoice(*cmd, "--backend", o.backend, knownContextBackends(), "auto | glfw | osmesa")
        ->capture_default_str();
    cmd->add_option("--size", a->size, "Window or image size WIDTHxHEIGHT")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& text) {
                StudioOptions scratch;  // the form and the sides, as run() reads them
                try {
                    parseSize(text, scratch);
                } catch (const UsageError& e) {
                    return std::string(e.what());
                }
                return std::string();
            },
            "64 to 8192 x 64 to 8192"));
    cmd->add_option("--screenshot", o.screenshot, "Write the last frame to a PNG and exit");
    cmd->add_option("--script", o.script,
                    "Scripted actions, one a line (run headless unless --backend glfw)");
    cmd->add_flag("--human", o.human, "Human-baseline mode: a participant plays challenges");
    cmd->add_option("--participant", o.participant, "Participant ID (--human; else asked)");
    cmd->add_option("--sessions", o.sessions, "Folder of session files (--human)")
        ->capture_default_str();
    addInt(*cmd, "--count", o.count, 1, 100000, "Challenges per participant (--human)")
        ->capture_default_str();
    cmd->add_option("--practice", o.practice,
                    "Challenge file of the practice (--human; default: the study's): its "
                    "challenge must lie in a building the participant is not assigned");
    addSeed(*cmd, "--seed", o.seed,
            "Run seed of live agents (as search --seed) and assignment seed of a new "
            "human session")
        ->capture_default_str();
    std::string actions;
    for (const auto& u : studioActions().usages()) actions += "\n  " + u;
    cmd->footer("Script actions:" + actions);
    cmd->callback([a] { run(*a); });
}

}  // namespace
PROREFF_VERB(view, setup);
}  // namespace proreff::app
