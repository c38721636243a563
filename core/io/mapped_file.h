#pragma once
// A read-only memory map of a whole file (POSIX mmap), released on destruction. Move-only.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace proreff {

class MappedFile {
  public:
    /// An empty map: size() 0, data() nullptr.
    MappedFile() = default;
    /// Maps the file read-only. An empty file gives size() 0 and data() nullptr.
    /// Throws DataError naming the file if it cannot be opened, stat'ed or mapped.
    explicit MappedFile(const std::filesystem::path& path);
    ~MappedFile();

    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const uint8_t* data() const { return data_; }
    size_t size() const { return size_; }
    std::span<const uint8_t> bytes() const { return {data_, size_}; }
    /// True if p lies inside the mapped bytes.
    bool contains(const void* p) const;
    const std::string& path() const { return path_; }
    /// Lets the kernel drop the resident pages of the map (madvise MADV_DONTNEED): the memory
    /// stops counting for this process and is read from the file again on the next access. The
    /// contents seen through data() do not change.
    void dropResidentPages() const noexcept;

  private:
    void release() noexcept;

    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
    std::string path_;
};

}  // namespace proreff
