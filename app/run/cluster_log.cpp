#include "app/run/cluster_log.hpp"

#include <stdexcept>

namespace cellguard::run {

ClusterLog::ClusterLog(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path.string() + ": cannot write");
  std::fputs(
      "frame,timestamp,cluster,size,danger_cells,centroid_x_m,centroid_y_m,top_m,max_rise_m,"
      "in_danger,unseen_danger,robot_zone_only,press,still\n",
      file_);
}

ClusterLog::~ClusterLog() {
  if (file_) std::fclose(file_);
}

void ClusterLog::write(const perception::FrameResult& r) {
  for (size_t k = 0; k < r.clusters.size(); ++k) {
    const perception::ClusterSummary& c = r.clusters[k];
    const int n = std::fprintf(file_, "%llu,%.6f,%zu,%d,%d,%.3f,%.3f,%.3f,%.3f,%d,%d,%d,%d,%d\n",
                               static_cast<unsigned long long>(r.frame), r.timestamp, k, c.size,
                               c.danger_cells, c.centroid_x, c.centroid_y, c.top, c.max_rise,
                               c.in_danger ? 1 : 0, c.unseen_danger ? 1 : 0,
                               c.robot_zone_only ? 1 : 0, c.press ? 1 : 0, c.still ? 1 : 0);
    if (n < 0) throw std::runtime_error(path_.string() + ": write failed");
  }
}

}  // namespace cellguard::run
