#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/dataset_info.hpp"
#include "perception/depth_frame.hpp"
#include "perception/robot_state.hpp"

namespace cellguard::dataset {

/// Bad input data: the message names the file and the line or frame, and says why.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One camera's file of a listed frame.
struct CameraRef {
  std::filesystem::path file;  ///< empty: the camera delivered nothing for this frame
  double timestamp = 0.0;      ///< [s] its own capture time; 0 when file is empty
};

/// One frame listed by a dataset: its number, time and camera 0's file (a depth image or a PCD
/// cloud), and in a dataset of several cameras the other cameras' files.
struct FrameRef {
  FrameRef() = default;
  FrameRef(std::uint64_t index_, double timestamp_, std::filesystem::path file_,
           std::vector<CameraRef> more_ = {})
      : index(index_), timestamp(timestamp_), file(std::move(file_)), more(std::move(more_)) {}

  std::uint64_t index = 0;
  /// [s] camera 0's capture time; when camera 0 delivered nothing, the first other camera's
  double timestamp = 0.0;
  /// Camera 0's depth PNG/TIFF (16-bit mm) or organized PCD (camera frame, m); empty when camera
  /// 0 delivered nothing for this frame (only in a dataset of several cameras).
  std::filesystem::path file;
  /// Cameras 1..N-1 of dataset.yaml's `cameras`, in its order; empty for one camera.
  std::vector<CameraRef> more;
};

/// A problem found while listing a dataset (a bad CSV row, a timestamp gap). Processing stops
/// on the first one unless it keeps going, in which case each becomes a fault event.
struct InputIssue {
  std::string message;      ///< "file:line: why"
  std::uint64_t frame = 0;  ///< the frame it concerns (or the last good one before it)
  double time = 0.0;        ///< [s] its time (or the last good one before it)
};

/// One row of truth.csv (synthetic datasets).
struct TruthRow {
  std::uint64_t frame = 0;
  double timestamp = 0.0;
  bool person_present = false;
  bool person_in_danger = false;
  int danger_overlap_cells = 0;  ///< the person's cells in Z_d ∪ Z_r (exact geometry)
  std::string fault;
};

/// What a dataset folder holds, listed but not yet read frame by frame.
struct DatasetListing {
  std::filesystem::path dir;
  std::optional<config::DatasetInfo> info;     ///< dataset.yaml; absent for a plain folder
  std::filesystem::path cell_file;             ///< the cell config named by dataset.yaml, if any
  std::vector<FrameRef> frames;                ///< in file order
  bool has_joints = false;                     ///< joints.csv present
  std::vector<perception::RobotState> joints;  ///< in time order
  std::vector<TruthRow> truth;                 ///< empty without truth.csv
  std::vector<InputIssue> issues;              ///< bad rows and gaps, in file order
};

/// How to list a dataset.
struct ListOptions {
  double rate_hz = 30.0;  ///< plain folder: frames are 1 / rate_hz apart
  double max_gap = 1.0;   ///< [s] a larger step between frame timestamps is an issue
  bool clouds = false;    ///< read the dataset's clouds/ instead of its depth images
};

/// Lists a dataset folder: with dataset.yaml (docs/simulator.md layout: frames.csv, joints.csv,
/// truth.csv, each camera's depth or cloud folder; frames.csv `index,timestamp` plus, with
/// several cameras, `timestamp_<name>` per camera k >= 1, an empty field where the camera
/// delivered nothing), or a plain folder of `*.pcd` clouds or 16-bit depth images
/// (`*.png`, `*.tif`, `*.tiff`; when some stems end in `_depth`, only those), sorted by name.
/// Throws InputError for a missing folder, an empty one, or a missing frames.csv, and
/// config::ConfigError for a bad dataset.yaml. Bad rows and gaps go to `issues`.
DatasetListing listDataset(const std::filesystem::path& dir, const ListOptions& options = {});

/// Reads one frame (camera 0's file of `ref`): a 16-bit depth image (mm) or an organized PCD cloud
/// (ASCII, binary or binary_compressed; z becomes mm, NaN becomes 0). Throws InputError naming the
/// file and frame when it is missing, unreadable or truncated, not organized, not 16-bit, or not
/// width × height.
perception::DepthFrame readFrame(const FrameRef& ref, int width, int height);

/// Reads every camera's frame of `ref` (`cameras`: dataset.yaml's, camera 0 first), in camera
/// order with .camera set to its index. A camera that delivered nothing (an empty file in the
/// listing) gives a frame with index, camera, width and height set, the set's timestamp
/// (ref.timestamp) and an empty depth_mm. Throws InputError naming the file and frame as readFrame
/// does, and when `ref` lists another number of cameras than `cameras`.
std::vector<perception::DepthFrame> readFrameSet(const FrameRef& ref,
                                                 const std::vector<config::DatasetCamera>& cameras);

/// Parses joints.csv (timestamp,q1..q6,gripper,carried_object); bad rows go to `issues`.
std::vector<perception::RobotState> readJoints(const std::filesystem::path& path,
                                               std::vector<InputIssue>& issues);

/// Parses truth.csv; throws InputError naming the file and line for a bad row.
std::vector<TruthRow> readTruth(const std::filesystem::path& path);

}  // namespace cellguard::dataset
