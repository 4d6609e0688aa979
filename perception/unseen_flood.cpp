#include "perception/unseen_flood.hpp"

#include <algorithm>

namespace cellguard::perception {

void floodUnseen(int width, int height, const float* heights, const std::uint8_t* observed,
                 std::vector<int>& seeds, std::uint8_t* marked, std::vector<int>& marked_cells,
                 std::vector<std::pair<int, int>>& runs) {
  // Run by run along the rows: a run is marked at once, and the rows beside it are scanned once
  // per run instead of each cell's neighbours once per cell.
  const int w = width;
  const auto open = [&](int n) {
    const size_t i = static_cast<size_t>(n);
    return !marked[i] && heights[i] != heights[i] && observed[i];
  };
  // Marks the open run through cell n of the row [row, row + w), queues it, returns its end.
  const auto fill = [&](int n, int row) {
    int l = n, r = n;
    while (l > row && open(l - 1)) --l;
    while (r + 1 < row + w && open(r + 1)) ++r;
    for (int k = l; k <= r; ++k) {
      marked[static_cast<size_t>(k)] = 1;
      marked_cells.push_back(k);
    }
    runs.push_back({l, r});
    return r;
  };
  runs.clear();
  for (const int c : seeds) runs.push_back({c, c});
  seeds.clear();
  while (!runs.empty()) {
    const auto [l, r] = runs.back();
    runs.pop_back();
    const int y = l / w;
    const int x0 = std::max(0, l - y * w - 1), x1 = std::min(w - 1, r - y * w + 1);
    for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny) {
      const int row = ny * w;
      for (int n = row + x0; n <= row + x1; ++n) {
        if (open(n)) n = fill(n, row);
      }
    }
  }
}

}  // namespace cellguard::perception
