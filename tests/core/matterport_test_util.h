#pragma once
// Helpers shared by the Matterport format tests.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include "core/errors.h"

namespace proreff::testing {

/// A fresh folder under the system temp folder, removed when the object goes away.
class TempDir {
  public:
    TempDir() {
        static std::atomic<int> counter{0};
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() /
                ("proreff_mp_test_" + std::to_string(rd()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

/// Runs `f`, expects a DataError whose message contains every one of `parts`.
inline void expectDataError(const std::function<void()>& f,
                            std::initializer_list<std::string> parts) {
    try {
        f();
        ADD_FAILURE() << "no DataError thrown";
    } catch (const DataError& e) {
        const std::string what = e.what();
        for (const std::string& p : parts)
            EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    }
}

}  // namespace proreff::testing
