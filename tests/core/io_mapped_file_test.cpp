// MappedFile: dropping the resident pages frees the process's memory and keeps the contents.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/io/mapped_file.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

/// Resident set of this process, bytes (/proc/self/statm).
size_t residentBytes() {
    std::ifstream in("/proc/self/statm");
    size_t total = 0, resident = 0;
    in >> total >> resident;
    return resident * size_t(sysconf(_SC_PAGESIZE));
}

}  // namespace

TEST(MappedFile, DroppedPagesLeaveTheProcessAndComeBackFromTheFile) {
    const fs::path dir = fs::temp_directory_path() / ("proreff_mapped_" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "data.bin";
    constexpr size_t kBytes = size_t(64) << 20;
    {
        std::vector<uint8_t> bytes(kBytes);
        for (size_t i = 0; i < kBytes; ++i) bytes[i] = uint8_t(i * 31 + (i >> 12));
        std::ofstream(file, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(kBytes));
    }
    const MappedFile map(file);
    ASSERT_EQ(map.size(), kBytes);
    auto checksum = [&] {
        uint64_t sum = 0;
        for (size_t i = 0; i < kBytes; i += 512) sum += map.data()[i] * (i + 1);
        return sum;
    };
    const uint64_t first = checksum();  // touches every page
    const size_t touched = residentBytes();
    map.dropResidentPages();
    const size_t dropped = residentBytes();
    EXPECT_GT(touched, dropped + kBytes / 2) << "resident " << touched << " -> " << dropped;
    EXPECT_EQ(checksum(), first);
    MappedFile().dropResidentPages();  // an empty map: nothing to do
    fs::remove_all(dir);
}
