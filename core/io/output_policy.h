#pragma once
// One output policy for the running verb (or the studio): it knows the verb's inputs (the files
// its readers opened, the folders it declared, a data folder whole) and its outputs (the paths its
// options name), and every writer of core/io asks it before creating, replacing or removing
// anything. A write that would land on an input, or inside an input folder and outside the verb's
// own outputs, is refused. The policy is armed by an OutputPolicyScope (one per verb: the
// command line arms it before parsing); unarmed, it records and refuses nothing.
//
// Writers: AtomicFileWriter (core/io/atomic_file.h: temporary file in the same folder, fsync,
// rename), DurableLineWriter (core/io/json_lines.h: append + fsync), FileLock, and the folder
// swap below. No other code writes files (tests/core/output_writers_test.cpp greps for it).
#include <filesystem>
#include <string>

namespace proreff {

/// Arms the process's policy for its lifetime, starting empty; the previous state comes back
/// when it ends (scopes nest, e.g. a test inside a test).
class OutputPolicyScope {
  public:
    OutputPolicyScope();
    ~OutputPolicyScope();
    OutputPolicyScope(const OutputPolicyScope&) = delete;
    OutputPolicyScope& operator=(const OutputPolicyScope&) = delete;
};

/// Whether an OutputPolicyScope is alive.
bool outputPolicyArmed();

/// Declares a file the verb reads. `what` names it in messages ("the model", "the script").
/// Throws UsageError when an output claimed earlier is this file or a folder holding it.
void declareInputFile(const std::filesystem::path& file, const std::string& what = "an input");
/// Declares a folder the verb reads as a whole ("the data folder"): nothing inside it may be
/// written except inside an output declared with declareOwnedOutput. Throws UsageError when an
/// output claimed earlier lies inside it or holds it. openDataFolder declares its folder.
void declareInputTree(const std::filesystem::path& dir, const std::string& what);

/// Records a file that a reader of core/io opened, unless it lies inside one of the verb's
/// outputs (a resume reads back what it wrote) or inside an input folder already declared.
void noteRead(const std::filesystem::path& file);

/// Checks an output path an option names, before anything is written, and makes it one of the
/// verb's outputs (a file, or a folder the verb fills). Throws UsageError "<flag> <out> would
/// overwrite ..." when it is an input, a folder holding an input, inside an input folder, inside
/// any data folder (scans.txt + connectivity/, read or not), or another option's output.
void claimOutput(const std::filesystem::path& out, const std::string& flag);
/// An output the verb owns inside one of its input folders (extract's features/ in the data
/// folder, a human study's sessions): writes there are allowed. Throws UsageError when an input
/// file lies inside it.
void declareOwnedOutput(const std::filesystem::path& out);

/// Throws DataError naming `file` when writing (creating, replacing or removing) it would touch
/// an input. Every writer calls it before it creates its temporary file.
void checkWrite(const std::filesystem::path& file);
/// The same for a whole folder about to be replaced or removed: refused when it is, holds or
/// lies inside an input (outside the verb's outputs).
void checkWriteTree(const std::filesystem::path& dir);

/// Removes a file the verb wrote (checkWrite first). Missing is fine. Throws DataError.
void removeOutputFile(const std::filesystem::path& file);

/// Moves the complete folder `staging` into place as `dir` (checkWriteTree on both), keeping the
/// previous `dir` as "<dir>.old" until the new one is in place, so a kill leaves either one
/// complete folder (see recoverSwappedTree). Syncs the file system first (the staged files were
/// written without a per-file fsync). Throws DataError naming `dir`.
void swapTreeIntoPlace(const std::filesystem::path& staging, const std::filesystem::path& dir);
/// A kill between swapTreeIntoPlace's two renames leaves `dir` missing and the previous folder
/// in "<dir>.old": moves it back. True when it did. Throws DataError naming `dir`.
bool recoverSwappedTree(const std::filesystem::path& dir);

/// Removes "<file>.tmp-<pid>-<n>" files beside `file` whose process is gone (a writer killed
/// before its rename). Each folder is swept once per process. Never throws.
void removeStaleTemporaries(const std::filesystem::path& file);

}  // namespace proreff
