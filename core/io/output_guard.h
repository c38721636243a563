#pragma once
// Outputs that would destroy inputs are refused before anything is written. An output is refused
// when it resolves (symbolic links and ".." followed) to one of the input files, when it is an
// input folder or a folder above an input, or when it is an existing file inside an input tree
// (a folder every file of which is input, e.g. a data folder): writing new files into such a
// tree is fine, replacing its files is not.
#include <filesystem>
#include <string>
#include <vector>

namespace proreff {

struct GuardedInputs {
    std::vector<std::filesystem::path> files;  ///< input files (absent ones are ignored)
    std::vector<std::filesystem::path> trees;  ///< input folders
};

/// Throws UsageError "<flag> <out> would overwrite <what> <input>" naming the option, the output
/// and the input it would destroy.
void refuseOverwritingInputs(const std::filesystem::path& out, const std::string& flag,
                             const GuardedInputs& inputs);

}  // namespace proreff
