#include "app/sim/truth_csv.hpp"

#include <cmath>

namespace cellguard::sim {

const char* truthCsvHeader() {
  return "frame,timestamp,person_present,person_in_danger,danger_overlap_cells,"
         "min_distance_xy_m,person_visible_cells,robot_moving,carried_object,"
         "buttons_pressed,fault\n";
}

bool writeTruthRow(std::FILE* file, const FrameTruth& t, std::uint64_t frame, double timestamp) {
  char distance[32] = "";
  if (std::isfinite(t.min_distance_xy_m))
    std::snprintf(distance, sizeof(distance), "%.4f", t.min_distance_xy_m);
  return std::fprintf(file, "%llu,%.6f,%d,%d,%d,%s,%d,%d,%s,%s,%s\n",
                      static_cast<unsigned long long>(frame), timestamp, t.person_present ? 1 : 0,
                      t.person_in_danger ? 1 : 0, t.danger_overlap_cells, distance,
                      t.person_visible_cells, t.robot_moving ? 1 : 0, t.carried_object.c_str(),
                      t.buttons_pressed.c_str(), t.fault.c_str()) > 0;
}

}  // namespace cellguard::sim
