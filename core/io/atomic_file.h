#pragma once
// Writes a file under a temporary name in the same folder and renames it into place on commit(),
// so the final name never holds a half-written file. Without commit() the temporary is removed.
// The output policy (core/io/output_policy.h) is asked first; a killed writer's leftover
// temporaries beside the file are removed.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace proreff {

class AtomicFileWriter {
  public:
    /// Creates "<path>.tmp-<pid>-<n>" (and missing parent folders). `durable` fsyncs on commit
    /// (survives power loss; costs milliseconds). Throws DataError naming path on failure or when
    /// the output policy refuses the path.
    explicit AtomicFileWriter(const std::filesystem::path& path, bool durable = true);
    /// Removes the temporary file unless commit() succeeded.
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    /// Appends bytes. Throws DataError on a write failure (disk full...).
    void write(const void* data, size_t n);
    /// Overwrites bytes at an offset already written (e.g. a header reserved up front).
    void writeAt(uint64_t offset, const void* data, size_t n);
    uint64_t written() const { return written_; }
    /// For a library that writes by file name (PCL): after it wrote tempPath(), takes the file's
    /// size as written(). Throws DataError.
    void adoptWrittenByName();
    /// Flushes to disk, closes and renames onto the final path. Throws DataError on failure.
    void commit();

    const std::filesystem::path& path() const { return path_; }
    const std::filesystem::path& tempPath() const { return temp_; }

  private:
    std::filesystem::path path_;
    std::filesystem::path temp_;
    int fd_ = -1;
    bool durable_ = true;
    uint64_t written_ = 0;
};

}  // namespace proreff
