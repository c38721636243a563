#pragma once
// Rng: a small deterministic random generator (SplitMix64) whose streams are identical on every
// platform and standard library, so a SynthHouse seed always gives the same building and a
// clustering or search seed the same result. In core/util so that clustering and search need not
// include core/synthhouse/.
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace proreff {

/// SplitMix64 finaliser: a well-mixed 64-bit hash of x.
inline uint64_t mix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/// 64-bit FNV-1a of `text`, continued from `basis` (hashes chain): the same on every platform
/// and standard library, unlike std::hash (seeds of the bootstrap, the stand-ins' streams).
inline uint64_t hashText(std::string_view text, uint64_t basis = 0xCBF29CE484222325ull) {
    uint64_t h = basis;
    for (unsigned char ch : text) {
        h ^= ch;
        h *= 0x100000001B3ull;
    }
    return h;
}

class Rng {
  public:
    explicit Rng(uint64_t seed) : state_(mix64(seed ^ 0x5EED5EED5EEDull)) {}

    uint64_t next() {
        state_ += 0x9E3779B97F4A7C15ull;
        uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    /// Uniform in [a, b).
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    /// Uniform integer in [a, b] (inclusive); a when b < a.
    int uniformInt(int a, int b) {
        if (b <= a) return a;
        return a + static_cast<int>(next() % static_cast<uint64_t>(b - a + 1));
    }
    /// True with probability p.
    bool chance(double p) { return uniform() < p; }
    /// Normal deviate (Box-Muller).
    double normal(double mean, double sd) {
        const double u1 = 1.0 - uniform(), u2 = uniform();
        return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
    /// An independent generator for a named sub-stream.
    Rng fork(uint64_t salt) { return Rng(next() ^ mix64(salt)); }

    /// Index drawn with probability proportional to weights (all >= 0); 0 when all are zero.
    size_t weighted(const std::vector<double>& w) {
        double total = 0;
        for (double x : w) total += x;
        if (total <= 0) return 0;
        double r = uniform() * total;
        for (size_t i = 0; i < w.size(); ++i) {
            if (r < w[i]) return i;
            r -= w[i];
        }
        return w.size() - 1;
    }
    template <class T>
    void shuffle(std::vector<T>& v) {
        for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[next() % i]);
    }

  private:
    uint64_t state_;
};

}  // namespace proreff
