#pragma once

// The CSV readers' harnesses share this check of the contract for bad input: an InputError whose
// message names the file (and, for a bad row, the line), nothing else.

#include <cstdlib>
#include <string>

#include "app/dataset/dataset_reader.hpp"

namespace cellguard::fuzz {

inline void checkNamesFile(const std::string& message, const std::filesystem::path& file) {
  if (message.find(file.string()) == std::string::npos) std::abort();
}

inline void checkIssues(const std::vector<dataset::InputIssue>& issues,
                        const std::filesystem::path& file) {
  for (const auto& issue : issues) checkNamesFile(issue.message, file);
}

}  // namespace cellguard::fuzz
