#pragma once
// A fresh temporary directory per test, removed with everything in it at the end of its scope:
// no test depends on leftovers of an earlier run.

#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp (POSIX)

#include <filesystem>
#include <string>
#include <system_error>

namespace seaway::test_support {

class TempDir {
 public:
  // Creates <system temp dir>/<prefix>-XXXXXX with a unique suffix.
  explicit TempDir(const std::string& prefix = "seaway-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    const char* made = mkdtemp(pattern.data());
    if (made == nullptr) {
      ADD_FAILURE() << "cannot create a temporary directory " << pattern;
      return;
    }
    path_ = made;
  }
  ~TempDir() {
    if (path_.empty()) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the directory (not created).
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace seaway::test_support
