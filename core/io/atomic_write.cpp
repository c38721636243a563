#include "core/io/atomic_write.h"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include "core/errors.h"

namespace proreff {

namespace fs = std::filesystem;

std::string readWholeFile(const fs::path& file) {
    std::error_code ec;
    if (fs::is_directory(file, ec)) throw DataError(file.string(), "is a folder, not a file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw DataError(file.string(), "cannot open file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw DataError(file.string(), "read error");
    return std::move(buffer).str();
}

void writeFileAtomically(const fs::path& file, std::string_view content) {
    std::error_code ec;
    if (file.has_parent_path()) {
        fs::create_directories(file.parent_path(), ec);
        if (ec) throw DataError(file.string(), "cannot create folder: " + ec.message());
    }
    fs::path tmp = file;
    tmp += ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw DataError(file.string(), "cannot open for writing");
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            out.close();
            fs::remove(tmp, ec);
            throw DataError(file.string(), "write error");
        }
    }
    fs::rename(tmp, file, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw DataError(file.string(), "cannot rename temporary file into place: " + ec.message());
    }
}

}  // namespace proreff
