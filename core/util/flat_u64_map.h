#pragma once
// A hash map from 64-bit keys to small trivially copyable values in one flat array (open
// addressing, linear probing, at most half full): a lookup touches one or two cache lines where a
// node-based std::unordered_map chases a pointer per node. The semantic map's voxel index holds a
// million keys and is probed once per observed point. Keys must not be kEmptyKey (2^64 - 1).
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace proreff {

template <class V>
class FlatU64Map {
    static_assert(std::is_trivially_copyable_v<V>, "FlatU64Map holds trivially copyable values");

  public:
    static constexpr uint64_t kEmptyKey = ~uint64_t(0);

    size_t size() const { return size_; }
    /// Bytes held by the table.
    size_t memoryBytes() const { return slots_.capacity() * sizeof(Slot); }

    /// The value of `key`, or null when absent. Valid until the next insert.
    const V* find(uint64_t key) const {
        if (slots_.empty()) return nullptr;
        for (size_t i = indexOf(key);; i = (i + 1) & mask_) {
            const Slot& s = slots_[i];
            if (s.key == key) return &s.value;
            if (s.key == kEmptyKey) return nullptr;
        }
    }

    /// Asks the CPU to fetch the cache line a lookup of `key` starts at (a hint: a loop of
    /// lookups issues it some keys ahead, so the misses overlap).
    void prefetch(uint64_t key) const {
        if (!slots_.empty()) __builtin_prefetch(&slots_[indexOf(key)]);
    }

    /// Inserts (key, value) when the key is absent; keeps the old value otherwise. True when it
    /// inserted.
    bool insert(uint64_t key, const V& value) {
        if (2 * (size_ + 1) > slots_.size()) grow();
        for (size_t i = indexOf(key);; i = (i + 1) & mask_) {
            Slot& s = slots_[i];
            if (s.key == key) return false;
            if (s.key == kEmptyKey) {
                s.key = key;
                s.value = value;
                ++size_;
                return true;
            }
        }
    }

  private:
    struct Slot {
        uint64_t key = kEmptyKey;
        V value{};
    };

    size_t indexOf(uint64_t key) const {
        // The splitmix64 finaliser: neighbouring voxel keys land far apart.
        key ^= key >> 30;
        key *= 0xbf58476d1ce4e5b9ULL;
        key ^= key >> 27;
        key *= 0x94d049bb133111ebULL;
        key ^= key >> 31;
        return size_t(key) & mask_;
    }

    void grow() {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(old.empty() ? 64 : 2 * old.size(), Slot{});
        mask_ = slots_.size() - 1;
        size_ = 0;
        for (const Slot& s : old)
            if (s.key != kEmptyKey) insert(s.key, s.value);
    }

    std::vector<Slot> slots_;
    size_t mask_ = 0, size_ = 0;
};

}  // namespace proreff
