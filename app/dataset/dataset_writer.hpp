#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/sim/simulator.hpp"
#include "config/cell_config.hpp"
#include "config/dataset_info.hpp"
#include "geometry/camera.hpp"

namespace cellguard::dataset {

/// What to write besides the depth images and CSV files.
struct DatasetWriterOptions {
  bool clouds = false;      ///< clouds/NNNNNN.pcd (organized, camera frame, metres, NaN invalid)
  int png_compression = 1;  ///< zlib level 0..9 of the PNGs; low is fast
};

/// Writes a synthetic dataset in the layout of docs/simulator.md: depth PNGs,
/// optional PCD clouds, frames.csv, joints.csv, truth.csv, truth masks, cell.yaml and, on
/// finish(), dataset.yaml. Throws std::runtime_error naming the file when a write fails.
class DatasetWriter {
 public:
  /// Creates `dir` and its subfolders (it may exist; files of an earlier dataset are replaced).
  DatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                const geometry::PinholeCamera& camera, const DatasetWriterOptions& options = {});
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  /// Writes one simulated frame: its depth (when delivered), joint readings and truth.
  void write(const sim::SimFrame& frame);
  /// Writes dataset.yaml with `info` (frame_count and cameras are filled in) and closes files.
  void finish(config::DatasetInfo info);

  /// Number of depth frames written so far.
  int framesWritten() const { return frames_written_; }
  /// "000042": the file stem of frame 42.
  static std::string stem(std::uint64_t index);

 private:
  std::FILE* open(const std::string& name, const char* header);
  void writeCloud(const perception::DepthFrame& frame) const;
  void writeMask(const geometry::Mask& mask, const std::filesystem::path& path) const;

  std::filesystem::path dir_;
  const geometry::PinholeCamera& camera_;
  DatasetWriterOptions options_;
  std::vector<Eigen::Vector3f> camera_rays_;  // undistorted rays with z = 1, camera frame
  std::FILE* frames_ = nullptr;
  std::FILE* joints_ = nullptr;
  std::FILE* truth_ = nullptr;
  int frames_written_ = 0;
};

}  // namespace cellguard::dataset
