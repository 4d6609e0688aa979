#pragma once

#include <cstddef>
#include <string>

namespace cellguard::dataset {

/// What a PCD file's header (PCD v0.7: FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS, DATA)
/// declares.
struct PcdHeader {
  long width = 0;
  long height = 1;
  std::size_t point_bytes = 0;  ///< Σ SIZE × COUNT
  std::string data;             ///< ascii, binary or binary_compressed
};

/// Checks a PCD file's bytes before PCL reads them: PCL's reader trusts the header and crashes
/// (reads past the end of the mapped file) on an empty file, a truncated binary body,
/// binary_compressed sizes that do not fit, a float field (TYPE F) whose SIZE is not 4 or 8, a
/// header line of blanks only (where PCL stops reading the header), or a body whose first line
/// reads as a header line (PCL reads on past DATA while lines start with a keyword); TYPE is
/// required, one of F, I or U per field. Returns "" when the header is consistent
/// and the body holds what it declares, else the reason. Never throws.
std::string checkPcd(const std::string& bytes, PcdHeader& header);

}  // namespace cellguard::dataset
