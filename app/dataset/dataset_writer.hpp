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

/// Writes a dataset in the layout `cellguard process` reads (docs/simulator.md): per camera a
/// folder of NNNNNN.png (16-bit mm) — camera 0 `depth/`, camera k >= 1 `depth_<camera name>/` —
/// and optionally of NNNNNN.pcd clouds (`clouds/`, `clouds_<camera name>/`), frames.csv,
/// joints.csv (timestamp,q1..q6,gripper,carried_object), cell.yaml (the resolved cell) and, on
/// finish(), dataset.yaml naming each camera's folders. frames.csv is `index,timestamp` (camera
/// 0's capture time); with several cameras one more column per camera k >= 1,
/// `timestamp_<camera name>`, its own capture time. A camera that delivered nothing for a frame
/// (an empty depth_mm) gets an empty field and no file; a set in which no camera delivered
/// anything writes no row. A one-camera dataset is exactly as it always was. Timestamps are
/// written to the microsecond and joint angles to 1e-6 rad: a caller that must reproduce its own
/// inputs exactly from the files rounds them first (roundMicro). Used by the simulator and by the
/// live recorder. Throws std::runtime_error naming the file when a write fails.
class DatasetWriter {
 public:
  /// A dataset of all of `cell`'s cameras, in its order. Creates `dir` and its subfolders (it may
  /// exist; files of an earlier dataset are replaced). Throws std::invalid_argument when a camera
  /// k >= 1 has a name that cannot be a folder name (letters, digits, '_', '-', '.' only).
  DatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                const DatasetWriterOptions& options = {});
  /// A one-camera dataset of `camera` (the live recorder's), whatever `cell` holds.
  DatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                const geometry::PinholeCamera& camera, const DatasetWriterOptions& options = {});
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  /// Writes one set of frames, one per camera in camera order (all with the same index), and
  /// its frames.csv row. Throws std::invalid_argument when the count is not cameraCount().
  void writeFrames(const std::vector<perception::DepthFrame>& frames);
  /// The same without copying the images: `frames` point at one frame per camera.
  void writeFrames(const std::vector<const perception::DepthFrame*>& frames);
  /// Writes one depth frame (PNG, optional cloud) and its frames.csv row: camera 0's; in a
  /// dataset of several cameras the others delivered nothing.
  void writeFrame(const perception::DepthFrame& frame);
  /// Appends one joint reading to joints.csv.
  void writeJoint(const perception::RobotState& reading);
  /// Flushes the CSV files (a recording stays readable if the process dies).
  void flush();
  /// Writes dataset.yaml with `info` (frame_count, cameras and cell are filled in) and closes
  /// the files.
  void finish(config::DatasetInfo info);

  /// Number of frames.csv rows (frame sets) written so far.
  int framesWritten() const { return frames_written_; }
  int cameraCount() const { return static_cast<int>(streams_.size()); }
  const std::filesystem::path& dir() const { return dir_; }
  /// "000042": the file stem of frame 42.
  static std::string stem(std::uint64_t index);

 private:
  /// One camera's stream: its config, folders and cloud rays.
  struct Stream {
    geometry::CameraConfig config;
    std::string depth_dir;  ///< relative to the dataset
    std::string cloud_dir;
    std::vector<Eigen::Vector3f> rays;  ///< undistorted rays with z = 1, camera frame
  };
  void start(const config::CellConfig& cell);
  std::FILE* open(const std::string& name, const std::string& header);
  void writeImage(const Stream& stream, const perception::DepthFrame& frame) const;
  void writeCloud(const Stream& stream, const perception::DepthFrame& frame) const;

  std::filesystem::path dir_;
  DatasetWriterOptions options_;
  std::vector<Stream> streams_;
  std::FILE* frames_ = nullptr;
  std::FILE* joints_ = nullptr;
  int frames_written_ = 0;
};

/// `value` rounded to the microsecond (or 1e-6 of its unit): what the writer's files give back.
double roundMicro(double value);

}  // namespace cellguard::dataset
