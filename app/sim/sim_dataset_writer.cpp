#include "app/sim/sim_dataset_writer.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "app/sim/truth_csv.hpp"

namespace cellguard::sim {
namespace fs = std::filesystem;

using dataset::checkWritten;

SimDatasetWriter::SimDatasetWriter(const fs::path& dir, const config::CellConfig& cell,
                                   const dataset::DatasetWriterOptions& options)
    : writer_(dir, cell, options), png_compression_(options.png_compression) {
  start();
}

SimDatasetWriter::SimDatasetWriter(const fs::path& dir, const config::CellConfig& cell,
                                   const geometry::PinholeCamera& camera,
                                   const dataset::DatasetWriterOptions& options)
    : writer_(dir, cell, camera, options), png_compression_(options.png_compression) {
  start();
}

void SimDatasetWriter::start() {
  const fs::path& dir = writer_.dir();
  fs::create_directories(dir / "truth");
  truth_ = std::fopen((dir / "truth.csv").c_str(), "w");
  checkWritten(truth_ != nullptr, dir / "truth.csv");
  std::fputs(truthCsvHeader(), truth_);
}

SimDatasetWriter::~SimDatasetWriter() {
  if (truth_) std::fclose(truth_);
}

void SimDatasetWriter::writeMask(const geometry::Mask& mask, const fs::path& path) const {
  cv::Mat img(mask.height(), mask.width(), CV_8UC1);
  for (int i = 0; i < mask.size(); ++i) img.data[i] = mask.at(i) ? 255 : 0;
  checkWritten(cv::imwrite(path.string(), img, {cv::IMWRITE_PNG_COMPRESSION, png_compression_}),
               path);
}

void SimDatasetWriter::write(const SimFrame& frame) {
  if (frame.delivered) {
    std::vector<const perception::DepthFrame*> set{&frame.depth};
    for (const auto& f : frame.more_cameras) set.push_back(&f);
    set.resize(static_cast<size_t>(writer_.cameraCount()));  // a one-camera writer: depth only
    writer_.writeFrames(set);
  }
  for (const auto& r : frame.joint_readings) writer_.writeJoint(r);
  const FrameTruth& t = frame.truth;
  checkWritten(writeTruthRow(truth_, t, t.frame, t.timestamp), writer_.dir() / "truth.csv");
  const fs::path truth_dir = writer_.dir() / "truth";
  const std::string stem = dataset::DatasetWriter::stem(t.frame);
  writeMask(t.person_mask, truth_dir / (stem + "_person.png"));
  writeMask(t.objects_mask, truth_dir / (stem + "_objects.png"));
}

void SimDatasetWriter::finish(config::DatasetInfo info) {
  if (truth_) std::fclose(truth_);
  truth_ = nullptr;
  info.synthetic = true;
  writer_.finish(std::move(info));
}

}  // namespace cellguard::sim
