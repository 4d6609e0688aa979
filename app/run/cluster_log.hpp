#pragma once

#include <cstdio>
#include <filesystem>

#include "perception/monitor.hpp"

namespace cellguard::run {

/// clusters.csv: one row per surviving change cluster of every evaluated frame, to audit why a
/// frame halted (where the cluster was, how big, how far it rose above the model, what it met).
/// Columns: frame, timestamp, cluster, size (cells), danger_cells (cells in Z_d), centroid_x_m,
/// centroid_y_m (robot frame), top_m (highest point, robot frame z), max_rise_m (largest
/// I − I_S), in_danger, unseen_danger, robot_zone_only, press, still (0/1).
class ClusterLog {
 public:
  /// Throws std::runtime_error naming the file when it cannot be written.
  explicit ClusterLog(const std::filesystem::path& path);
  ~ClusterLog();
  ClusterLog(const ClusterLog&) = delete;
  ClusterLog& operator=(const ClusterLog&) = delete;

  void write(const perception::FrameResult& result);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace cellguard::run
