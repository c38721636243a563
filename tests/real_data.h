#pragma once
// Where the tests find the real Matterport3D navigation graphs: the folder named by the
// environment variable PROREFF_REAL_DATA, else the build's default (../shared/data beside the
// checkout). A test that needs them starts with PROREFF_REQUIRE_REAL_DATA(), which skips it, with
// the reason, on a clone that has no such folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace proreff::test {

inline std::filesystem::path realDataDir() {
    if (const char* env = std::getenv("PROREFF_REAL_DATA"); env && *env) return env;
    return PROREFF_SHARED_DATA;
}

inline bool realDataAvailable() {
    return std::filesystem::is_directory(realDataDir() / "matterport_connectivity");
}

}  // namespace proreff::test

#define PROREFF_REQUIRE_REAL_DATA()                                          \
    do {                                                                     \
        if (!::proreff::test::realDataAvailable())                           \
            GTEST_SKIP() << "the real Matterport3D graphs are not in "       \
                         << ::proreff::test::realDataDir()                   \
                         << " (set PROREFF_REAL_DATA to the folder holding " \
                            "matterport_connectivity/)";                     \
    } while (0)
