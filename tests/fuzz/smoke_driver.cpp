// A stand-alone driver for the libFuzzer targets in this folder, so that every CTest run fuzzes
// each parser for a few seconds with the ordinary compiler (no clang, no coverage feedback):
// random mutations (byte flips, insertions of dictionary tokens, truncations, duplicated and
// spliced ranges) of the seed corpus, each fed to LLVMFuzzerTestOneInput. A target signals a
// broken promise by aborting (the test fails); an exception escaping it is reported with the
// input, which is written to smoke-failure-<target>.bin in the working directory.
//
//   <target>_smoke CORPUS_DIR [DICT] [SECONDS=20] [SEED=1]   (PROREFF_FUZZ_SECONDS overrides)
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

Bytes readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), {});
}

/// Tokens of a libFuzzer dictionary: the quoted part of each line, with \xNN, \\ and \" escapes.
std::vector<Bytes> readDictionary(const fs::path& p) {
    std::vector<Bytes> tokens;
    std::ifstream in(p);
    for (std::string line; std::getline(in, line);) {
        const size_t open = line.find('"'), close = line.rfind('"');
        if (line.empty() || line[0] == '#' || open == std::string::npos || close <= open) continue;
        Bytes t;
        for (size_t i = open + 1; i < close; ++i) {
            if (line[i] == '\\' && i + 1 < close) {
                if (line[i + 1] == 'x' && i + 3 < close) {
                    t.push_back(uint8_t(std::stoi(line.substr(i + 2, 2), nullptr, 16)));
                    i += 3;
                } else {
                    t.push_back(uint8_t(line[++i]));
                }
            } else {
                t.push_back(uint8_t(line[i]));
            }
        }
        if (!t.empty()) tokens.push_back(std::move(t));
    }
    return tokens;
}

class Mutator {
  public:
    Mutator(std::vector<Bytes> corpus, std::vector<Bytes> dict, uint64_t seed)
        : corpus_(std::move(corpus)), dict_(std::move(dict)), rng_(seed) {}

    Bytes next() {
        Bytes b = corpus_[pick(corpus_.size())];
        const int edits = 1 + int(pick(6));
        for (int e = 0; e < edits; ++e) mutate(b);
        if (b.size() > kMaxLen) b.resize(kMaxLen);
        return b;
    }

  private:
    static constexpr size_t kMaxLen = 1 << 16;

    size_t pick(size_t n) {
        return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_);
    }

    void mutate(Bytes& b) {
        switch (pick(7)) {
            case 0:  // flip a bit
                if (!b.empty()) b[pick(b.size())] ^= uint8_t(1u << pick(8));
                break;
            case 1:  // a random byte, often a boundary value
                if (!b.empty()) {
                    static const uint8_t special[] = {0, 1, 0x7f, 0x80, 0xff, '-', '9', '"', '\n'};
                    b[pick(b.size())] =
                        pick(2) ? special[pick(sizeof special)] : uint8_t(pick(256));
                }
                break;
            case 2:  // insert a dictionary token
                if (!dict_.empty()) {
                    const Bytes& t = dict_[pick(dict_.size())];
                    b.insert(b.begin() + long(pick(b.size() + 1)), t.begin(), t.end());
                }
                break;
            case 3:  // truncate
                b.resize(pick(b.size() + 1));
                break;
            case 4: {  // erase a range
                if (b.empty()) break;
                const size_t at = pick(b.size()), n = 1 + pick(std::min<size_t>(16, b.size() - at));
                b.erase(b.begin() + long(at), b.begin() + long(at + n));
                break;
            }
            case 5: {  // duplicate a range
                if (b.empty()) break;
                const size_t at = pick(b.size()), n = 1 + pick(std::min<size_t>(64, b.size() - at));
                const Bytes chunk(b.begin() + long(at), b.begin() + long(at + n));
                b.insert(b.begin() + long(pick(b.size() + 1)), chunk.begin(), chunk.end());
                break;
            }
            default: {  // splice with another seed
                const Bytes& o = corpus_[pick(corpus_.size())];
                const size_t cut = pick(b.size() + 1), from = pick(o.size() + 1);
                b.resize(cut);
                b.insert(b.end(), o.begin() + long(from), o.end());
                break;
            }
        }
    }

    std::vector<Bytes> corpus_, dict_;
    std::mt19937_64 rng_;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR [DICT] [SECONDS] [SEED]\n", argv[0]);
        return 2;
    }
    const std::string target = fs::path(argv[0]).filename().string();
    std::vector<Bytes> corpus;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(argv[1], ec))
        if (e.is_regular_file()) corpus.push_back(readAll(e.path()));
    if (corpus.empty()) {
        std::fprintf(stderr, "%s: no seed files in %s\n", target.c_str(), argv[1]);
        return 2;
    }
    const std::vector<Bytes> dict =
        argc > 2 && std::string(argv[2]) != "-" ? readDictionary(argv[2]) : std::vector<Bytes>{};
    std::string secondsText = argc > 3 ? argv[3] : "20";
    if (const char* env = std::getenv("PROREFF_FUZZ_SECONDS")) secondsText = env;
    char* end = nullptr;
    const double seconds = std::strtod(secondsText.c_str(), &end);
    if (end == secondsText.c_str() || *end != '\0' || !(seconds > 0)) {
        std::fprintf(stderr, "%s: '%s' is not a positive number of seconds\n", target.c_str(),
                     secondsText.c_str());
        return 2;
    }
    const uint64_t seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1;

    size_t runs = 0;
    const auto fail = [&](const Bytes& input, const char* what) {
        const std::string file = "smoke-failure-" + target + ".bin";
        std::ofstream(file, std::ios::binary)
            .write(reinterpret_cast<const char*>(input.data()), long(input.size()));
        std::fprintf(stderr, "%s: an exception escaped the target after %zu runs: %s (input: %s)\n",
                     target.c_str(), runs, what, file.c_str());
        return 1;
    };
    const auto run = [&](const Bytes& input) -> int {
        try {
            LLVMFuzzerTestOneInput(input.data(), input.size());
        } catch (const std::exception& e) {
            return fail(input, e.what());
        } catch (...) {
            return fail(input, "not a std::exception");
        }
        return 0;
    };
    for (const Bytes& b : corpus)
        if (run(b)) return 1;
    Mutator mutator(corpus, dict, seed);
    const auto stop = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < stop) {
        if (run(mutator.next())) return 1;
        ++runs;
    }
    std::printf("%s: %zu mutated inputs from %zu seeds in %.0f s, no broken promise\n",
                target.c_str(), runs, corpus.size(), seconds);
    return 0;
}
