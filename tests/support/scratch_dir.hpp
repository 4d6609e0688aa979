#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace cellguard::test {

namespace detail {

/// This process's scratch root, `$TMPDIR/cellguard_test_<pid>`. ctest runs each test in its own
/// process and two at a time, so a folder named by the test alone would be shared (and emptied)
/// by a test of another process. The root is removed when the process ends, unless a test
/// failed (its files are then kept, and the path printed, for a look) or
/// CELLGUARD_KEEP_TEST_FILES is set.
struct ScratchRoot {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cellguard_test_" + std::to_string(::getpid()));
  ~ScratchRoot() {
    const ::testing::UnitTest* tests = ::testing::UnitTest::GetInstance();
    if (tests != nullptr && tests->failed_test_count() > 0) {
      std::fprintf(stderr, "test files kept in %s\n", path.c_str());
      return;
    }
    if (std::getenv("CELLGUARD_KEEP_TEST_FILES") != nullptr) return;
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

inline const std::filesystem::path& scratchRoot() {
  static const ScratchRoot root;
  return root.path;
}

}  // namespace detail

/// An empty folder `name` of this process's own: whatever an earlier call left there is removed.
/// Throws std::filesystem::filesystem_error when it cannot be made.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir = detail::scratchRoot() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A path `name` in this process's scratch root (the root is made; the file is not, and any
/// earlier one of that name is removed).
inline std::filesystem::path scratchFile(const std::string& name) {
  std::filesystem::create_directories(detail::scratchRoot());
  const std::filesystem::path path = detail::scratchRoot() / name;
  std::filesystem::remove_all(path);
  return path;
}

}  // namespace cellguard::test
