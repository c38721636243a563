#include "core/io/file_bytes.h"

#include <fstream>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/output_policy.h"

namespace proreff {

std::string readFileBytes(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw DataError(path.string(), "file not found");
    if (std::filesystem::is_directory(path, ec))
        throw DataError(path.string(), "is a folder, not a file");
    noteRead(path);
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

void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes, bool durable) {
    AtomicFileWriter out(path, durable);
    out.write(bytes.data(), bytes.size());
    out.commit();
}

}  // namespace proreff
