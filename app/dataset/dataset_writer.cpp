#include "app/dataset/dataset_writer.hpp"

#include <algorithm>
#include <cctype>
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

namespace {

std::vector<Eigen::Vector3f> cameraRays(const geometry::PinholeCamera& camera) {
  const Eigen::Matrix3f R = camera.config().T_robot_camera.linear().transpose().cast<float>();
  std::vector<Eigen::Vector3f> rays;
  rays.reserve(camera.robotRays().size());
  for (const auto& r : camera.robotRays()) rays.push_back(R * r);
  return rays;
}

// A camera name that becomes part of a folder name and a CSV column.
void checkFileName(const std::string& name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!ok)
    throw std::invalid_argument("camera name '" + name +
                                "': a dataset needs letters, digits, '_', '-' or '.' only (it "
                                "names the camera's folder and frames.csv column)");
}

}  // namespace

DatasetWriter::DatasetWriter(const fs::path& dir, const config::CellConfig& cell,
                             const DatasetWriterOptions& options)
    : dir_(dir), options_(options) {
  for (size_t k = 0; k < cell.cameras.size(); ++k) {
    Stream s;
    s.config = cell.cameras[k];
    if (k > 0) checkFileName(s.config.name);
    const std::string suffix = k == 0 ? "" : "_" + s.config.name;
    s.depth_dir = "depth" + suffix;
    s.cloud_dir = "clouds" + suffix;
    if (options_.clouds) s.rays = cameraRays(geometry::PinholeCamera(s.config));
    streams_.push_back(std::move(s));
  }
  start(cell);
}

DatasetWriter::DatasetWriter(const fs::path& dir, const config::CellConfig& cell,
                             const geometry::PinholeCamera& camera,
                             const DatasetWriterOptions& options)
    : dir_(dir), options_(options) {
  streams_.push_back({camera.config(), "depth", "clouds", cameraRays(camera)});
  start(cell);
}

void DatasetWriter::start(const config::CellConfig& cell) {
  std::vector<std::string> old{"depth",      "clouds",    "truth",        "frames.csv",
                               "joints.csv", "truth.csv", "dataset.yaml", "cell.yaml"};
  for (const Stream& s : streams_) old.insert(old.end(), {s.depth_dir, s.cloud_dir});
  for (const std::string& name : old) fs::remove_all(dir_ / name);
  for (const Stream& s : streams_) {
    fs::create_directories(dir_ / s.depth_dir);
    if (options_.clouds) fs::create_directories(dir_ / s.cloud_dir);
  }
  std::ofstream cell_file(dir_ / "cell.yaml");
  cell_file << config::toYaml(cell);
  checkWritten(static_cast<bool>(cell_file), dir_ / "cell.yaml");
  std::string header = "index,timestamp";
  for (size_t k = 1; k < streams_.size(); ++k) header += ",timestamp_" + streams_[k].config.name;
  frames_ = open("frames.csv", header + "\n");
  joints_ = open("joints.csv", "timestamp,q1,q2,q3,q4,q5,q6,gripper,carried_object\n");
}

DatasetWriter::~DatasetWriter() {
  for (std::FILE* f : {frames_, joints_})
    if (f) std::fclose(f);
}

std::FILE* DatasetWriter::open(const std::string& name, const std::string& header) {
  std::FILE* f = std::fopen((dir_ / name).c_str(), "w");
  checkWritten(f != nullptr, dir_ / name);
  std::fputs(header.c_str(), f);
  return f;
}

void DatasetWriter::writeImage(const Stream& stream, const perception::DepthFrame& d) const {
  const fs::path png = dir_ / stream.depth_dir / (stem(d.index) + ".png");
  const cv::Mat img(d.height, d.width, CV_16UC1, const_cast<std::uint16_t*>(d.depth_mm.data()));
  checkWritten(
      cv::imwrite(png.string(), img, {cv::IMWRITE_PNG_COMPRESSION, options_.png_compression}), png);
  if (options_.clouds) writeCloud(stream, d);
}

void DatasetWriter::writeFrames(const std::vector<perception::DepthFrame>& frames) {
  std::vector<const perception::DepthFrame*> set;
  for (const auto& f : frames) set.push_back(&f);
  writeFrames(set);
}

void DatasetWriter::writeFrame(const perception::DepthFrame& frame) {
  std::vector<const perception::DepthFrame*> set(streams_.size(), nullptr);
  set[0] = &frame;
  writeFrames(set);
}

void DatasetWriter::writeFrames(const std::vector<const perception::DepthFrame*>& frames) {
  if (frames.size() != streams_.size())
    throw std::invalid_argument("DatasetWriter: " + std::to_string(frames.size()) + " frames for " +
                                std::to_string(streams_.size()) + " cameras");
  const auto delivered = [](const perception::DepthFrame* f) { return f && !f->depth_mm.empty(); };
  if (std::none_of(frames.begin(), frames.end(), delivered)) return;
  const perception::DepthFrame& any = **std::find_if(frames.begin(), frames.end(), delivered);
  std::string row = std::to_string(any.index);
  char field[40];
  for (size_t k = 0; k < frames.size(); ++k) {
    row += ',';
    if (!delivered(frames[k])) continue;
    writeImage(streams_[k], *frames[k]);
    std::snprintf(field, sizeof(field), "%.6f", frames[k]->timestamp);
    row += field;
  }
  checkWritten(std::fprintf(frames_, "%s\n", row.c_str()) > 0, dir_ / "frames.csv");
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
void DatasetWriter::writeCloud(const Stream& stream, const perception::DepthFrame& frame) const {
  const fs::path path = dir_ / stream.cloud_dir / (stem(frame.index) + ".pcd");
  std::ofstream out(path, std::ios::binary);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
      << "TYPE F F F\nCOUNT 1 1 1\nWIDTH " << frame.width << "\nHEIGHT " << frame.height
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << frame.width * frame.height << "\nDATA binary\n";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> xyz(3 * frame.depth_mm.size());
  for (size_t i = 0; i < frame.depth_mm.size(); ++i) {
    const float z = frame.depth_mm[i] * 0.001f;
    const Eigen::Vector3f p = stream.rays[i] * z;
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
  info.cameras.clear();
  for (const Stream& s : streams_) {
    const auto& cam = s.config;
    info.cameras.push_back({cam.name, cam.intrinsics.width, cam.intrinsics.height, cam.rate_hz,
                            s.depth_dir, options_.clouds ? s.cloud_dir : ""});
  }
  info.frame_count = frames_written_;
  info.cell = "cell.yaml";
  if (info.version.empty()) info.version = kVersion;
  std::ofstream out(dir_ / "dataset.yaml");
  out << config::toYaml(info);
  checkWritten(static_cast<bool>(out), dir_ / "dataset.yaml");
}

}  // namespace cellguard::dataset
