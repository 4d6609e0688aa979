#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "config/cell_config.hpp"
#include "config/dataset_info.hpp"
#include "geometry/camera.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::dataset {

/// The dataset writers' failure: throws std::runtime_error "PATH: cannot write" unless `ok`.
void checkWritten(bool ok, const std::filesystem::path& path);

/// What to write besides the depth images and CSV files.
struct DatasetWriterOptions {
  bool clouds = false;      ///< clouds/NNNNNN.pcd (organized, camera frame, metres, NaN invalid)
  int png_compression = 1;  ///< zlib level 0..9 of the PNGs; low is fast
};

/// Writes a dataset in the layout `cellguard process` reads (docs/simulator.md): depth/NNNNNN.png
/// (16-bit mm), optional clouds/NNNNNN.pcd, frames.csv (index,timestamp), joints.csv
/// (timestamp,q1..q6,gripper,carried_object), cell.yaml (the resolved cell) and, on finish(),
/// dataset.yaml. Timestamps are written to the microsecond and joint angles to 1e-6 rad: a
/// caller that must reproduce its own inputs exactly from the files rounds them first
/// (roundMicro). Used by the simulator and by the live recorder. Throws std::runtime_error
/// naming the file when a write fails.
class DatasetWriter {
 public:
  /// Creates `dir` and its subfolders (it may exist; files of an earlier dataset are replaced).
  DatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                const geometry::PinholeCamera& camera, const DatasetWriterOptions& options = {});
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  /// Writes one depth frame (PNG, optional cloud) and its frames.csv row.
  void writeFrame(const perception::DepthFrame& frame);
  /// Appends one joint reading to joints.csv.
  void writeJoint(const perception::RobotState& reading);
  /// Flushes the CSV files (a recording stays readable if the process dies).
  void flush();
  /// Writes dataset.yaml with `info` (frame_count, cameras and cell are filled in) and closes
  /// the files.
  void finish(config::DatasetInfo info);

  /// Number of depth frames written so far.
  int framesWritten() const { return frames_written_; }
  const std::filesystem::path& dir() const { return dir_; }
  /// "000042": the file stem of frame 42.
  static std::string stem(std::uint64_t index);

 private:
  std::FILE* open(const std::string& name, const char* header);
  void writeCloud(const perception::DepthFrame& frame) const;

  std::filesystem::path dir_;
  geometry::CameraConfig camera_config_;
  DatasetWriterOptions options_;
  std::vector<Eigen::Vector3f> camera_rays_;  // undistorted rays with z = 1, camera frame
  std::FILE* frames_ = nullptr;
  std::FILE* joints_ = nullptr;
  int frames_written_ = 0;
};

/// `value` rounded to the microsecond (or 1e-6 of its unit): what the writer's files give back.
double roundMicro(double value);

}  // namespace cellguard::dataset
