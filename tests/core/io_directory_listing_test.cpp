// listDirectory: what the studio's file dialog shows of a folder.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/io/directory_listing.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const std::vector<DirectoryEntry>& entries) {
    std::vector<std::string> out;
    for (const DirectoryEntry& e : entries) out.push_back(e.name + (e.directory ? "/" : ""));
    return out;
}

}  // namespace

TEST(DirectoryListing, FoldersFirstThenMatchingFilesSortedWithoutHiddenOnes) {
    const fs::path dir =
        fs::temp_directory_path() / ("proreff_listing_" + std::to_string(getpid()));
    fs::remove_all(dir);
    for (const char* d : {"zeta", "alpha", ".hidden_dir"}) fs::create_directories(dir / d);
    for (const char* f : {"b.safetensors", "a.safetensors", "notes.txt", ".hidden.safetensors"})
        std::ofstream(dir / f) << "12345";
    EXPECT_EQ(names(listDirectory(dir)),
              (std::vector<std::string>{"alpha/", "zeta/", "a.safetensors", "b.safetensors",
                                        "notes.txt"}));
    const auto fields = listDirectory(dir, {".safetensors"});
    EXPECT_EQ(names(fields),
              (std::vector<std::string>{"alpha/", "zeta/", "a.safetensors", "b.safetensors"}));
    EXPECT_EQ(fields[2].bytes, 5u);
    EXPECT_TRUE(names(listDirectory(dir / "alpha")).empty());

    try {
        listDirectory(dir / "missing");
        FAIL() << "a missing folder must throw";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), (dir / "missing").string());
        EXPECT_EQ(e.problem(), "no such folder");
    }
    EXPECT_THROW(listDirectory(dir / "notes.txt"), DataError);
    fs::remove_all(dir);
}
