#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/errors.h"
#include "core/io/output_policy.h"

namespace proreff {

namespace {

std::atomic<unsigned> tempCounter{0};

std::string errnoText(const char* what) {
    return std::string(what) + ": " + std::strerror(errno);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path, bool durable)
    : path_(path), durable_(durable) {
    checkWrite(path);
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) throw DataError(path.string(), "cannot create folder: " + ec.message());
    }
    removeStaleTemporaries(path);
    temp_ = path;
    temp_ += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(tempCounter++);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw DataError(path_.string(), errnoText("cannot create"));
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ >= 0) {
        ::close(fd_);
        ::unlink(temp_.c_str());
    }
}

void AtomicFileWriter::write(const void* data, size_t n) {
    writeAt(written_, data, n);
}

void AtomicFileWriter::writeAt(uint64_t offset, const void* data, size_t n) {
    if (fd_ < 0) throw DataError(path_.string(), "write after commit");
    const auto* p = static_cast<const uint8_t*>(data);
    while (n > 0) {
        const ssize_t k = ::pwrite(fd_, p, n, static_cast<off_t>(offset));
        if (k < 0) {
            if (errno == EINTR) continue;
            throw DataError(path_.string(), errnoText("cannot write"));
        }
        p += k;
        n -= static_cast<size_t>(k);
        offset += static_cast<uint64_t>(k);
        if (offset > written_) written_ = offset;
    }
}

void AtomicFileWriter::adoptWrittenByName() {
    struct stat st {};
    if (fd_ < 0 || ::fstat(fd_, &st) != 0)
        throw DataError(path_.string(), errnoText("cannot stat"));
    written_ = static_cast<uint64_t>(st.st_size);
}

void AtomicFileWriter::commit() {
    if (fd_ < 0) throw DataError(path_.string(), "commit twice");
    if (durable_ && ::fsync(fd_) != 0) throw DataError(path_.string(), errnoText("cannot flush"));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        const std::string problem = errnoText("cannot close");
        ::unlink(temp_.c_str());
        throw DataError(path_.string(), problem);
    }
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
        const std::string problem = errnoText("cannot rename temporary file into place");
        ::unlink(temp_.c_str());
        throw DataError(path_.string(), problem);
    }
}

}  // namespace proreff
