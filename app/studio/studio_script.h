#pragma once
// Scripted studio actions: a file of one action per line ("query kettle", "screenshot a.png"),
// '#' starting a comment, blank lines skipped. Actions live in a registry that modes extend:
// each has a name, an argument count range, a usage line and a handler on the Studio.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace proreff::app {

class Studio;

struct ScriptLine {
    int line = 0;  ///< 1-based line number in the file
    std::string action;
    std::vector<std::string> args;
};

/// Splits the file into actions (whitespace-separated words; a word in double quotes may hold
/// spaces). Throws DataError naming the file when it cannot be read, "<file>:<line>" for an
/// unterminated quote.
std::vector<ScriptLine> readScript(const std::filesystem::path& file);
/// The words of one script line ('#' ends it, double quotes group); nullopt for an unterminated
/// quote.
std::optional<std::vector<std::string>> splitScriptLine(const std::string& text);

/// An action's integer argument within [lo, hi]. Throws UsageError "'x' is not an integer" or
/// "expected an integer LO to HI, got 'x'".
long scriptInteger(const std::string& word, long lo = -1000000000L, long hi = 1000000000L);
/// An action's (finite, decimal) number argument within [lo, hi]. Throws UsageError "'x' is not
/// a number" or "expected a number LO to HI, got 'x'".
float scriptNumber(const std::string& word, float lo = -1e9f, float hi = 1e9f);
/// "on" -> true, "off" -> false. Throws UsageError "expected on or off, got 'x'".
bool scriptOnOff(const std::string& word);

class ActionRegistry {
  public:
    using Handler = std::function<void(Studio&, const std::vector<std::string>& args)>;
    /// Throws UsageError when an argument is out of its range (scriptInteger, scriptNumber).
    using ArgsCheck = std::function<void(const std::vector<std::string>& args)>;

    /// Registers (or replaces) an action taking minArgs..maxArgs words whose values `checkArgs`
    /// (when given) range-checks before any line of a script runs.
    void add(const std::string& name, int minArgs, int maxArgs, const std::string& usage,
             Handler handler, ArgsCheck checkArgs = {});
    /// Throws DataError("<file>:<line>", problem) for an unknown action (listing the known ones),
    /// a wrong argument count (giving the usage) or an argument out of range ("ACTION: ...").
    void check(const std::filesystem::path& file, const ScriptLine& line) const;
    /// check(), then runs it; any error of the handler is rethrown as DataError naming
    /// "<file>:<line>".
    void run(Studio& studio, const std::filesystem::path& file, const ScriptLine& line) const;
    /// "name usage" per action, sorted by name.
    std::vector<std::string> usages() const;

  private:
    struct Entry {
        int minArgs, maxArgs;
        std::string usage;
        Handler handler;
        ArgsCheck checkArgs;
    };
    std::map<std::string, Entry> actions_;
};

/// The studio's actions (modes add theirs at start-up): scan, encoder, color, query, pick,
/// pick-point, floor, layer, camera, fly-to, colormap, range, level, radius, cut, point-size,
/// mode, ui, frames, screenshot, quit.
ActionRegistry& studioActions();

/// Checks every line first (nothing runs when one is wrong), then runs them in order; stops at
/// `quit`. Throws DataError naming "<file>:<line>".
void runScript(Studio& studio, const std::filesystem::path& file);
/// One line of text as a script line (line 1): DataError for an unterminated quote; a blank line
/// has no action.
ScriptLine scriptLineOf(const std::string& text);
/// One action as a script line ("query kettle"), run and settled as runScript does (in-process
/// tests drive the studio this way). Throws DataError naming "<line>:1".
void runScriptLine(Studio& studio, const std::string& text);

}  // namespace proreff::app
