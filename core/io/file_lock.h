#pragma once
// An exclusive advisory lock (flock) on a lock file, held for the object's lifetime: two
// processes that would write the same output (a run folder, a participant's session) cannot both
// run. The kernel drops the lock when the process dies, so a kill never leaves a stale lock.
#include <filesystem>
#include <string>

namespace proreff {

class FileLock {
  public:
    /// Creates `lockFile` if needed and locks it without waiting. Throws DataError naming
    /// `owner` (the output the lock guards) with "in use by <who>" when another process holds it,
    /// or with the system's reason when the file cannot be opened.
    FileLock(const std::filesystem::path& lockFile, const std::string& owner,
             const std::string& who);
    ~FileLock();
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

  private:
    int fd_ = -1;
};

}  // namespace proreff
