#include "app/dataset/dataset_reader.hpp"

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "app/dataset/csv.hpp"
#include "app/dataset/pcd_header.hpp"
#include "config/image_format.hpp"

namespace cellguard::dataset {
namespace fs = std::filesystem;

namespace {

void checkTimeline(const fs::path& file, const std::vector<int>& lines, const ListOptions& o,
                   DatasetListing& d) {
  for (size_t k = 1; k < d.frames.size(); ++k) {
    const FrameRef& a = d.frames[k - 1];
    const FrameRef& b = d.frames[k];
    const double dt = b.timestamp - a.timestamp;
    std::string why;
    if (b.index <= a.index)
      why = "frame index " + std::to_string(b.index) + " does not increase";
    else if (!(dt > 0))
      why = "timestamp does not increase (frame " + std::to_string(b.index) + ")";
    else if (dt > o.max_gap) {
      why = "gap of " + std::to_string(dt) + " s between frames " + std::to_string(a.index) +
            " and " + std::to_string(b.index) + " (more than --max-gap " +
            std::to_string(o.max_gap) + " s)";
    }
    if (!why.empty()) d.issues.push_back({where(file, lines[k]) + why, b.index, b.timestamp});
  }
}

// One camera's folder for the listing: its depth or cloud folder.
fs::path cameraFolder(const config::DatasetCamera& cam, const ListOptions& o, const fs::path& dir) {
  if (o.clouds && cam.cloud_dir.empty()) {
    throw InputError((dir / "dataset.yaml").string() + ": the dataset has no clouds" + " (camera " +
                     cam.name + ")");
  }
  return dir / (o.clouds ? cam.cloud_dir : cam.depth_dir);
}

// A timestamp field of frames.csv: empty (that camera delivered nothing) when `may_be_empty`.
bool timestampField(const std::string& field, bool may_be_empty, double& t, bool& present) {
  present = !field.empty();
  t = 0.0;
  return present ? toDouble(field, t) : may_be_empty;
}

// Parses one frames.csv row into `ref`; false for a bad row.
bool parseFrameRow(const std::string& row, const std::vector<fs::path>& folders, bool clouds,
                   FrameRef& ref) {
  const auto f = splitCsv(row);
  const size_t n = folders.size();
  if (f.size() != n + 1 || !toIndex(f[0], ref.index)) return false;
  char stem[32];
  std::snprintf(stem, sizeof(stem), "%06llu", static_cast<unsigned long long>(ref.index));
  const std::string name = std::string(stem) + (clouds ? ".pcd" : ".png");
  bool any = false;
  std::vector<CameraRef> cams(n);
  for (size_t k = 0; k < n; ++k) {
    bool present = false;
    if (!timestampField(f[k + 1], n > 1, cams[k].timestamp, present)) return false;
    if (present) cams[k].file = folders[k] / name;
    if (present && !any) ref.timestamp = cams[k].timestamp;
    any = any || present;
  }
  ref.file = cams[0].file;
  ref.more.assign(cams.begin() + 1, cams.end());
  return any;
}

void listFramesCsv(const ListOptions& o, DatasetListing& d) {
  const fs::path csv = d.dir / "frames.csv";
  if (!fs::exists(csv))
    throw InputError(csv.string() + ": missing (every dataset lists its frames)");
  std::vector<fs::path> folders;
  std::string header = "index,timestamp";
  for (size_t k = 0; k < d.info->cameras.size(); ++k) {
    folders.push_back(cameraFolder(d.info->cameras[k], o, d.dir));
    if (k > 0) header += ",timestamp_" + d.info->cameras[k].name;
  }
  const std::string expected =
      header + (folders.size() > 1 ? " (a field per camera, empty: it delivered nothing)" : "");
  std::vector<int> lines;
  for (const auto& [n, row] : csvRows(csv, header)) {
    FrameRef ref;
    if (!parseFrameRow(row, folders, o.clouds, ref)) {
      const FrameRef* last = d.frames.empty() ? nullptr : &d.frames.back();
      d.issues.push_back({where(csv, n) + "bad row '" + row + "' (expected " + expected + ")",
                          last ? last->index + 1 : 0, last ? last->timestamp : 0.0});
      continue;
    }
    d.frames.push_back(ref);
    lines.push_back(n);
  }
  checkTimeline(csv, lines, o, d);
}

bool isImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".png" || ext == ".tif" || ext == ".tiff";
}

void listPlainFolder(const ListOptions& o, DatasetListing& d) {
  std::vector<fs::path> pcds, images, depth_images;
  for (const auto& e : fs::directory_iterator(d.dir)) {
    const fs::path& p = e.path();
    if (!e.is_regular_file()) continue;
    if (p.extension() == ".pcd") pcds.push_back(p);
    if (!isImage(p)) continue;
    images.push_back(p);
    const std::string s = p.stem().string();
    if (s.size() >= 6 && s.compare(s.size() - 6, 6, "_depth") == 0) depth_images.push_back(p);
  }
  std::vector<fs::path>& files =
      !pcds.empty() ? pcds : (!depth_images.empty() ? depth_images : images);
  if (files.empty()) {
    throw InputError(d.dir.string() +
                     ": no dataset.yaml, and no *.pcd or depth images (*.png, *.tif, *.tiff)");
  }
  std::sort(files.begin(), files.end());
  for (size_t k = 0; k < files.size(); ++k) {
    d.frames.push_back({k, static_cast<double>(k) / o.rate_hz, files[k]});
  }
}

}  // namespace

