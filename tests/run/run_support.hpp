#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cellguard::test {

/// A fresh empty folder under the system temp dir, unique to this process and `name`; all of
/// them are removed when the process ends (set CELLGUARD_KEEP_TEST_FILES to keep them).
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
