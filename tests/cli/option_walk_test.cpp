// Every option of every verb, walked from CLI11's own metadata on the app runCli parses with: a
// numeric option must be declared through app/option_checks.h (a raw one fails here, so a new
// option is covered the day it is added), and each declared option is run with bad values in a
// forked child, which must exit 1 naming the option and write nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/option_checks.h"
#include "cli_fork.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;

namespace {

/// One option of one (sub)command: the words before it ("bench", "decision") and the option.
struct WalkedOption {
    std::vector<std::string> verb;
    CLI::Option* option = nullptr;

    std::string label() const {
        std::string s;
        for (const std::string& w : verb) s += w + " ";
        return s + option->get_name();
    }
};

void walk(CLI::App& app, std::vector<std::string> verb, std::vector<WalkedOption>& out) {
    for (CLI::Option* o : app.get_options()) out.push_back({verb, o});
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
        std::vector<std::string> inner = verb;
        inner.push_back(sub->get_name());
        walk(*sub, inner, out);
    }
}

/// The CLI11 type of an option without its validators' descriptions ("UINT:in [1, 9]" -> UINT).
std::string baseType(const CLI::Option* o) {
    const std::string full = o->get_type_name();
    return full.substr(0, full.find(':'));
}

/// CLI11 2.1's names for numbers (and vectors of them, which print their element's name), and
/// for a bool that takes a value (a flag's type name is empty).
bool numericType(const std::string& type) {
    for (const char* n : {"INT", "UINT", "FLOAT", "NUMBER", "COMPLEX", "BOOLEAN"})
        if (type.find(n) != std::string::npos) return true;
    return false;
}

struct AppUnderTest {
    CLI::App root;
    std::vector<WalkedOption> options;
    AppUnderTest() {
        buildCli(root);
        walk(root, {}, options);
    }
};

/// The numeric bad values; a few (-1, 0, the huge one) are skipped where the option's declared
/// range holds them.
const std::vector<std::string> kBadNumbers = {
    "NaN", "nan", "inf",   "-inf", "-1", "0", "99999999999999999999",
    "",    "abc", "1e400", "0x10", " 5"};

/// True when `value` is a plain decimal number inside the declared range (a good value there).
bool insideRange(const std::string& value, const CheckedOption& c) {
    if (value != "-1" && value != "0" && value != "99999999999999999999") return false;
    const double v = std::strtod(value.c_str(), nullptr);
    return (c.openLo ? v > c.lo : v >= c.lo) && (c.openHi ? v < c.hi : v <= c.hi);
}

/// The argv of one case: positional options take the value alone.
std::vector<std::string> caseArgs(const WalkedOption& w, const std::string& value, bool joined) {
    std::vector<std::string> args = w.verb;
    const CLI::Option* o = w.option;
    if (o->get_positional() && o->get_lnames().empty() && o->get_snames().empty()) {
        args.push_back(value);
    } else if (joined) {
        args.push_back(o->get_name() + "=" + value);
    } else {
        args.push_back(o->get_name());
        args.push_back(value);
    }
    return args;
}

}  // namespace

TEST(OptionWalk, EveryNumericOptionIsDeclaredThroughTheCheckedApi) {
    AppUnderTest app;
    size_t numeric = 0, declared = 0;
    for (const WalkedOption& w : app.options) {
        const bool isChecked = checkedOption(w.option) != nullptr;
        declared += isChecked;
        if (!numericType(baseType(w.option))) continue;
        ++numeric;
        EXPECT_TRUE(isChecked) << w.label() << " (" << w.option->get_type_name()
                               << ") is a raw numeric option: declare it with addInt, addReal "
                                  "or addBool (app/option_checks.h)";
    }
    // The walk sees the whole app, bench's nested subcommands included.
    EXPECT_GT(numeric, 100u);
    EXPECT_GT(declared, numeric);
    bool sawBenchDecision = false;
    for (const WalkedOption& w : app.options)
        sawBenchDecision |= w.verb.size() == 2 && w.verb[0] == "bench" && w.verb[1] == "decision";
    EXPECT_TRUE(sawBenchDecision);
}

TEST(OptionWalk, DeclaredRangesAndDefaultsAreAccepted) {
    // Each declared end (when closed) and each shown default passes the option's own validator:
    // a range that does not fit its type, or a default outside it, is a declaration bug.
    AppUnderTest app;
    for (const WalkedOption& w : app.options) {
        const CheckedOption* c = checkedOption(w.option);
        if (!c) continue;
        CLI::Validator* v = w.option->get_validator();
        ASSERT_NE(v, nullptr) << w.label();
        std::vector<std::string> good;
        if (c->kind != CheckedOption::Kind::Choice) {
            if (!c->openLo) good.push_back(c->loText);
            if (!c->openHi) good.push_back(c->hiText);
        } else {
            for (const std::string& choice : c->choices)
                good.push_back(choice.ends_with(":PATH")
                                   ? choice.substr(0, choice.size() - 4) + "/some/model.pt"
                                   : choice);
        }
        std::string def = w.option->get_default_str();
        if (def.size() >= 2 && def.front() == '[' && def.back() == ']')
            def = def.substr(1, def.size() - 2);
        for (const std::string& d : CLI::detail::split(def, ','))
            if (!d.empty()) good.push_back(d);
        for (std::string g : good) EXPECT_EQ((*v)(g), "") << w.label() << " refuses '" << g << "'";
    }
}

TEST(OptionWalk, BadValuesExitOneNamingTheOptionAndWriteNothing) {
    AppUnderTest app;
    struct Case {
        std::string label, option, value;
        std::vector<std::string> args;
    };
    std::vector<Case> cases;
    size_t walked = 0;
    for (const WalkedOption& w : app.options) {
        const CheckedOption* c = checkedOption(w.option);
        if (!c) continue;
        ++walked;
        std::vector<std::string> values;
        if (c->kind != CheckedOption::Kind::Choice) {
            for (const std::string& v : kBadNumbers)
                if (!insideRange(v, *c)) values.push_back(v);
        } else {
            values = {"bogus", ""};
        }
        const std::string name = w.option->get_name();
        for (const std::string& v : values) {
            cases.push_back({w.label(), name, v, caseArgs(w, v, false)});
            // "-inf" alone reads as the short option -i: also give it as --opt=-inf.
            if (v == "-inf") cases.push_back({w.label(), name, v, caseArgs(w, v, true)});
        }
    }
    std::vector<std::vector<std::string>> runs;
    for (const Case& c : cases) runs.push_back(c.args);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<ForkResult> results = forkCliAll(runs);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[ walk     ] " << walked << " options, " << cases.size() << " cases in "
              << seconds << " s\n";
    EXPECT_GT(walked, 140u);
    for (size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        const ForkResult& r = results[i];
        const std::string what = c.label + " '" + c.value + "'";
        EXPECT_EQ(r.signal, 0) << what << ": killed by signal " << r.signal << "\n" << r.err;
        EXPECT_EQ(r.exitCode, 1) << what << "\n" << r.err;
        EXPECT_NE(r.err.find(c.option), std::string::npos) << what << "\n" << r.err;
        EXPECT_TRUE(r.wroteNothing) << what << " wrote into its working folder";
    }
}