DatasetListing listDataset(const fs::path& dir, const ListOptions& options) {
  DatasetListing d;
  d.dir = dir;
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such dataset folder");
  if (!fs::exists(dir / "dataset.yaml")) {
    listPlainFolder(options, d);
    return d;
  }
  d.info = config::loadDatasetInfo(dir / "dataset.yaml");
  d.cell_file = dir / d.info->cell;
  listFramesCsv(options, d);
  if (fs::exists(dir / "joints.csv")) {
    d.has_joints = true;
    d.joints = readJoints(dir / "joints.csv", d.issues);
  }
  if (fs::exists(dir / "truth.csv")) d.truth = readTruth(dir / "truth.csv");
  return d;
}

std::vector<perception::RobotState> readJoints(const fs::path& path,
                                               std::vector<InputIssue>& issues) {
  std::vector<perception::RobotState> out;
  for (const auto& [n, row] : csvRows(path, "timestamp,q1,q2,q3,q4,q5,q6,gripper")) {
    const auto f = splitCsv(row);
    perception::RobotState s;
    bool ok = f.size() == 9 && toDouble(f[0], s.timestamp) && toDouble(f[7], s.gripper);
    for (size_t j = 0; ok && j < 6; ++j) ok = toDouble(f[j + 1], s.q[j]);
    if (ok && !out.empty() && !(s.timestamp > out.back().timestamp)) ok = false;
    if (!ok) {
      issues.push_back({where(path, n) + "bad row '" + row +
                            "' (expected increasing timestamp, q1..q6, gripper, carried_object)",
                        0, out.empty() ? 0.0 : out.back().timestamp});
      continue;
    }
    s.carried_object = f[8];
    s.valid = true;
    out.push_back(s);
  }
  return out;
}

std::vector<TruthRow> readTruth(const fs::path& path) {
  std::vector<TruthRow> out;
  for (const auto& [n, row] : csvRows(path, "frame,timestamp,person_present,person_in_danger")) {
    const auto f = splitCsv(row);
    TruthRow t;
    if (f.size() < 11 || !toIndex(f[0], t.frame) || !toDouble(f[1], t.timestamp) ||
        (f[2] != "0" && f[2] != "1") || (f[3] != "0" && f[3] != "1")) {
      throw InputError(where(path, n) + "bad row '" + row + "'");
    }
    t.person_present = f[2] == "1";
    t.person_in_danger = f[3] == "1";
    std::uint64_t overlap = 0;
    if (!toIndex(f[4], overlap) || overlap > static_cast<std::uint64_t>(INT32_MAX)) {
      throw InputError(where(path, n) + "bad danger_overlap_cells '" + f[4] + "'");
    }
    t.danger_overlap_cells = static_cast<int>(overlap);
    t.fault = f[10];
    out.push_back(t);
  }
  return out;
}

