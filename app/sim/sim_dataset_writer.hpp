#pragma once

#include <cstdio>
#include <filesystem>

#include "app/dataset/dataset_writer.hpp"
#include "app/sim/simulator.hpp"

namespace cellguard::sim {

/// A synthetic dataset: what dataset::DatasetWriter writes, plus the simulator's truth
/// (truth.csv and truth/NNNNNN_{person,objects}.png masks, docs/simulator.md). Throws
/// std::runtime_error naming the file when a write fails.
class SimDatasetWriter {
 public:
  /// A dataset of every camera of `cell` (the simulated scenario's cell).
  SimDatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                   const dataset::DatasetWriterOptions& options = {});
  /// A one-camera dataset of `camera`: only each frame's `depth` is written, more_cameras are
  /// ignored (kept for older callers of one-camera cells).
  SimDatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                   const geometry::PinholeCamera& camera,
                   const dataset::DatasetWriterOptions& options = {});
  ~SimDatasetWriter();
  SimDatasetWriter(const SimDatasetWriter&) = delete;
  SimDatasetWriter& operator=(const SimDatasetWriter&) = delete;

  /// Writes one simulated frame: its cameras' depth (when delivered; a camera whose frame is
  /// empty gets an empty frames.csv field), joint readings and truth.
  void write(const SimFrame& frame);
  /// dataset.yaml (marked synthetic) and closes the files.
  void finish(config::DatasetInfo info);
  int framesWritten() const { return writer_.framesWritten(); }

 private:
  void start();
  void writeMask(const geometry::Mask& mask, const std::filesystem::path& path) const;

  dataset::DatasetWriter writer_;
  int png_compression_;
  std::FILE* truth_ = nullptr;
};

}  // namespace cellguard::sim
