#pragma once
// The building-data folder in the Matterport3D layout:
//   DATA/scans.txt                                  one scan name per line
//   DATA/scenes_{train,val,test}.txt                split lists (same format; optional)
//   DATA/connectivity/<scan>_connectivity.json      navigation graph (required per scan)
//   DATA/<scan>/house_segmentations/<scan>.house    annotations (optional)
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace proreff {

/// Scan names, one per line, in file order. Blank lines and lines starting with '#' are skipped;
/// surrounding whitespace (and '\r') is trimmed. Throws DataError naming the file when it is
/// missing, a name holds whitespace or '/', or a name repeats.
std::vector<std::string> readScanList(const std::filesystem::path& file);

/// One name per line, written atomically. Throws DataError naming the file on an invalid name
/// (empty, whitespace, '/', starting with '#', repeated) or I/O failure.
void writeScanList(const std::filesystem::path& file, const std::vector<std::string>& scans);

struct DataFolder {
    std::filesystem::path root;
    std::vector<std::string> scans;                          ///< scans.txt order
    std::map<std::string, std::vector<std::string>> splits;  ///< "train"/"val"/"test" -> scans
};

/// Opens DATA: reads scans.txt and every scenes_<split>.txt present. Throws DataError when
/// scans.txt is missing, a listed scan lacks its connectivity file, or a split names a scan
/// that scans.txt does not list. Declares the folder whole as an input of the running verb
/// (core/io/output_policy.h): nothing in it is written but a verb's own outputs (extract's).
DataFolder openDataFolder(const std::filesystem::path& root);

/// Throws UsageError naming the folder and listing its scans when `scan` is not one of them.
void requireScan(const DataFolder& folder, const std::string& scan);

/// `scan` when given (requireScan'd), else the first scan of `split`; throws DataError naming the
/// split list when it lists none.
std::string scanOrFirstOfSplit(const DataFolder& folder, const std::string& split,
                               const std::string& scan);

/// Whether `root` looks like a data folder (holds scans.txt and a connectivity/ folder).
bool isDataFolder(const std::filesystem::path& root);

std::filesystem::path scanListPath(const std::filesystem::path& root);
std::filesystem::path splitListPath(const std::filesystem::path& root, const std::string& split);
std::filesystem::path connectivityPath(const std::filesystem::path& root, const std::string& scan);

}  // namespace proreff
