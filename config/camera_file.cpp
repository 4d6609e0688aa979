#include "config/camera_file.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>

#include "config/yaml_io.hpp"

namespace cellguard::config {
namespace {

struct Matrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;
};

Matrix readMatrix(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsMap()) throw ConfigError(file, key, "expected a matrix with rows, cols and data");
  Matrix m;
  try {
    m.rows = node["rows"].as<int>();
    m.cols = node["cols"].as<int>();
    m.data = node["data"].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file, key, "expected a matrix with integer rows, cols and numeric data");
  }
  // In 64 bits: rows and cols come from the file, and their int product can overflow.
  if (m.rows < 0 || m.cols < 0 ||
      static_cast<long long>(m.rows) * m.cols != static_cast<long long>(m.data.size()))
    throw ConfigError(file, key,
                      std::to_string(m.rows) + "x" + std::to_string(m.cols) + " matrix with " +
                          std::to_string(m.data.size()) + " values");
  return m;
}

const char* firstKey(const YAML::Node& root, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (root[k]) return k;
  return nullptr;
}

void fillCameraMatrix(const Matrix& k, const std::string& file, const char* key,
                      geometry::Intrinsics& out) {
  if (k.rows != 3 || k.cols != 3) throw ConfigError(file, key, "must be a 3x3 matrix");
  out.fx = k.data[0];
  out.cx = k.data[2];
  out.fy = k.data[4];
  out.cy = k.data[5];
}

void fillDistortion(const Matrix& d, const std::string& file, const char* key,
                    geometry::Intrinsics& out) {
  const size_t n = d.data.size();
  if (n != 0 && n < 4) throw ConfigError(file, key, "needs 4, 5 or more coefficients");
  for (size_t i = 0; i < n; ++i) {
    if (i < 5) {
      out.distortion[i] = d.data[i];
    } else if (d.data[i] != 0.0) {
      throw ConfigError(file, key,
                        "coefficient " + std::to_string(i) +
                            " is not zero: only the plumb-bob model "
                            "(k1, k2, p1, p2, k3) is supported");
    }
  }
}

// For a file without the image size: the reason its numbers cannot make a camera, or "".
std::string unusableNumbers(const geometry::Intrinsics& k) {
  if (!(std::isfinite(k.fx) && k.fx > 0.0 && std::isfinite(k.fy) && k.fy > 0.0))
    return "fx and fy must be finite and > 0";
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) return "cx and cy must be finite";
  for (const double d : k.distortion)
    if (!std::isfinite(d)) return "the distortion coefficients must be finite";
  return "";
}

}  // namespace

CameraFile loadCameraFile(const std::filesystem::path& path) {
  const YAML::Node root = loadYamlFile(path);
  const std::string file = path.string();
  if (!root.IsMap()) throw ConfigError(file, "", "expected a map of calibration keys");
  CameraFile result;
  const char* k_key = firstKey(root, {"camera_matrix", "cameraMatrix"});
  const char* d_key = firstKey(root, {"distortion_coefficients", "distortionCoefficients"});
  if (!k_key)
    throw ConfigError(file, "",
                      "no camera_matrix or cameraMatrix: not an OpenCV or ROS "
                      "camera_info calibration file");
  result.format = root["distortion_model"] || root["camera_name"] ? "ros" : "opencv";
  fillCameraMatrix(readMatrix(root[k_key], file, k_key), file, k_key, result.intrinsics);
  if (d_key) fillDistortion(readMatrix(root[d_key], file, d_key), file, d_key, result.intrinsics);
  if (root["distortion_model"]) {
    const YAML::Node node = root["distortion_model"];
    if (!node.IsScalar()) {
      throw ConfigError(file, "distortion_model",
                        "expected a model name such as plumb_bob (line " +
                            std::to_string(node.Mark().line + 1) + ")");
    }
    const std::string model = node.as<std::string>();
    if (model != "plumb_bob" && model != "rational_polynomial")
      throw ConfigError(file, "distortion_model",
                        "unsupported model '" + model + "' (plumb_bob or rational_polynomial)");
  }
  if (root["image_width"] && root["image_height"]) {
    try {
      result.intrinsics.width = root["image_width"].as<int>();
      result.intrinsics.height = root["image_height"].as<int>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file, "image_width", "image_width and image_height must be integers");
    }
    result.has_image_size = true;
  }
  if (const YAML::Node node = root["camera"]) {
    if (!node.IsScalar()) {
      throw ConfigError(file, "camera",
                        "expected the name of the camera it calibrates (line " +
                            std::to_string(node.Mark().line + 1) + ")");
    }
    result.camera = node.as<std::string>();
  }
  // Without the image size (the cell gives it), at least the numbers must be usable.
  const std::string why = result.has_image_size ? geometry::validate(result.intrinsics)
                                                : unusableNumbers(result.intrinsics);
  if (!why.empty()) throw ConfigError(file, k_key, why);
  return result;
}

namespace {

void writeRosMatrix(std::ostream& out, const char* key, int rows, int cols,
                    const std::vector<double>& data) {
  out << key << ":\n  rows: " << rows << "\n  cols: " << cols << "\n  data: [";
  for (size_t i = 0; i < data.size(); ++i) out << (i ? ", " : "") << data[i];
  out << "]\n";
}

void writeOpenCvMatrix(std::ostream& out, const char* key, int rows, int cols,
                       const std::vector<double>& data) {
  out << key << ": !!opencv-matrix\n   rows: " << rows << "\n   cols: " << cols
      << "\n   dt: d\n   data: [ ";
  for (size_t i = 0; i < data.size(); ++i) out << (i ? ", " : "") << data[i];
  out << " ]\n";
}

std::ofstream openForWrite(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw ConfigError(path.string(), "", "cannot write file");
  out << std::setprecision(17);
  return out;
}

}  // namespace

void saveCameraInfoRos(const std::filesystem::path& path, const geometry::Intrinsics& in,
                       const std::string& camera_name) {
  std::ofstream out = openForWrite(path);
  const auto& d = in.distortion;
  out << "image_width: " << in.width << "\nimage_height: " << in.height
      << "\ncamera_name: " << camera_name << "\n";
  writeRosMatrix(out, "camera_matrix", 3, 3, {in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1});
  out << "distortion_model: plumb_bob\n";
  writeRosMatrix(out, "distortion_coefficients", 1, 5, {d[0], d[1], d[2], d[3], d[4]});
  writeRosMatrix(out, "rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  writeRosMatrix(out, "projection_matrix", 3, 4,
                 {in.fx, 0, in.cx, 0, 0, in.fy, in.cy, 0, 0, 0, 1, 0});
}

void saveCameraOpenCv(const std::filesystem::path& path, const geometry::Intrinsics& in,
                      const std::string& camera) {
  std::ofstream out = openForWrite(path);
  const auto& d = in.distortion;
  out << "%YAML:1.0\n---\nimage_width: " << in.width << "\nimage_height: " << in.height << "\n";
  if (!camera.empty()) out << "camera: \"" << camera << "\"\n";
  writeOpenCvMatrix(out, "camera_matrix", 3, 3, {in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1});
  writeOpenCvMatrix(out, "distortion_coefficients", 1, 5, {d[0], d[1], d[2], d[3], d[4]});
}

}  // namespace cellguard::config
