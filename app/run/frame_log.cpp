#include "app/run/frame_log.hpp"

#include <cmath>
#include <stdexcept>

namespace cellguard::run {

using perception::Reason;

FrameRecord recordOf(const perception::FrameResult& r) {
  FrameRecord f;
  f.index = r.frame;
  f.timestamp = r.timestamp;
  f.evaluated = r.evaluated;
  f.state = r.state;
  f.halt = r.evaluated ? !r.halt_reasons.empty() : !r.robotMayMove();
  for (Reason reason : r.halt_reasons) {
    if (reason == Reason::kIntrusion || reason == Reason::kUnseenIntrusion) f.intrusion = true;
    if (!f.reasons.empty()) f.reasons += ';';
    f.reasons += perception::toString(reason);
  }
  f.confirm = !r.confirm_requests.empty();
  f.clusters = static_cast<int>(r.clusters.size());
  f.changed_cells = r.changed_cells;
  f.danger_cells = r.danger_cells;
  f.blind_cells = r.blind_cells;
  f.model_cells_updated = r.model_cells_updated;
  f.min_distance = r.min_distance;
  f.joint_skew = r.joint_skew;
  f.times = r.times;
  return f;
}

FrameLog::FrameLog(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path.string() + ": cannot write");
  std::fputs(
      "index,timestamp,skipped,evaluated,state,decision,reasons,clusters,changed_cells,danger_"
      "cells,"
      "blind_cells,"
      "model_cells_updated,min_distance_m,joint_skew_s,admit_us,zones_us,deproject_us,"
      "self_filter_rasterise_us,compare_us,cluster_us,decide_us,model_update_us,distance_us,"
      "total_us,latency_ms\n",
      file_);
}

FrameLog::~FrameLog() {
  if (file_) std::fclose(file_);
}

void FrameLog::write(const FrameRecord& f) {
  const char* decision = !f.evaluated ? "none" : f.halt ? "halt" : f.confirm ? "confirm" : "clear";
  char distance[32] = "";
  if (std::isfinite(f.min_distance))
    std::snprintf(distance, sizeof(distance), "%.4f", f.min_distance);
  const perception::StepTimes& t = f.times;
  char latency[32] = "";
  if (std::isfinite(f.latency_ms)) std::snprintf(latency, sizeof(latency), "%.3f", f.latency_ms);
  const int n = std::fprintf(
      file_,
      "%llu,%.6f,%d,%d,%s,%s,%s,%d,%d,%d,%d,%d,%s,%.4f,%.1f,%.1f,%.1f,%.1f,%.1f,%."
      "1f,%.1f,%.1f,%.1f,%.1f,%s\n",
      static_cast<unsigned long long>(f.index), f.timestamp, f.skipped ? 1 : 0, f.evaluated ? 1 : 0,
      perception::toString(f.state), f.skipped ? "skipped" : decision, f.reasons.c_str(),
      f.clusters, f.changed_cells, f.danger_cells, f.blind_cells, f.model_cells_updated, distance,
      f.joint_skew, t.admit, t.zones, t.deproject, t.self_filter_rasterise, t.compare, t.cluster,
      t.decide, t.model_update, t.distance, t.total, latency);
  if (n < 0) throw std::runtime_error(path_.string() + ": write failed");
}

}  // namespace cellguard::run
