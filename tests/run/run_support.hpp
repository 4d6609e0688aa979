#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cellguard::test {

/// A fresh empty folder `name` of this process's own (test::scratchDir: removed when the process
/// ends, kept when a test failed or CELLGUARD_KEEP_TEST_FILES is set).
std::filesystem::path freshDir(const std::string& name);

/// Simulates `seconds` of a shipped scenario (open loop) into `dir` as a dataset; `clouds`
/// also writes clouds/NNNNNN.pcd. Returns dir.
std::filesystem::path simulateDataset(const std::string& scenario, double seconds,
                                      const std::filesystem::path& dir, bool clouds = false);

/// Lines of a text file.
std::vector<std::string> readLines(const std::filesystem::path& path);
/// Writes lines back, each ending in '\n'.
void writeLines(const std::filesystem::path& path, const std::vector<std::string>& lines);

}  // namespace cellguard::test
