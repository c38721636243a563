// The built-in scripted actions of the explore mode and the frame loop. Further modes add theirs
// to the registry the same way.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/studio/agents_mode.h"
#include "app/studio/explore_mode.h"
#include "app/studio/file_dialog.h"
#include "app/studio/human_mode.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "app/studio/studio_keys.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"

namespace proreff::app {

namespace {

using Args = std::vector<std::string>;

float radians(float degrees) {
    return degrees * std::numbers::pi_v<float> / 180.f;
}

// The arguments' ranges, shared by an action's handler and its check (which runs before any
// line of a script does).
float pixelArg(const std::string& w) {
    return scriptNumber(w, 0.f, 16384.f);
}
float yawArg(const std::string& w) {  // it wraps: any turn, within float's whole degrees
    return scriptNumber(w, -100000.f, 100000.f);
}
float pitchArg(const std::string& w) {
    return scriptNumber(w, -90.f, 90.f);
}
float metresArg(const std::string& w) {
    return scriptNumber(w, 0.01f, 1000.f);
}
float percentArg(const std::string& w) {
    return scriptNumber(w, 0.f, 100.f);
}
float pointSizeArg(const std::string& w) {
    return scriptNumber(w, 1.f, 32.f);
}
int floorArg(const std::string& w) {
    return w == "all" ? -1 : int(scriptInteger(w, 0, 1000));
}

ActionRegistry makeActions() {
    ActionRegistry r;
    r.add("scan", 1, 1, "NAME", [](Studio& s, const Args& a) { s.selectScan(a[0]); });
    r.add("open-data", 1, 1, "FOLDER", [](Studio& s, const Args& a) { s.openData(a[0]); });
    r.add("open-field", 1, 2, "FILE.safetensors [base]", [](Studio& s, const Args& a) {
        if (a.size() == 2 && a[1] != "base")
            throw UsageError(fmt::format("expected 'base', got '{}'", a[1]));
        s.openField(a[0], a.size() == 2);
    });
    r.add("open-runs", 1, 1, "RUNS (a `proreff search` run folder)",
          [](Studio& s, const Args& a) { s.openRuns(a[0]); });
    r.add("dialog", 1, 2, "data|field|base|runs [FOLDER] (shows the file dialog)",
          [](Studio& s, const Args& a) {
              const std::vector<std::pair<std::string, OpenKind>> kinds{
                  {"data", OpenKind::Data},
                  {"field", OpenKind::Field},
                  {"base", OpenKind::BaseField},
                  {"runs", OpenKind::Runs}};
              for (const auto& [name, kind] : kinds)
                  if (a[0] == name) {
                      s.fileDialog().open(kind, a.size() == 2 ? a[1] : "");
                      return;
                  }
              throw UsageError(fmt::format("expected data, field, base or runs, got '{}'", a[0]));
          });
    r.add("encoder", 1, 1, "NAME", [](Studio& s, const Args& a) { s.selectEncoder(a[0]); });
    r.add("color", 1, 1,
          "NAME (explore: rgb|pca|height|similarity|prediction|cells; agents: similarity|cells)",
          [](Studio& s, const Args& a) { s.setColoring(a[0]); });
    r.add("query", 1, 8, "OBJECT NAME", [](Studio& s, const Args& a) {
        std::string text;
        for (const auto& w : a) text += (text.empty() ? "" : " ") + w;
        s.explore().setQuery(s, text);
    });
    r.add(
        "pick", 2, 2, "X Y (window pixels, y down)",
        [](Studio& s, const Args& a) { s.explore().pickPixel(s, pixelArg(a[0]), pixelArg(a[1])); },
        [](const Args& a) {
            pixelArg(a[0]);
            pixelArg(a[1]);
        });
    r.add(
        "pick-point", 1, 1, "INDEX",
        [](Studio& s, const Args& a) {
            s.explore().pickPoint(s, size_t(scriptInteger(a[0], 0, 1000000000L)));
        },
        [](const Args& a) { scriptInteger(a[0], 0, 1000000000L); });
    r.add("clear-pick", 0, 0, "", [](Studio& s, const Args&) { s.explore().clearPick(s); });
    r.add(
        "floor", 1, 1, "N|all", [](Studio& s, const Args& a) { setFloor(s, floorArg(a[0])); },
        [](const Args& a) { floorArg(a[0]); });
    r.add("layer", 2, 2, "mesh|points|graph|cells|objects|labels on|off",
          [](Studio& s, const Args& a) { setLayer(s, a[0], scriptOnOff(a[1])); });
    r.add(
        "camera", 3, 3, "YAW PITCH DISTANCE (degrees, degrees, metres)",
        [](Studio& s, const Args& a) {
            setCamera(s, radians(yawArg(a[0])), radians(pitchArg(a[1])), metresArg(a[2]));
        },
        [](const Args& a) {
            yawArg(a[0]);
            pitchArg(a[1]);
            metresArg(a[2]);
        });
    r.add("frame-all", 0, 0, "", [](Studio& s, const Args&) { frameAll(s); });
    r.add("fly-to", 1, 1, "VIEWPOINT", [](Studio& s, const Args& a) { flyTo(s, a[0]); });
    r.add("colormap", 1, 1, "viridis|magma|turbo|coolwarm",
          [](Studio& s, const Args& a) { shownColoring(s).setColormap(s, a[0]); });
    r.add(
        "range", 1, 3,
        "LO HI | auto | percentile [LOW HIGH] (the shown quantity's colour range: manual, the "
        "shown points' min to max, or between two percentiles, default 2 98)",
        [](Studio& s, const Args& a) {
            if (a[0] == "auto" && a.size() == 1)
                return shownColoring(s).setRangeFit(s, RangeFit::Auto);
            if (a[0] == "percentile" && a.size() != 2)
                return a.size() == 1
                           ? shownColoring(s).setRangeFit(s, RangeFit::Percentile)
                           : shownColoring(s).setRangeFit(s, RangeFit::Percentile, percentArg(a[1]),
                                                          percentArg(a[2]));
            if (a.size() != 2) throw UsageError("range takes LO HI, auto or percentile [LOW HIGH]");
            shownColoring(s).setRange(s, scriptNumber(a[0]), scriptNumber(a[1]));
        },
        [](const Args& a) {
            if (a[0] == "percentile" && a.size() == 3) {
                percentArg(a[1]);
                percentArg(a[2]);
            } else if (!(a.size() == 1 && (a[0] == "auto" || a[0] == "percentile"))) {
                if (a.size() != 2)
                    throw UsageError("range takes LO HI, auto or percentile [LOW HIGH]");
                scriptNumber(a[0]);
                scriptNumber(a[1]);
            }
        });
    r.add(
        "level", 1, 1, "N (cells colouring: context level, 0-based)",
        [](Studio& s, const Args& a) { setCellLevel(s, int(scriptInteger(a[0], 0, 1000))); },
        [](const Args& a) { scriptInteger(a[0], 0, 1000); });
    r.add(
        "radius", 1, 32,
        "METRES [METRES...] (several: set one after another without waiting, "
        "as a slider drag does)",
        [](Studio& s, const Args& a) {
            for (const std::string& m : a) s.explore().setRadius(s, metresArg(m));
        },
        [](const Args& a) {
            for (const std::string& m : a) metresArg(m);
        });
    r.add(
        "cut", 1, 2, "on|off [METRES above the floor]",
        [](Studio& s, const Args& a) {
            setCeilingCut(s, scriptOnOff(a[0]),
                          a.size() > 1 ? metresArg(a[1]) : s.state().cutHeight);
        },
        [](const Args& a) {
            scriptOnOff(a[0]);
            if (a.size() > 1) metresArg(a[1]);
        });
    r.add(
        "point-size", 1, 1, "PIXELS (1 to 32)",
        [](Studio& s, const Args& a) { setPointSize(s, pointSizeArg(a[0])); },
        [](const Args& a) { pointSizeArg(a[0]); });
    r.add("mode", 1, 1, "NAME", [](Studio& s, const Args& a) { s.setMode(a[0]); });
    r.add("ui", 1, 1, "on|off", [](Studio& s, const Args& a) { s.state().ui = scriptOnOff(a[0]); });
    r.add(
        "frames", 1, 1, "N",
        [](Studio& s, const Args& a) {
            const long n = scriptInteger(a[0], 0, 100000);
            s.mode().settle(s);
            for (long i = 0; i < n; ++i) s.frame();
        },
        [](const Args& a) { scriptInteger(a[0], 0, 100000); });
    r.add("screenshot", 1, 1, "FILE.png", [](Studio& s, const Args& a) { s.screenshot(a[0]); });
    r.add("export-cloud", 1, 1, "FILE.pcd|FILE.ply",
          [](Studio& s, const Args& a) { s.explore().exportCloud(s, a[0]); });
    r.add("key", 1, 1, "KEY (a keyboard shortcut, as the help overlay lists it: F, P, 4, F1 ...)",
          [](Studio& s, const Args& a) {
              const Shortcut* k = findShortcut(a[0]);
              if (!k) throw UsageError("no shortcut '" + a[0] + "' (press F1 in the studio)");
              runShortcut(s, k->key);
          });
    r.add(
        "fly-to-cell", 1, 1, "RANK (cells colouring: 1 = the lowest D at the level)",
        [](Studio& s, const Args& a) {
            s.explore().cells().flyTo(s, int(scriptInteger(a[0], 1, 1000000)));
        },
        [](const Args& a) { scriptInteger(a[0], 1, 1000000); });
    r.add("quit", 0, 0, "", [](Studio& s, const Args&) { s.state().quit = true; });
    addAgentsActions(r);
    addHumanActions(r);
    return r;
}

}  // namespace

ActionRegistry& studioActions() {
    static ActionRegistry actions = makeActions();
    return actions;
}

}  // namespace proreff::app
