#include "app/studio/studio_script.h"

#include <fmt/core.h>

#include <cmath>
#include <sstream>

#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/io/file_bytes.h"

namespace proreff::app {

namespace fs = std::filesystem;

namespace {

std::string where(const fs::path& file, int line) {
    return fmt::format("{}:{}", file.string(), line);
}

}  // namespace

long scriptInteger(const std::string& word, long lo, long hi) {
    size_t used = 0;
    long v = 0;
    // Digits, a '-' first: no blanks or '+' (which std::stol alone would take).
    const size_t first = !word.empty() && word[0] == '-' ? 1 : 0;
    const bool digits =
        word.size() > first && word.find_first_not_of("0123456789", first) == std::string::npos;
    try {
        if (digits) v = std::stol(word, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (!digits || used != word.size())
        throw UsageError(fmt::format("'{}' is not an integer", word));
    if (v < lo || v > hi)
        throw UsageError(fmt::format("expected an integer {} to {}, got '{}'", lo, hi, word));
    return v;
}

float scriptNumber(const std::string& word, float lo, float hi) {
    size_t used = 0;
    float v = 0;
    // Decimal only: no blanks, hex, inf or nan (which std::stof alone would take).
    const bool decimal =
        !word.empty() && word.find_first_not_of("0123456789.eE+-") == std::string::npos;
    try {
        if (decimal) v = std::stof(word, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (!decimal || used != word.size() || !std::isfinite(v))
        throw UsageError(fmt::format("'{}' is not a number", word));
    if (v < lo || v > hi)
        throw UsageError(fmt::format("expected a number {:g} to {:g}, got '{}'", lo, hi, word));
    return v;
}

bool scriptOnOff(const std::string& word) {
    if (word == "on") return true;
    if (word == "off") return false;
    throw UsageError(fmt::format("expected on or off, got '{}'", word));
}

std::optional<std::vector<std::string>> splitScriptLine(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    bool quoted = false, inWord = false;
    for (char c : text) {
        if (quoted) {
            if (c == '"') {
                quoted = false;
            } else {
                word += c;
            }
        } else if (c == '#') {
            break;
        } else if (c == '"') {
            quoted = inWord = true;
        } else if (c == ' ' || c == '\t' || c == '\r') {
            if (inWord) words.push_back(word), word.clear(), inWord = false;
        } else {
            word += c;
            inWord = true;
        }
    }
    if (quoted) return std::nullopt;
    if (inWord) words.push_back(word);
    return words;
}

std::vector<ScriptLine> readScript(const fs::path& file) {
    if (fs::is_directory(file)) throw DataError(file.string(), "is a folder, not a script");
    std::istringstream in(readFileBytes(file));
    std::vector<ScriptLine> out;
    std::string text;
    int number = 0;
    while (std::getline(in, text)) {
        ++number;
        const auto words = splitScriptLine(text);
        if (!words) throw DataError(where(file, number), "unterminated quote");
        if (words->empty()) continue;
        ScriptLine line;
        line.line = number;
        line.action = words->front();
        line.args.assign(words->begin() + 1, words->end());
        out.push_back(std::move(line));
    }
    return out;
}

void ActionRegistry::add(const std::string& name, int minArgs, int maxArgs,
                         const std::string& usage, Handler handler, ArgsCheck checkArgs) {
    actions_[name] = {minArgs, maxArgs, usage, std::move(handler), std::move(checkArgs)};
}

void ActionRegistry::check(const fs::path& file, const ScriptLine& line) const {
    const auto it = actions_.find(line.action);
    if (it == actions_.end()) {
        std::string known;
        for (const auto& [name, e] : actions_) known += (known.empty() ? "" : ", ") + name;
        throw DataError(where(file, line.line),
                        fmt::format("unknown action '{}' (known: {})", line.action, known));
    }
    const int n = int(line.args.size());
    if (n < it->second.minArgs || n > it->second.maxArgs) {
        throw DataError(where(file, line.line),
                        fmt::format("'{}' takes {}: {} {}", line.action,
                                    it->second.minArgs == it->second.maxArgs
                                        ? fmt::format("{} argument(s)", it->second.minArgs)
                                        : fmt::format("{} to {} arguments", it->second.minArgs,
                                                      it->second.maxArgs),
                                    line.action, it->second.usage));
    }
    if (!it->second.checkArgs) return;
    try {
        it->second.checkArgs(line.args);
    } catch (const std::exception& e) {
        throw DataError(where(file, line.line), fmt::format("{}: {}", line.action, e.what()));
    }
}

void ActionRegistry::run(Studio& studio, const fs::path& file, const ScriptLine& line) const {
    check(file, line);
    try {
        actions_.at(line.action).handler(studio, line.args);
    } catch (const DataError& e) {
        throw DataError(where(file, line.line), e.what());
    } catch (const std::exception& e) {
        throw DataError(where(file, line.line), fmt::format("{}: {}", line.action, e.what()));
    }
}

std::vector<std::string> ActionRegistry::usages() const {
    std::vector<std::string> out;
    for (const auto& [name, e] : actions_) out.push_back(name + " " + e.usage);
    return out;
}

namespace {

/// Runs one checked line and waits for what it started (every line settles before the next).
void runAndSettle(Studio& studio, const ActionRegistry& actions, const fs::path& file,
                  const ScriptLine& line) {
    actions.run(studio, file, line);
    try {
        studio.settle();
    } catch (const DataError& e) {
        throw DataError(where(file, line.line), e.what());
    } catch (const std::exception& e) {
        throw DataError(where(file, line.line), fmt::format("{}: {}", line.action, e.what()));
    }
}

}  // namespace

void runScript(Studio& studio, const fs::path& file) {
    const auto lines = readScript(file);
    const ActionRegistry& actions = studioActions();
    for (const ScriptLine& line : lines) actions.check(file, line);
    studio.settle();  // what the studio started with (the building loads off the UI thread)
    for (const ScriptLine& line : lines) {
        runAndSettle(studio, actions, file, line);
        if (studio.state().quit) break;
    }
}

ScriptLine scriptLineOf(const std::string& text) {
    const auto words = splitScriptLine(text);
    if (!words) throw DataError("<line>", "unterminated quote");
    ScriptLine line;
    line.line = 1;
    if (words->empty()) return line;
    line.action = words->front();
    line.args.assign(words->begin() + 1, words->end());
    return line;
}

void runScriptLine(Studio& studio, const std::string& text) {
    const ScriptLine line = scriptLineOf(text);
    if (!line.action.empty()) runAndSettle(studio, studioActions(), "<line>", line);
}

}  // namespace proreff::app
