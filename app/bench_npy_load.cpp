// proreff bench npy-load [--mib N] [--dir D]: writes an N MiB float16 .npy file, then times mapping
// it and touching every page (summing the values as floats), first after dropping it from the page
// cache ("cold-ish") and then again warm; then, cold again, reading one element per page only
// (paging cost without the half->float conversion). Prints one JSON line; the file is removed.
#include <fcntl.h>
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/io/float16.h"
#include "core/io/npy.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    size_t mib = 1024;
    std::string dir;
};

struct RemoveOnExit {
    fs::path path;
    ~RemoveOnExit() {
        std::error_code ec;
        fs::remove(path, ec);
    }
};

constexpr size_t kRowHalves = 1024;  // one row = 2 KiB

/// Asks the kernel to drop the file's (clean, already flushed) pages from the page cache.
bool dropFromPageCache(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    const bool ok = ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED) == 0;
    ::close(fd);
    return ok;
}

double sumAll(const NpyArray& a) {
    const auto halves = a.values<uint16_t>();
    std::vector<float> buf(1 << 16);
    double total = 0;
    for (size_t i = 0; i < halves.size(); i += buf.size()) {
        const size_t n = std::min(buf.size(), halves.size() - i);
        halvesToFloats(halves.data() + i, buf.data(), n);
        float partial = 0;
        for (size_t k = 0; k < n; ++k) partial += buf[k];
        total += partial;
    }
    return total;
}

/// Reads one element per 4 KiB page: the cost of paging the file in, without the conversion.
double touchPages(const NpyArray& a) {
    const auto halves = a.values<uint16_t>();
    uint64_t total = 0;
    for (size_t i = 0; i < halves.size(); i += 2048) total += halves[i];
    return static_cast<double>(total);
}

struct Timing {
    double mapS = 0, touchS = 0, sum = 0;
};

Timing mapAndTouch(const fs::path& path, double (*touch)(const NpyArray&)) {
    Timing t;
    const auto t0 = std::chrono::steady_clock::now();
    const NpyArray a = readNpy(path);
    t.mapS = secondsSince(t0);
    const auto t1 = std::chrono::steady_clock::now();
    t.sum = touch(a);
    t.touchS = secondsSince(t1);
    return t;
}

void run(const Options& o) {
    const fs::path dir = o.dir.empty() ? fs::temp_directory_path() : fs::path(o.dir);
    const RemoveOnExit file{dir /
                            ("proreff_bench_npy_load_" + std::to_string(::getpid()) + ".npy")};
    const size_t rows = o.mib * (1 << 20) / (kRowHalves * 2);

    fmt::print(stderr, "npy-load: writing {} MiB to {}\n", o.mib, file.path.string());
    const size_t chunkRows = 4096;  // 8 MiB
    std::vector<uint16_t> chunk(chunkRows * kRowHalves);
    for (size_t i = 0; i < chunk.size(); ++i)
        chunk[i] = floatToHalf(static_cast<float>(i % 16) * 0.0625f);
    const auto tw = std::chrono::steady_clock::now();
    NpyStreamWriter writer(file.path, DType::F16, {kRowHalves});
    for (size_t done = 0; done < rows; done += chunkRows)
        writer.append(chunk.data(), std::min(chunkRows, rows - done));
    writer.finish();
    const double writeS = secondsSince(tw);

    const bool evicted = dropFromPageCache(file.path);
    const Timing cold = mapAndTouch(file.path, sumAll);
    const Timing warm = mapAndTouch(file.path, sumAll);
    const bool evictedAgain = dropFromPageCache(file.path);
    const Timing pages = mapAndTouch(file.path, touchPages);
    const double gib = static_cast<double>(rows * kRowHalves * 2) / (1 << 30);
    fmt::print(
        "{{\"bench\":\"npy-load\",\"mib\":{},\"write_s\":{:.4f},\"evicted\":{},\"map_s\":{:.6f},"
        "\"touch_s\":{:.4f},\"s_per_gib\":{:.4f},\"warm_map_s\":{:.6f},\"warm_touch_s\":{:.4f},"
        "\"warm_s_per_gib\":{:.4f},\"cold_page_touch_s\":{:.4f},\"sum\":{}}}\n",
        o.mib, writeS, evicted && evictedAgain, cold.mapS, cold.touchS,
        (cold.mapS + cold.touchS) / gib, warm.mapS, warm.touchS, (warm.mapS + warm.touchS) / gib,
        pages.touchS, cold.sum);
    if (cold.sum != warm.sum) throw std::runtime_error("npy-load: cold and warm sums differ");
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("npy-load", "Map a float16 .npy file and touch every page");
    auto opts = std::make_shared<Options>();
    addInt(*cmd, "--mib", opts->mib, 1, 65536, "Array size in MiB (default 1024)");
    cmd->add_option("--dir", opts->dir, "Folder for the temporary file (default: system temp)");
    cmd->callback([opts] { run(*opts); });
}

}  // namespace
PROREFF_BENCH(npy_load, setup);
}  // namespace proreff::app
