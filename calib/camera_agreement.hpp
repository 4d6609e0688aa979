#pragma once

// Do the calibrations of a cell's cameras agree with each other? Each camera's table plane and
// its view of the robot, in the robot frame with its own calibration, compared pair by pair
// (docs/calibration.md, "Several cameras"). Pure computation on depth frames; the command
// `cellguard calibrate cameras` feeds it a recording.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "calib/robot_check.hpp"
#include "calib/table_check.hpp"
#include "geometry/camera.hpp"
#include "geometry/grid.hpp"
#include "geometry/robot_body.hpp"

namespace cellguard::calib {

/// Limits and selections of the camera-to-camera check.
struct CameraAgreementOptions {
  /// The table fit of `calibrate check` (checkTable): table_height, the workspace box (whose
  /// centre is where the plane heights are compared), search band, RANSAC. Its
  /// max_height_error [m] and max_tilt_deg [deg] are the pair limits: the difference of two
  /// cameras' plane heights and the angle between their normals.
  TableCheckOptions table;
  /// Table points must lie farther than this from the robot body [m] (capsules grown by it).
  double table_clearance = 0.05;
  /// The robot's points (robotSurfacePoints): near_distance [m] and min_z [m]; min_z is set to
  /// table_height + 2 cm when not finite, as `calibrate check` does.
  RobotCheckOptions robot;
  double max_robot_median = 0.02;  ///< PASS needs median |Δz| of the robot heights <= this [m]
  double max_robot_offset = 0.02;  ///< PASS needs the horizontal robot offset <= this [m]
  int max_shift_cells = 6;         ///< the offset search tries shifts up to this many cells
  int min_common_cells = 100;      ///< fewer robot cells seen by both is a FAIL
};

/// One camera's table plane in the robot frame, with its own calibration.
struct CameraPlane {
  std::string camera;               ///< its name
  TableCheckResult table;           ///< checkTable on the frames' table pixels; .summary as there
  bool found = false;               ///< enough table points for a plane
  double height_m = 0;              ///< the plane's z at the workspace centre [m]
  Eigen::Vector3d normal{0, 0, 1};  ///< unit, z > 0
  int frames = 0;                   ///< frames of this camera used
  double robot_cells = 0;           ///< mean robot cells per frame
};

/// How two cameras agree.
struct PairAgreement {
  int a = 0, b = 0;           ///< camera indices, a < b
  double height_diff_m = 0;   ///< plane height of a minus b at the workspace centre [m]
  double angle_deg = 0;       ///< angle between the two table normals [deg]
  int common_cells = 0;       ///< robot cells both saw in the same frame set, over all sets
  double robot_median_m = 0;  ///< median |z_a − z_b| over those cells [m]
  double robot_p95_m = 0;     ///< 95th percentile [m]
  /// The xy shift [m] which, added to a's robot cells, best matches b's: (median |Δz| smallest
  /// over whole-cell shifts, refined to a fraction of a cell by a parabola through the
  /// neighbours). Zero shift when the two maps already agree best.
  Eigen::Vector2d robot_offset = Eigen::Vector2d::Zero();
  bool height_pass = false, tilt_pass = false, robot_pass = false, offset_pass = false;
  bool pass = false;  ///< all four
};

/// The whole check.
struct AgreementReport {
  std::vector<CameraPlane> cameras;
  std::vector<PairAgreement> pairs;  ///< every pair (a, b), a < b
  bool pass = false;
  /// Per camera a line, then per pair a table of figure, value, limit and PASS/FAIL, then the
  /// verdict.
  std::string text;
};

/// Accumulates frame sets of a fixed camera rig, then compares the cameras. Not thread-safe.
class CameraAgreement {
 public:
  /// `cameras` at least 2 (std::invalid_argument otherwise); `grid` is the workspace raster the
  /// robot heights are compared on (the monitor's).
  CameraAgreement(const std::vector<geometry::CameraConfig>& cameras,
                  const geometry::WorkspaceGrid& grid, const CameraAgreementOptions& options = {});
  ~CameraAgreement();
  CameraAgreement(const CameraAgreement&) = delete;
  CameraAgreement& operator=(const CameraAgreement&) = delete;

  /// One frame set: depth[k] is camera k's frame (row-major width × height of its camera, 0 =
  /// no measurement; an empty vector = no frame), bodies[k] the robot at that frame's own time.
  /// Table pixels are those whose point lies clear of the grown body; the newest such reading
  /// of each pixel is kept. Robot pixels are rasterised on the grid (highest point per cell).
  /// Throws std::invalid_argument when the sizes do not match the cameras (a caller's error).
  void add(const std::vector<std::vector<uint16_t>>& depth,
           const std::vector<geometry::RobotBody>& bodies);

  /// The planes, the pairs and the verdict over the sets added so far.
  AgreementReport report() const;

 private:
  struct Camera;
  using RobotCells = std::vector<std::pair<int, float>>;  // (cell index, highest z [m])
  PairAgreement comparePair(int a, int b) const;
  Eigen::Vector2d bestShift(int a, int b) const;
  RobotCells robotCells(const Camera& c, const std::vector<uint16_t>& depth,
                        const geometry::RobotBody& body) const;

  geometry::WorkspaceGrid grid_;
  CameraAgreementOptions options_;
  std::vector<Camera> cameras_;
};

/// The pair's figures as table rows (figure, value, limit, PASS/FAIL) under a heading naming
/// both cameras.
std::string pairTable(const PairAgreement& p, const std::string& name_a, const std::string& name_b,
                      const CameraAgreementOptions& options);

}  // namespace cellguard::calib
