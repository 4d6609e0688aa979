#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cellguard::config {

/// One camera's stream in a dataset.
struct DatasetCamera {
  std::string name;                 ///< the cell's camera name
  int width = 0;                    ///< [px]
  int height = 0;                   ///< [px]
  double rate_hz = 30.0;            ///< nominal frame rate [Hz]
  std::string depth_dir = "depth";  ///< folder of NNNNNN.png (16-bit mm), relative to the dataset
  std::string cloud_dir;  ///< folder of NNNNNN.pcd (camera frame, m), empty when not written
};

/// dataset.yaml: what a dataset folder holds (layout in docs/simulator.md).
struct DatasetInfo {
  std::string name;                    ///< usually the scenario name
  std::vector<DatasetCamera> cameras;  ///< at least one
  int frame_count = 0;                 ///< frames listed in frames.csv
  std::string cell = "cell.yaml";      ///< the resolved cell config, relative to the dataset
  std::string scenario;                ///< the scenario file it was simulated from, if any
  int seed = 0;                        ///< noise seed of a synthetic dataset
  double duration = 0.0;               ///< [s]
  std::string mode;                    ///< closed_loop, open_loop, or empty for recordings
  bool synthetic = false;              ///< truth.csv and truth/ masks are present
  double detection_capability = 0.0;   ///< [m²] threshold behind truth person_in_danger
  std::string version;                 ///< cellguard version that wrote it
};

/// Reads dataset.yaml strictly; throws ConfigError naming the file and key.
DatasetInfo loadDatasetInfo(const std::filesystem::path& path);
/// Parses dataset.yaml text; `file_label` names it in errors.
DatasetInfo parseDatasetInfo(const std::string& yaml_text, const std::string& file_label);
/// dataset.yaml text; parseDatasetInfo() of it gives the same info.
std::string toYaml(const DatasetInfo& info);

}  // namespace cellguard::config
