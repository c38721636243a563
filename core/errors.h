#pragma once
// Error types shared by every loader. A DataError always names the file and what is wrong with it.
#include <stdexcept>
#include <string>

namespace proreff {

/// Bad or missing input data. what() reads "<path>: <problem>".
class DataError : public std::runtime_error {
  public:
    DataError(const std::string& path, const std::string& problem)
        : std::runtime_error(path + ": " + problem), path_(path), problem_(problem) {}
    const std::string& path() const { return path_; }
    const std::string& problem() const { return problem_; }

  private:
    std::string path_;
    std::string problem_;
};

/// A wrong argument from the user (unknown name, bad flag value). what() says what was expected.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace proreff
