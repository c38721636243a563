#include "core/io/json_lines.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"

namespace proreff {

namespace fs = std::filesystem;

JsonLinesRead readJsonLines(const fs::path& file,
                            const std::function<void(std::string_view, size_t)>& parse) {
    JsonLinesRead out;
    if (!fs::exists(file)) return out;
    const std::string bytes = readFileBytes(file);
    size_t pos = 0, lineNumber = 0;
    while (pos < bytes.size()) {
        const size_t newline = bytes.find('\n', pos);
        const size_t end = newline == std::string::npos ? bytes.size() : newline;
        const size_t next = newline == std::string::npos ? bytes.size() : newline + 1;
        ++lineNumber;
        const std::string_view line(bytes.data() + pos, end - pos);
        const bool blank = line.find_first_not_of(" \t\r") == std::string_view::npos;
        if (blank && newline != std::string::npos) ++out.blankLines;
        if (!blank) {
            try {
                parse(line, lineNumber);
                out.goodBytes = next;
            } catch (const std::exception& err) {
                const bool last = bytes.find_first_not_of(" \t\r\n", next) == std::string::npos;
                const std::string where = "line " + std::to_string(lineNumber) + ": ";
                if (!last)
                    throw DataError(file.string(),
                                    where + err.what() + " (a corrupt line before the last)");
                out.badLastLine = true;
                out.lastLineProblem = where + err.what();
                return out;
            }
        }
        pos = next;
    }
    out.goodBytes = bytes.size();
    return out;
}

void cutBadLastLine(const fs::path& file, size_t goodBytes) {
    checkWrite(file);
    std::error_code ec;
    fs::resize_file(file, goodBytes, ec);
    if (ec) throw DataError(file.string(), "cannot cut the bad last line: " + ec.message());
}

DurableLineWriter::DurableLineWriter(const fs::path& file) : path_(file) {
    checkWrite(file);
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw DataError(file.string(), std::string("cannot open: ") + strerror(errno));
    const auto size = fs::file_size(file);
    if (size > 0) {
        // A last line without its newline (written, then killed before the '\n'): end it.
        const int in = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
        char last = '\n';
        if (in >= 0) {
            if (::pread(in, &last, 1, off_t(size - 1)) != 1) last = '\n';
            ::close(in);
        }
        if (last != '\n') {
            try {
                writeAll("\n");
            } catch (...) {
                ::close(fd_);
                throw;
            }
        }
    }
}

DurableLineWriter::~DurableLineWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void DurableLineWriter::writeAll(std::string_view bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            throw DataError(path_.string(), std::string("write failed: ") + strerror(errno));
        done += size_t(n);
    }
}

void DurableLineWriter::append(std::string_view line) {
    std::string bytes(line);
    bytes += '\n';
    // A write cut short (a full disk) is undone, so the file never ends in a partial line.
    struct stat st {};
    const off_t before = ::fstat(fd_, &st) == 0 ? st.st_size : off_t(-1);
    try {
        writeAll(bytes);
    } catch (...) {
        // If even this fails, readers still tolerate a cut last line.
        if (before >= 0) (void)!::ftruncate(fd_, before);
        throw;
    }
    if (::fsync(fd_) != 0)
        throw DataError(path_.string(), std::string("fsync failed: ") + strerror(errno));
}

const nlohmann::json& jsonField(const nlohmann::json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end()) throw std::invalid_argument(std::string("missing \"") + key + "\"");
    return *it;
}

std::string jsonText(const nlohmann::json& j, const char* key) {
    const nlohmann::json& v = jsonField(j, key);
    if (!v.is_string()) throw std::invalid_argument(std::string("\"") + key + "\" is not a string");
    return v.get<std::string>();
}

}  // namespace proreff