namespace {

std::string frameLabel(const FrameRef& ref) {
  return ref.file.string() + " (frame " + std::to_string(ref.index) + "): ";
}

void checkSize(const FrameRef& ref, int w, int h, int width, int height, const char* what) {
  if (w != width || h != height) {
    throw InputError(frameLabel(ref) + what + " is " + std::to_string(w) + "x" + std::to_string(h) +
                     ", the camera is " + std::to_string(width) + "x" + std::to_string(height));
  }
}

void readCloud(const FrameRef& ref, int width, int height, perception::DepthFrame& out) {
  // PCL's reader trusts the header and crashes on an empty or truncated file: check it first.
  std::ifstream in(ref.file, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  PcdHeader header;
  const std::string why = checkPcd(bytes, header);
  if (!why.empty()) throw InputError(frameLabel(ref) + "unreadable PCD: " + why);
  if (header.height <= 1) {
    throw InputError(frameLabel(ref) + "PCD is not organized (height " +
                     std::to_string(header.height) +
                     "); an organized camera-frame cloud is needed");
  }
  checkSize(ref, static_cast<int>(header.width), static_cast<int>(header.height), width, height,
            "cloud");
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  // PCL reports most trouble by its return value, but its header parser can also throw (a
  // vector's at() on a line it misreads).
  int read = -1;
  try {
    read = reader.read(ref.file.string(), blob);
  } catch (const std::exception& e) {
    throw InputError(frameLabel(ref) + "unreadable PCD (PCL: " + e.what() + ")");
  }
  if (read < 0) throw InputError(frameLabel(ref) + "unreadable or truncated PCD");
  if (blob.height <= 1) {
    throw InputError(frameLabel(ref) + "PCD is not organized (height " +
                     std::to_string(blob.height) + "); an organized camera-frame cloud is needed");
  }
  checkSize(ref, static_cast<int>(blob.width), static_cast<int>(blob.height), width, height,
            "cloud");
  const bool has_z = std::any_of(blob.fields.begin(), blob.fields.end(),
                                 [](const pcl::PCLPointField& f) { return f.name == "z"; });
  if (!has_z) throw InputError(frameLabel(ref) + "PCD has no z field");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  if (cloud.size() != static_cast<size_t>(width) * height) {
    throw InputError(frameLabel(ref) + "truncated PCD: " + std::to_string(cloud.size()) +
                     " points of " + std::to_string(width * height));
  }
  for (size_t i = 0; i < cloud.size(); ++i) {
    const float z = cloud[i].z;
    const bool valid = std::isfinite(z) && z > 0.0f && z < 65.535f;
    out.depth_mm[i] = valid ? static_cast<std::uint16_t>(std::lround(z * 1000.0f)) : 0;
  }
}

void readImage(const FrameRef& ref, int width, int height, perception::DepthFrame& out) {
  // By its first bytes, whatever its name: OpenCV picks its decoder so (config/image_format.hpp).
  const std::string format = config::imageFormat(ref.file);
  if (format != "png" && format != "tiff") {
    throw InputError(frameLabel(ref) + "not a PNG or TIFF image (its first bytes are neither's)");
  }
  cv::Mat img;
  try {
    img = cv::imread(ref.file.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    // OpenCV throws on some damaged files (a TIFF claiming more pixels than its limit).
    throw InputError(frameLabel(ref) + "unreadable image (OpenCV: " + e.what() + ")");
  }
  if (img.empty()) throw InputError(frameLabel(ref) + "unreadable or truncated image");
  if (img.type() != CV_16UC1) {
    throw InputError(frameLabel(ref) + "not a 16-bit single-channel depth image (mm)");
  }
  checkSize(ref, img.cols, img.rows, width, height, "image");
  for (int r = 0; r < img.rows; ++r) {
    const auto* row = img.ptr<std::uint16_t>(r);
    std::copy(row, row + img.cols, out.depth_mm.begin() + static_cast<long>(r) * img.cols);
  }
}

}  // namespace

perception::DepthFrame readFrame(const FrameRef& ref, int width, int height) {
  if (!fs::exists(ref.file)) throw InputError(frameLabel(ref) + "missing file");
  perception::DepthFrame out;
  out.index = ref.index;
  out.timestamp = ref.timestamp;
  out.width = width;
  out.height = height;
  out.depth_mm.assign(static_cast<size_t>(width) * height, 0);
  if (ref.file.extension() == ".pcd") {
    readCloud(ref, width, height, out);
  } else {
    readImage(ref, width, height, out);
  }
  return out;
}

std::vector<perception::DepthFrame> readFrameSet(
    const FrameRef& ref, const std::vector<config::DatasetCamera>& cameras) {
  if (cameras.empty() || ref.more.size() + 1 != cameras.size()) {
    throw InputError(frameLabel(ref) + "lists " + std::to_string(ref.more.size() + 1) +
                     " cameras, the dataset has " + std::to_string(cameras.size()));
  }
  std::vector<perception::DepthFrame> out;
  out.reserve(cameras.size());
  for (size_t k = 0; k < cameras.size(); ++k) {
    const CameraRef cam = k == 0 ? CameraRef{ref.file, ref.timestamp} : ref.more[k - 1];
    const int w = cameras[k].width, h = cameras[k].height;
    if (cam.file.empty()) {
      perception::DepthFrame empty;
      empty.index = ref.index;
      empty.timestamp = ref.timestamp;  // the set's time, as the simulator gives an empty slot
      empty.width = w;
      empty.height = h;
      out.push_back(std::move(empty));
    } else {
      out.push_back(readFrame(FrameRef(ref.index, cam.timestamp, cam.file), w, h));
    }
    out.back().camera = static_cast<int>(k);
  }
  return out;
}

}  // namespace cellguard::dataset
