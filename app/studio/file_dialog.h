#pragma once
// The studio's file dialog (ImGui): browse folders and open a data folder, a trained field or a
// run folder. The listing comes from core/io/directory_listing.h; opening calls the Studio's
// openData / openField / openRuns, whose errors stay in the dialog.
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/directory_listing.h"

namespace proreff::app {

class Studio;

enum class OpenKind { Data, Field, BaseField, Runs };

/// "data folder", "field", "base field", "run folder".
const char* openKindName(OpenKind kind);

class FileDialog {
  public:
    /// Shows the dialog for `kind`, listing `start` (its parent when it is a file; the current
    /// directory when it is empty or unreadable).
    void open(OpenKind kind, const std::filesystem::path& start);
    bool isOpen() const { return open_; }
    const std::filesystem::path& folder() const { return folder_; }
    /// Draws the dialog when open; confirming opens the chosen path in the studio.
    void draw(Studio& studio);

  private:
    void enter(const std::filesystem::path& folder);
    void choose(Studio& studio, const std::filesystem::path& path);
    bool picksFolders() const { return kind_ == OpenKind::Data || kind_ == OpenKind::Runs; }

    OpenKind kind_ = OpenKind::Data;
    bool open_ = false, focus_ = false;
    std::filesystem::path folder_;
    std::string typed_;  ///< the path field's text
    std::vector<DirectoryEntry> entries_;
    int selected_ = -1;
    std::string error_;
};

}  // namespace proreff::app
