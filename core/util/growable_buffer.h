#pragma once
// A growable array of trivially copyable values: malloc / realloc while small, from kMapBytes on
// an anonymous mapping grown with mremap, which moves its pages instead of copying them (glibc's
// realloc copies blocks below its adaptive mmap threshold, up to 32 MiB, and std::vector always
// allocates, copies and frees): the semantic map's per-cell embedding rows grow this way by
// megabytes every observation. Released mappings go back to core/util/mapping_pool.h for the
// next buffer (the next episode's map).
#include <sys/mman.h>
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#include "core/util/mapping_pool.h"

namespace proreff {

/// Copies are deep; a moved-from buffer is empty (data() nullptr).
template <class T>
class GrowableBuffer {
    static_assert(std::is_trivially_copyable_v<T>, "GrowableBuffer holds trivially copyable T");

  public:
    /// Buffers of at least this many bytes live in their own mapping.
    static constexpr std::size_t kMapBytes = std::size_t(1) << 20;

    GrowableBuffer() = default;
    ~GrowableBuffer() { release(); }
    GrowableBuffer(const GrowableBuffer& other) { append(other.data_, other.size_); }
    GrowableBuffer& operator=(const GrowableBuffer& other) {
        if (this != &other) {
            size_ = 0;
            append(other.data_, other.size_);
        }
        return *this;
    }
    GrowableBuffer(GrowableBuffer&& other) noexcept
        : data_(std::exchange(other.data_, nullptr)),
          size_(std::exchange(other.size_, 0)),
          capacity_(std::exchange(other.capacity_, 0)),
          mappedBytes_(std::exchange(other.mappedBytes_, 0)),
          mapped_(std::exchange(other.mapped_, false)) {}
    GrowableBuffer& operator=(GrowableBuffer&& other) noexcept {
        if (this != &other) {
            release();
            data_ = std::exchange(other.data_, nullptr);
            size_ = std::exchange(other.size_, 0);
            capacity_ = std::exchange(other.capacity_, 0);
            mappedBytes_ = std::exchange(other.mappedBytes_, 0);
            mapped_ = std::exchange(other.mapped_, false);
        }
        return *this;
    }

    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    bool empty() const { return size_ == 0; }
    /// Whether the values live in their own mapping (capacity of kMapBytes or more).
    bool mapped() const { return mapped_; }

    /// Appends n values (capacity at least doubles when it must grow). Throws std::bad_alloc;
    /// the buffer is unchanged then.
    void append(const T* values, std::size_t n) {
        if (n == 0) return;
        if (size_ + n > capacity_) grow(std::max(size_ + n, capacity_ * 2));
        std::memcpy(data_ + size_, values, n * sizeof(T));
        size_ += n;
    }

  private:
    void grow(std::size_t want) {
        std::size_t bytes = want * sizeof(T);
        if (bytes < kMapBytes && !mapped_) {
            void* grown = std::realloc(data_, bytes);
            if (!grown) throw std::bad_alloc();
            data_ = static_cast<T*>(grown);
            capacity_ = want;
            return;
        }
        void* grown = nullptr;
        std::size_t got = 0;
        if (mapped_) {
            // A kept mapping (an earlier map's, already faulted in) beats growing this one into
            // fresh pages; without one, mremap moves the pages instead of copying them.
            grown = mapping_pool::take(bytes, &got, /*keptOnly=*/true);
            if (grown) {
                std::memcpy(grown, data_, size_ * sizeof(T));
                mapping_pool::give(data_, mappedBytes_);
            } else {
                got = mapping_pool::roundToPages(bytes);
                grown = mremap(data_, mappedBytes_, got, MREMAP_MAYMOVE);
                if (grown == MAP_FAILED) grown = nullptr;
                if (grown) mapping_pool::adviseHugePages(grown, got);
            }
        } else {
            grown = mapping_pool::take(bytes, &got);
            if (grown) {
                if (size_) std::memcpy(grown, data_, size_ * sizeof(T));
                std::free(data_);
            }
        }
        if (!grown) throw std::bad_alloc();
        data_ = static_cast<T*>(grown);
        capacity_ = got / sizeof(T);
        mappedBytes_ = got;
        mapped_ = true;
    }

    void release() noexcept {
        if (mapped_)
            mapping_pool::give(data_, mappedBytes_);
        else
            std::free(data_);
    }

    T* data_ = nullptr;
    std::size_t size_ = 0, capacity_ = 0;
    std::size_t mappedBytes_ = 0;  ///< the mapping's size, when mapped_
    bool mapped_ = false;
};

}  // namespace proreff
