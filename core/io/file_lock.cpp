#include "core/io/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.h"
#include "core/io/output_policy.h"

namespace proreff {

FileLock::FileLock(const std::filesystem::path& lockFile, const std::string& owner,
                   const std::string& who) {
    checkWrite(lockFile);
    std::error_code ec;
    if (lockFile.has_parent_path()) std::filesystem::create_directories(lockFile.parent_path(), ec);
    fd_ = ::open(lockFile.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw DataError(owner,
                        "cannot open the lock " + lockFile.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd_);
        fd_ = -1;
        throw DataError(owner,
                        err == EWOULDBLOCK
                            ? "in use by " + who + " (its lock " + lockFile.string() +
                                  " is held); wait for it or stop it first"
                            : "cannot lock " + lockFile.string() + ": " + std::strerror(err));
    }
}

FileLock::~FileLock() {
    if (fd_ >= 0) ::close(fd_);
}

}  // namespace proreff
