#pragma once
// Anonymous read-write mappings kept for reuse once their buffer is done (GrowableBuffer's large
// rows, core/util/growable_buffer.h). A search builds a fresh semantic map every episode: without
// the pool each episode's rows were new mappings whose every page faulted and was cleared again
// (1,800 paper-preset episodes: 23 s of system time with the C library's heap, 123 s with a new
// mapping per buffer, 21 s with this pool). A kept mapping is already faulted in; its contents
// are whatever its last user left. Thread-safe.
#include <cstddef>

namespace proreff::mapping_pool {

/// At most this many bytes of released mappings are kept (the rest are unmapped): a quarter of
/// the machine's memory, at most 8 GiB.
std::size_t keepBytes();

/// `bytes` rounded up to whole 4 KiB pages, the size every mapping here has.
constexpr std::size_t roundToPages(std::size_t bytes) {
    return (bytes + 4095) / 4096 * 4096;
}

/// A mapping of at least `bytes` (rounded up to whole pages): the smallest kept one that is large
/// enough and at most 4x as large, else (unless keptOnly) a new one. Its size goes to *got.
/// Returns nullptr when the system has no memory for it, or keptOnly and none is kept.
void* take(std::size_t bytes, std::size_t* got, bool keptOnly = false);

/// Mappings of at least this size get transparent-huge-page advice (one fault and one clear per
/// 2 MiB); smaller ones would waste up to half a huge page each, memory the page cache of the
/// feature clouds needs (with advice on every mapping, a search read twice as much from disk).
constexpr std::size_t kHugePageBytes = std::size_t(4) << 20;

/// The advice above for a mapping of `bytes` (nothing below kHugePageBytes). Errors ignored.
void adviseHugePages(void* mapping, std::size_t bytes) noexcept;

/// Hands a mapping of `bytes` (from take, or grown by mremap since) back: kept while the pool
/// holds under keepBytes(), else unmapped.
void give(void* mapping, std::size_t bytes) noexcept;

/// Bytes held by the pool now (for tests).
std::size_t keptBytes();

}  // namespace proreff::mapping_pool
