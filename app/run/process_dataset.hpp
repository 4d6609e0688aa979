#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/dataset/dataset_reader.hpp"
#include "app/run/runner.hpp"
#include "app/run/summary.hpp"
#include "geometry/kinematics.hpp"

namespace cellguard::run {

/// UR joints [rad] of the default static robot for data without joints.csv: upright, so that
/// its zones stay within about 0.45 m of the base (out of view of tabletop_kinect.yaml).
constexpr geometry::JointVector kUprightJoints{0.0, -1.5707963, 0.0, -1.5707963, 0.0, 0.0};

/// Options of `cellguard process`.
struct ProcessOptions {
  std::optional<std::filesystem::path> config;  ///< cell config; default: the dataset's
  std::vector<std::string> sets;                ///< "key.path=value" overrides of the cell
  bool keep_going = false;  ///< bad input becomes a fault event and the frame is skipped
  /// Run although the cell's zone is smaller than the required separation (--allow-undersized);
  /// otherwise such a cell is a ConfigError (config::requireSizedZone).
  bool allow_undersized = false;
  std::optional<std::filesystem::path> background;  ///< a `.bt` model instead of learning one
  /// Static robot for data without joints.csv; default kUprightJoints.
  std::optional<geometry::JointVector> robot_joints;
  dataset::ListOptions list;  ///< max_gap, clouds (rate_hz comes from the cell's camera)
  RunnerOptions runner;       ///< output folder, overlays, hooks
};

/// Runs the monitor over a dataset folder (or a plain folder of clouds / depth images) and
/// writes the run's outputs. Joint readings are fed in time order before each frame whose time
/// they precede, so the monitor interpolates (or ages) the pose at the frame's time.
/// Throws dataset::InputError for bad input (naming the file and the line or frame) unless
/// keep_going, config::ConfigError for a bad cell config, std::runtime_error for output
/// failures or an unreadable background file.
RunSummary processDataset(const std::filesystem::path& dataset, ProcessOptions options);

}  // namespace cellguard::run
