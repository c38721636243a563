#include "core/util/mapping_pool.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>

#include <mutex>
#include <vector>

namespace proreff::mapping_pool {
namespace {

struct Kept {
    void* mapping;
    std::size_t bytes;
};

std::mutex& poolMutex() {
    static std::mutex m;
    return m;
}

std::vector<Kept>& pool() {
    static std::vector<Kept> kept;
    return kept;
}

std::size_t& held() {
    static std::size_t bytes = 0;
    return bytes;
}

}  // namespace

std::size_t keepBytes() {
    static const std::size_t bytes = [] {
        const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
        const std::size_t physical =
            pages > 0 && page > 0 ? std::size_t(pages) * std::size_t(page) : std::size_t(0);
        return std::min(std::size_t(8) << 30, physical / 4);
    }();
    return bytes;
}

void adviseHugePages(void* mapping, std::size_t bytes) noexcept {
    if (bytes >= kHugePageBytes) madvise(mapping, bytes, MADV_HUGEPAGE);
}

void* take(std::size_t bytes, std::size_t* got, bool keptOnly) {
    bytes = roundToPages(bytes);
    {
        std::lock_guard lock(poolMutex());
        auto& kept = pool();
        std::size_t best = kept.size();
        for (std::size_t i = 0; i < kept.size(); ++i)
            if (kept[i].bytes >= bytes && kept[i].bytes <= 4 * bytes &&
                (best == kept.size() || kept[i].bytes < kept[best].bytes))
                best = i;
        if (best < kept.size()) {
            const Kept k = kept[best];
            kept.erase(kept.begin() + std::ptrdiff_t(best));
            held() -= k.bytes;
            *got = k.bytes;
            return k.mapping;
        }
    }
    if (keptOnly) return nullptr;
    void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) return nullptr;
    adviseHugePages(m, bytes);
    *got = bytes;
    return m;
}

void give(void* mapping, std::size_t bytes) noexcept {
    if (!mapping) return;
    {
        std::lock_guard lock(poolMutex());
        if (held() + bytes <= keepBytes()) {
            try {
                pool().push_back({mapping, bytes});
                held() += bytes;
                return;
            } catch (...) {  // no memory for the list: unmap instead
            }
        }
    }
    munmap(mapping, bytes);
}

std::size_t keptBytes() {
    std::lock_guard lock(poolMutex());
    return held();
}

}  // namespace proreff::mapping_pool
