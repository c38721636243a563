#pragma once
// The studio's keyboard shortcuts: one table drives the keys, the help overlay and the
// `key` script action, so what the overlay lists is what the keys do.
#include <string>
#include <vector>

namespace proreff::app {

class Studio;

struct Shortcut {
    int key;             ///< GLFW key code (a letter's is its upper-case ASCII)
    const char* label;   ///< as the help overlay prints it: "F", "F1", "1-6"
    const char* action;  ///< what it does
};

/// Every shortcut, in the help overlay's order.
const std::vector<Shortcut>& studioShortcuts();
/// The shortcut of a label ("f", "F1", "3"; case-insensitive); nullptr when there is none.
const Shortcut* findShortcut(const std::string& label);
/// Runs the shortcut's action. UsageError when it cannot run now (as the action would).
void runShortcut(Studio& studio, int key);
/// The help overlay (when the state asks for it).
void drawHelpOverlay(Studio& studio);
/// A file name for a screenshot taken now: "studio-YYYYmmdd-HHMMSS-mmm.png" (UTC, milliseconds)
/// in `folder` (default: the working folder); a name taken gets "-2", "-3" ...
std::string screenshotName(const std::string& folder = "");

}  // namespace proreff::app
