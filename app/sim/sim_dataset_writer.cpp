#include "app/sim/sim_dataset_writer.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace cellguard::sim {
namespace fs = std::filesystem;

namespace {

void check(bool ok, const fs::path& path) {
  if (!ok) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

SimDatasetWriter::SimDatasetWriter(const fs::path& dir, const config::CellConfig& cell,
                                   const geometry::PinholeCamera& camera,
                                   const dataset::DatasetWriterOptions& options)
    : writer_(dir, cell, camera, options), png_compression_(options.png_compression) {
  fs::create_directories(dir / "truth");
  truth_ = std::fopen((dir / "truth.csv").c_str(), "w");
  check(truth_ != nullptr, dir / "truth.csv");
  std::fputs(
      "frame,timestamp,person_present,person_in_danger,danger_overlap_cells,"
      "min_distance_xy_m,person_visible_cells,robot_moving,carried_object,"
      "buttons_pressed,fault\n",
      truth_);
}

SimDatasetWriter::~SimDatasetWriter() {
  if (truth_) std::fclose(truth_);
}

void SimDatasetWriter::writeMask(const geometry::Mask& mask, const fs::path& path) const {
  cv::Mat img(mask.height(), mask.width(), CV_8UC1);
  for (int i = 0; i < mask.size(); ++i) img.data[i] = mask.at(i) ? 255 : 0;
  check(cv::imwrite(path.string(), img, {cv::IMWRITE_PNG_COMPRESSION, png_compression_}), path);
}

void SimDatasetWriter::write(const SimFrame& frame) {
  if (frame.delivered) writer_.writeFrame(frame.depth);
  for (const auto& r : frame.joint_readings) writer_.writeJoint(r);
  const FrameTruth& t = frame.truth;
  char distance[32] = "";
  if (std::isfinite(t.min_distance_xy_m))
    std::snprintf(distance, sizeof(distance), "%.4f", t.min_distance_xy_m);
  std::fprintf(truth_, "%llu,%.6f,%d,%d,%d,%s,%d,%d,%s,%s,%s\n",
               static_cast<unsigned long long>(t.frame), t.timestamp, t.person_present ? 1 : 0,
               t.person_in_danger ? 1 : 0, t.danger_overlap_cells, distance, t.person_visible_cells,
               t.robot_moving ? 1 : 0, t.carried_object.c_str(), t.buttons_pressed.c_str(),
               t.fault.c_str());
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
