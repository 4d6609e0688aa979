#include "app/dataset/dataset_writer.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "app/version.hpp"

namespace cellguard::dataset {
namespace fs = std::filesystem;

void checkWritten(bool ok, const fs::path& path) {
  if (!ok) throw std::runtime_error(path.string() + ": cannot write");
}

std::string DatasetWriter::stem(std::uint64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06llu", static_cast<unsigned long long>(index));
  return buf;
}

double roundMicro(double value) { return std::round(value * 1e6) / 1e6; }

DatasetWriter::DatasetWriter(const fs::path& dir, const config::CellConfig& cell,
                             const geometry::PinholeCamera& camera,
                             const DatasetWriterOptions& options)
    : dir_(dir), camera_config_(camera.config()), options_(options) {
  for (const char* old : {"depth", "clouds", "truth", "frames.csv", "joints.csv", "truth.csv",
                          "dataset.yaml", "cell.yaml"})
    fs::remove_all(dir_ / old);
  fs::create_directories(dir_ / "depth");
  if (options_.clouds) fs::create_directories(dir_ / "clouds");
  std::ofstream cell_file(dir_ / "cell.yaml");
  cell_file << config::toYaml(cell);
  checkWritten(static_cast<bool>(cell_file), dir_ / "cell.yaml");
  frames_ = open("frames.csv", "index,timestamp\n");
  joints_ = open("joints.csv", "timestamp,q1,q2,q3,q4,q5,q6,gripper,carried_object\n");
  const Eigen::Matrix3f R = camera_config_.T_robot_camera.linear().transpose().cast<float>();
  camera_rays_.reserve(camera.robotRays().size());
  for (const auto& r : camera.robotRays()) camera_rays_.push_back(R * r);
}

DatasetWriter::~DatasetWriter() {
  for (std::FILE* f : {frames_, joints_})
    if (f) std::fclose(f);
}

std::FILE* DatasetWriter::open(const std::string& name, const char* header) {
  std::FILE* f = std::fopen((dir_ / name).c_str(), "w");
  checkWritten(f != nullptr, dir_ / name);
  std::fputs(header, f);
  return f;
}

void DatasetWriter::writeFrame(const perception::DepthFrame& d) {
  const fs::path png = dir_ / "depth" / (stem(d.index) + ".png");
  const cv::Mat img(d.height, d.width, CV_16UC1, const_cast<std::uint16_t*>(d.depth_mm.data()));
  checkWritten(
      cv::imwrite(png.string(), img, {cv::IMWRITE_PNG_COMPRESSION, options_.png_compression}), png);
  if (options_.clouds) writeCloud(d);
  checkWritten(std::fprintf(frames_, "%llu,%.6f\n", static_cast<unsigned long long>(d.index),
                            d.timestamp) > 0,
               dir_ / "frames.csv");
  ++frames_written_;
}

void DatasetWriter::writeJoint(const perception::RobotState& r) {
  std::fprintf(joints_, "%.6f", r.timestamp);
  for (double q : r.q) std::fprintf(joints_, ",%.6f", q);
  checkWritten(std::fprintf(joints_, ",%.1f,%s\n", r.gripper, r.carried_object.c_str()) > 0,
               dir_ / "joints.csv");
}

void DatasetWriter::flush() {
  for (std::FILE* f : {frames_, joints_})
    if (f) std::fflush(f);
}
void DatasetWriter::writeCloud(const perception::DepthFrame& frame) const {
  const fs::path path = dir_ / "clouds" / (stem(frame.index) + ".pcd");
  std::ofstream out(path, std::ios::binary);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
      << "TYPE F F F\nCOUNT 1 1 1\nWIDTH " << frame.width << "\nHEIGHT " << frame.height
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << frame.width * frame.height << "\nDATA binary\n";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> xyz(3 * frame.depth_mm.size());
  for (size_t i = 0; i < frame.depth_mm.size(); ++i) {
    const float z = frame.depth_mm[i] * 0.001f;
    const Eigen::Vector3f p = camera_rays_[i] * z;
    for (int k = 0; k < 3; ++k) xyz[3 * i + k] = frame.depth_mm[i] ? p[k] : nan;
  }
  out.write(reinterpret_cast<const char*>(xyz.data()),
            static_cast<std::streamsize>(xyz.size() * sizeof(float)));
  checkWritten(static_cast<bool>(out), path);
}

void DatasetWriter::finish(config::DatasetInfo info) {
  for (std::FILE** f : {&frames_, &joints_}) {
    if (*f) std::fclose(*f);
    *f = nullptr;
  }
  const auto& cam = camera_config_;
  info.cameras = {{cam.name, cam.intrinsics.width, cam.intrinsics.height, cam.rate_hz, "depth",
                   options_.clouds ? "clouds" : ""}};
  info.frame_count = frames_written_;
  info.cell = "cell.yaml";
  if (info.version.empty()) info.version = kVersion;
  std::ofstream out(dir_ / "dataset.yaml");
  out << config::toYaml(info);
  checkWritten(static_cast<bool>(out), dir_ / "dataset.yaml");
}

}  // namespace cellguard::dataset
