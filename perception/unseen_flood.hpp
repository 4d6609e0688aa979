#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace cellguard::perception {

/// Part of step 7 ("unseen is not empty"): grows the marked cells through their 8-neighbours
/// that are open: not marked yet, without a height this frame (NaN) and observed while learning.
/// All arrays have one entry per cell of a width × height grid (row-major). `seeds` are marked
/// cells to grow from (it is emptied); every cell the flood marks is set to 1 in `marked` and
/// appended to `marked_cells`. `runs` is scratch, reused between calls.
void floodUnseen(int width, int height, const float* heights, const std::uint8_t* observed,
                 std::vector<int>& seeds, std::uint8_t* marked, std::vector<int>& marked_cells,
                 std::vector<std::pair<int, int>>& runs);

}  // namespace cellguard::perception
