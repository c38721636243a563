#pragma once
// A growable array of trivially copyable values kept with malloc / realloc. Growing a large one
// lets the C library move its pages (mremap) instead of copying them and touching fresh memory,
// which std::vector's allocate-copy-free growth must do: the semantic map's per-cell embedding
// rows grow this way by megabytes every observation.
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace proreff {

/// Copies are deep; a moved-from buffer is empty (data() nullptr).
template <class T>
class GrowableBuffer {
    static_assert(std::is_trivially_copyable_v<T>, "GrowableBuffer holds trivially copyable T");

  public:
    GrowableBuffer() = default;
    ~GrowableBuffer() { std::free(data_); }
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
          capacity_(std::exchange(other.capacity_, 0)) {}
    GrowableBuffer& operator=(GrowableBuffer&& other) noexcept {
        if (this != &other) {
            std::free(data_);
            data_ = std::exchange(other.data_, nullptr);
            size_ = std::exchange(other.size_, 0);
            capacity_ = std::exchange(other.capacity_, 0);
        }
        return *this;
    }

    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    bool empty() const { return size_ == 0; }

    /// Appends n values (capacity at least doubles when it must grow). Throws std::bad_alloc;
    /// the buffer is unchanged then.
    void append(const T* values, std::size_t n) {
        if (n == 0) return;
        if (size_ + n > capacity_) {
            const std::size_t want = std::max(size_ + n, capacity_ * 2);
            void* grown = std::realloc(data_, want * sizeof(T));
            if (!grown) throw std::bad_alloc();
            data_ = static_cast<T*>(grown);
            capacity_ = want;
        }
        std::memcpy(data_ + size_, values, n * sizeof(T));
        size_ += n;
    }

  private:
    T* data_ = nullptr;
    std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace proreff
