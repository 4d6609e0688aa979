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
  SimDatasetWriter(const std::filesystem::path& dir, const config::CellConfig& cell,
                   const geometry::PinholeCamera& camera,
                   const dataset::DatasetWriterOptions& options = {});
  ~SimDatasetWriter();
  SimDatasetWriter(const SimDatasetWriter&) = delete;
  SimDatasetWriter& operator=(const SimDatasetWriter&) = delete;

  /// Writes one simulated frame: its depth (when delivered), joint readings and truth.
  void write(const SimFrame& frame);
  /// dataset.yaml (marked synthetic) and closes the files.
  void finish(config::DatasetInfo info);
  int framesWritten() const { return writer_.framesWritten(); }

 private:
  void writeMask(const geometry::Mask& mask, const std::filesystem::path& path) const;

  dataset::DatasetWriter writer_;
  int png_compression_;
  std::FILE* truth_ = nullptr;
};

}  // namespace cellguard::sim
