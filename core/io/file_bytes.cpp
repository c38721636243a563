#include "core/io/file_bytes.h"

#include <unistd.h>  // getpid

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/errors.h"

namespace proreff {

std::string readFileBytes(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw DataError(path.string(), "file not found");
    if (std::filesystem::is_directory(path, ec))
        throw DataError(path.string(), "is a folder, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DataError(path.string(), "cannot open file for reading");
    std::string bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw DataError(path.string(), "cannot read file");
    in.seekg(0, std::ios::beg);
    bytes.resize(static_cast<size_t>(size));
    in.read(bytes.data(), size);
    if (in.gcount() != size) throw DataError(path.string(), "short read");
    return bytes;
}

void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
    static std::atomic<unsigned> counter{0};
    std::error_code ec;
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) throw DataError(path.string(), "cannot create folder: " + ec.message());
    }
    std::filesystem::path tmp = path;
    tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);

    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw DataError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const bool flushed = std::fflush(f) == 0;
    const bool closed = std::fclose(f) == 0;
    if (!written || !flushed || !closed) {
        std::filesystem::remove(tmp, ec);
        throw DataError(path.string(), "cannot write (disk full?)");
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw DataError(path.string(), "cannot replace file: " + ec.message());
    }
}

}  // namespace proreff
