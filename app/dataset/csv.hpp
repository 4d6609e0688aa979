#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace cellguard::dataset {

/// The fields of one CSV line (no quoting: cellguard's files never quote).
std::vector<std::string> splitCsv(const std::string& line);
/// A finite number that fills the whole field.
bool toDouble(const std::string& s, double& v);
/// A non-negative integer that fills the whole field.
bool toIndex(const std::string& s, std::uint64_t& v);
/// "file:line: ", the prefix of every message about a line.
std::string where(const std::filesystem::path& file, int line);
/// Reads a CSV file: checks that the header starts with `header`, then returns the non-empty
/// rows with their line numbers, without line endings. Throws InputError when the file cannot be
/// opened or the header differs.
std::vector<std::pair<int, std::string>> csvRows(const std::filesystem::path& path,
                                                 const std::string& header);

}  // namespace cellguard::dataset
