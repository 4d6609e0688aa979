#include "app/ui/projector/projector_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "config/camera_file.hpp"
#include "config/cell_config.hpp"
#include "config/config_error.hpp"
#include "config/extrinsics_file.hpp"

namespace cellguard::ui::projector {

ProjectorModel::ProjectorModel(const calib::ProjectorResult& calibration)
    : calibration_(calibration), T_projector_robot_(calibration.T_robot_projector.inverse()) {
  const std::string problem = geometry::validate(calibration.intrinsics);
  if (!problem.empty()) throw std::invalid_argument("projector intrinsics: " + problem);
  if (!calibration.H_projector_table.allFinite() ||
      std::abs(calibration.H_projector_table.determinant()) < 1e-12)
    throw std::invalid_argument("projector table homography is singular or not finite");
}

Eigen::Vector2d ProjectorModel::table(const Eigen::Vector2d& xy) const {
  return calib::tableToProjector(calibration_.H_projector_table, xy);
}

std::optional<Eigen::Vector2d> ProjectorModel::point(const Eigen::Vector3d& p_robot) const {
  const Eigen::Vector3d p = T_projector_robot_ * p_robot;
  if (p.z() <= 0) return std::nullopt;
  const auto& k = calibration_.intrinsics;
  const double x = p.x() / p.z(), y = p.y() / p.z();
  // OpenCV's plumb-bob model, the one the calibration estimates.
  const double r2 = x * x + y * y;
  const auto& d = k.distortion;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return Eigen::Vector2d(k.fx * xd + k.cx, k.fy * yd + k.cy);
}

double ProjectorModel::minPixelsPerMetre(const Eigen::Vector2d& xy) const {
  // Jacobian of the homography at xy, by central differences over 1 mm.
  const double h = 1e-3;
  Eigen::Matrix2d j;
  j.col(0) = (table(xy + Eigen::Vector2d(h, 0)) - table(xy - Eigen::Vector2d(h, 0))) / (2 * h);
  j.col(1) = (table(xy + Eigen::Vector2d(0, h)) - table(xy - Eigen::Vector2d(0, h))) / (2 * h);
  // The smaller singular value: the square root of J^T J's smaller eigenvalue.
  const Eigen::Matrix2d m = j.transpose() * j;
  const double mean = (m(0, 0) + m(1, 1)) / 2, half = (m(0, 0) - m(1, 1)) / 2;
  return std::sqrt(std::max(0.0, mean - std::sqrt(half * half + m(0, 1) * m(0, 1))));
}

Eigen::Matrix3d tableHomography(const geometry::Intrinsics& k,
                                const Eigen::Isometry3d& T_robot_projector, double table_height) {
  const Eigen::Isometry3d T_pr = T_robot_projector.inverse();
  Eigen::Matrix3d kk;
  kk << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  // A table point (x, y, table_height) in the projector frame is R (x, y, 0) + (R e_z h + t).
  Eigen::Matrix3d rt;
  rt.col(0) = T_pr.linear().col(0);
  rt.col(1) = T_pr.linear().col(1);
  rt.col(2) = T_pr.linear().col(2) * table_height + T_pr.translation();
  const Eigen::Matrix3d h = kk * rt;
  return h / h(2, 2);
}

ProjectorImage projectorImage(const calib::ProjectorResult& c) {
  return {c.intrinsics.width, c.intrinsics.height, c.H_projector_table};
}

std::filesystem::path projectorPoseFile(const std::filesystem::path& file) {
  std::filesystem::path p = file;
  p.replace_filename(file.stem().string() + "_pose.yaml");
  return p;
}

namespace {

// checkProjectorForCell on a pose file already loaded.
void checkIdentity(const std::filesystem::path& pose, const config::ExtrinsicsFile& ext,
                   const config::CellConfig& cell) {
  const std::string& camera = ext.metadata.camera;
  if (!camera.empty() && config::cameraIndex(cell, camera) < 0) {
    throw config::ConfigError(pose.string(), "camera",
                              "calibrated through camera '" + camera + "', which cell '" +
                                  cell.name +
                                  "' does not have (its cameras: " + config::cameraNames(cell) +
                                  "): recalibrate the projector in this cell");
  }
  if (!ext.table_plane) return;
  // Limits of calib::TableCheckOptions' PASS: what a calibrated camera's view of the table
  // passes with.
  constexpr double kHeightTolerance = 0.01;  // [m]
  constexpr double kTiltTolerance = 0.5;     // [deg]
  const Eigen::Vector4d& p = *ext.table_plane;
  const auto& g = cell.workspace.grid;
  const double x = g.origin_x + 0.5 * g.width * g.cell_size;
  const double y = g.origin_y + 0.5 * g.height * g.cell_size;
  const double z = -(p[3] + p[0] * x + p[1] * y) / p[2];
  const double tilt = std::acos(std::min(1.0, p[2])) * 180.0 / M_PI;
  const double expected = cell.workspace.table_height;
  if (std::abs(z - expected) > kHeightTolerance || tilt > kTiltTolerance) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "the table homography maps a table at z = %.3f m tilted %.2f deg at the grid's "
                  "centre; cell '%s' has its table at z = %.3f m (limits %.2f m, %.1f deg): "
                  "recalibrate the projector in this cell",
                  z, tilt, cell.name.c_str(), expected, kHeightTolerance, kTiltTolerance);
    throw config::ConfigError(pose.string(), "table_plane", why);
  }
}

}  // namespace

calib::ProjectorResult loadProjectorCalibration(const std::filesystem::path& file,
                                                const config::CellConfig* cell) {
  const config::CameraFile cam = config::loadCameraFile(file);
  if (!cam.has_image_size)
    throw config::ConfigError(file.string(), "image_width",
                              "missing: the projector's resolution is needed to draw for it");
  const std::filesystem::path pose = projectorPoseFile(file);
  if (!std::filesystem::exists(pose))
    throw config::ConfigError(pose.string(), "T_robot_projector",
                              "missing file: `cellguard calibrate projector --out " +
                                  file.string() + "` writes it beside the intrinsics");
  const config::ExtrinsicsFile ext = config::loadExtrinsicsFile(pose, "T_robot_projector");
  if (!ext.table_homography)
    throw config::ConfigError(pose.string(), "H_projector_table",
                              "missing: the table homography is needed to draw on the table");
  calib::ProjectorResult r;
  r.intrinsics = cam.intrinsics;
  r.T_robot_projector = ext.transform;
  r.H_projector_table = *ext.table_homography;
  if (ext.table_plane) r.table_plane = *ext.table_plane;
  r.rms_px = ext.metadata.rms_reprojection_px;
  if (!r.H_projector_table.allFinite() || std::abs(r.H_projector_table.determinant()) < 1e-12)
    throw config::ConfigError(pose.string(), "H_projector_table", "singular or not finite");
  if (cell) checkIdentity(pose, ext, *cell);
  return r;
}

void checkProjectorForCell(const std::filesystem::path& file, const config::CellConfig& cell) {
  loadProjectorCalibration(file, &cell);
}

void saveProjectorCalibration(const std::filesystem::path& file, const calib::ProjectorResult& c) {
  config::saveCameraOpenCv(file, c.intrinsics);
  config::saveExtrinsics(projectorPoseFile(file), c.T_robot_projector,
                         {"synthetic", 0, c.rms_px, -1, -1, ""}, "T_robot_projector",
                         c.H_projector_table, c.table_plane);
}

}  // namespace cellguard::ui::projector
