#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "app/sim/projector_light.hpp"
#include "app/sim/renderer.hpp"
#include "app/sim/scene.hpp"
#include "geometry/camera.hpp"

namespace cellguard::sim {

/// A printed calibration chessboard on one face of a thin plate of the scene: `cols` x `rows`
/// inner corners, squares of side `square`, a white margin around them. Board frame (OpenCV's):
/// origin at the print's centre, x along the rows of corners, y down the columns, z into the
/// plate (the print faces -z); inner corner (i, j) lies at ((i - (cols - 1) / 2) * square,
/// (j - (rows - 1) / 2) * square, 0), and the outer square beside corner (0, 0) is dark, the
/// order calib::detectChessboard reports them in.
struct PrintedBoard {
  std::uint16_t id = 0;                                             ///< its object id in the scene
  Eigen::Isometry3d T_robot_board = Eigen::Isometry3d::Identity();  ///< [m]
  int cols = 9;
  int rows = 6;
  double square = 0.04;      ///< [m]
  double margin = 0.03;      ///< white border beyond the outer squares [m]
  double thickness = 0.005;  ///< of the plate [m]

  /// The plate's edges along x, y, z [m].
  Eigen::Vector3d plateSize() const;
  /// The plate as a box of the scene (its centre half a thickness behind the print, along +z).
  geometry::OrientedBox plate() const;
  /// Inner corners in the robot frame, row by row (i fastest) [m].
  std::vector<Eigen::Vector3d> corners() const;
  /// Reflectance of the print at board-frame (x, y) [m]: dark squares, light squares, margin.
  float albedoAt(double x, double y) const;
};

/// How bright surfaces look to the simulated time-of-flight camera's amplitude (IR) image.
struct IrConfig {
  double gain = 3400.0;        ///< amplitude of a white (albedo 1) surface facing the camera at 1 m
  double matte_albedo = 0.55;  ///< table, floor, fixtures, robot, person
  double dark_albedo = 0.12;   ///< Material::kDark
  double noise_sigma = 12.0;   ///< additive Gaussian noise [amplitude units]
  double ambient = 30.0;       ///< floor of the amplitude where something is hit
};

/// Renders the amplitude ("IR") image a Kinect V2-like camera delivers beside its depth, with the
/// same pixels: albedo x |cos incidence| / depth^2 x gain plus noise, 0 where nothing is hit,
/// printed boards drawn from their squares, plus albedo x the light of `projector` when one is
/// given (prepared for this scene). `render` is the exact render of `scene` from `camera`.
/// Deterministic for a given `rng` state.
void renderIr(const RenderImage& render, const geometry::PinholeCamera& camera, const Scene& scene,
              const std::vector<PrintedBoard>& boards, const IrConfig& config, std::mt19937& rng,
              std::vector<std::uint16_t>& out, const ProjectorLight* projector = nullptr);

}  // namespace cellguard::sim
