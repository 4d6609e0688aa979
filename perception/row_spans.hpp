#pragma once

#include <utility>
#include <vector>

namespace cellguard::perception {

/// Per image row, the pixels [first, last] that are looked at; {0, -1} for none.
using RowSpans = std::vector<std::pair<int, int>>;

}  // namespace cellguard::perception
