#include "config/extrinsics_file.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>

#include "config/yaml_io.hpp"

namespace cellguard::config {
namespace {

std::string lineOf(const YAML::Node& node) {
  return " (line " + std::to_string(node.Mark().line + 1) + ")";
}

Eigen::MatrixXd readMatrix(const YAML::Node& node, const std::string& file, const std::string& key,
                           int rows, int cols) {
  if (!node.IsMap())
    throw ConfigError(file, key,
                      "expected an !!opencv-matrix with rows, cols and data" + lineOf(node));
  int r = 0, c = 0;
  std::vector<double> data;
  try {
    r = node["rows"].as<int>();
    c = node["cols"].as<int>();
    data = node["data"].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file, key,
                      "expected integer rows, cols and a list of numbers as data" + lineOf(node));
  }
  if (r != rows || c != cols || static_cast<int>(data.size()) != rows * cols)
    throw ConfigError(file, key,
                      "must be a " + std::to_string(rows) + "x" + std::to_string(cols) +
                          " matrix, got " + std::to_string(r) + "x" + std::to_string(c) + " with " +
                          std::to_string(data.size()) + " values" + lineOf(node));
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = data[static_cast<size_t>(i * cols + j)];
  return m;
}

Eigen::Isometry3d toIsometry(const Eigen::MatrixXd& m, const std::string& file,
                             const std::string& key, const YAML::Node& node) {
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).norm();
  if (ortho > 1e-6 || r.determinant() < 0)
    throw ConfigError(file, key, "upper-left 3x3 block is not a rotation" + lineOf(node));
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    throw ConfigError(file, key, "last row must be 0 0 0 1" + lineOf(node));
  if (!m.allFinite()) throw ConfigError(file, key, "values must be finite" + lineOf(node));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = m.topRightCorner<3, 1>();
  return t;
}

template <class T>
void readScalar(const YAML::Node& root, const char* key, const std::string& file, T& out) {
  if (!root[key]) return;
  try {
    out = root[key].as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file, key, "wrong type" + lineOf(root[key]));
  }
}

void writeMatrix(std::ostream& out, const std::string& key, const Eigen::MatrixXd& m) {
  out << key << ": !!opencv-matrix\n   rows: " << m.rows() << "\n   cols: " << m.cols()
      << "\n   dt: d\n   data: [ ";
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out << (i || j ? ", " : "") << m(i, j);
  out << " ]\n";
}

}  // namespace

ExtrinsicsFile loadExtrinsicsFile(const std::filesystem::path& path, const std::string& key) {
  const YAML::Node root = loadYamlFile(path);
  const std::string file = path.string();
  if (!root.IsMap()) throw ConfigError(file, "", "expected a map with " + key);
  const std::set<std::string> known = {
      key,     "H_projector_table",   "table_plane",     "method",
      "views", "rms_reprojection_px", "max_residual_mm", "max_residual_deg",
      "camera"};
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) throw ConfigError(file, "", "a key is not a name" + lineOf(kv.first));
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k)) throw ConfigError(file, k, "unknown key" + lineOf(kv.first));
  }
  if (!root[key]) throw ConfigError(file, key, "missing: the file has no " + key + " matrix");
  ExtrinsicsFile result;
  result.transform = toIsometry(readMatrix(root[key], file, key, 4, 4), file, key, root[key]);
  if (root["H_projector_table"])
    result.table_homography =
        readMatrix(root["H_projector_table"], file, "H_projector_table", 3, 3);
  if (root["table_plane"]) {
    const Eigen::Vector4d plane = readMatrix(root["table_plane"], file, "table_plane", 1, 4).row(0);
    if (!plane.allFinite() || !(std::abs(plane.head<3>().norm() - 1.0) < 1e-6) || !(plane.z() > 0))
      throw ConfigError(
          file, "table_plane",
          "not a plane n·p + d = 0 with an upward unit normal" + lineOf(root["table_plane"]));
    result.table_plane = plane;
  }
  ExtrinsicsMetadata& md = result.metadata;
  readScalar(root, "method", file, md.method);
  readScalar(root, "views", file, md.views);
  readScalar(root, "rms_reprojection_px", file, md.rms_reprojection_px);
  readScalar(root, "max_residual_mm", file, md.max_residual_mm);
  readScalar(root, "max_residual_deg", file, md.max_residual_deg);
  readScalar(root, "camera", file, md.camera);
  return result;
}

Eigen::Isometry3d loadExtrinsics(const std::filesystem::path& path) {
  return loadExtrinsicsFile(path).transform;
}

void saveExtrinsics(const std::filesystem::path& path, const Eigen::Isometry3d& transform,
                    const ExtrinsicsMetadata& md, const std::string& key,
                    const std::optional<Eigen::Matrix3d>& table_homography,
                    const std::optional<Eigen::Vector4d>& table_plane) {
  std::ofstream out(path);
  if (!out) throw ConfigError(path.string(), "", "cannot write file");
  out << std::setprecision(17) << "%YAML:1.0\n---\n";
  writeMatrix(out, key, transform.matrix());
  if (table_homography) writeMatrix(out, "H_projector_table", *table_homography);
  if (table_plane) writeMatrix(out, "table_plane", table_plane->transpose());
  out << "method: \"" << md.method << "\"\nviews: " << md.views
      << "\nrms_reprojection_px: " << md.rms_reprojection_px
      << "\nmax_residual_mm: " << md.max_residual_mm
      << "\nmax_residual_deg: " << md.max_residual_deg << "\n";
  if (!md.camera.empty()) out << "camera: \"" << md.camera << "\"\n";
  if (!out) throw ConfigError(path.string(), "", "write failed");
}

}  // namespace cellguard::config
