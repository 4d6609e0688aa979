#pragma once

#include <string>
#include <vector>

#include "geometry/camera_config.hpp"
#include "geometry/grid_config.hpp"

namespace cellguard::geometry {

/// Fingerprints that tie saved state (a learnt background) to the cell and camera it belongs
/// to: 16 hex digits of the 64-bit FNV-1a hash of a canonical text of the values, at fixed
/// precision (0.1 mm for lengths, 1e-6 for rotation matrix entries, 0.001 px for intrinsics),
/// so that the same cell gives the same fingerprint on every machine and a change of a tenth of
/// a millimetre, a few microradians or a thousandth of a pixel gives another. Not a security
/// measure against a deliberate forger: it catches the wrong file, not a crafted one.

/// The workspace grid (origin, cell size, size) and the table's height and the height band.
std::string workspaceFingerprint(const GridConfig& grid, double table_height, double max_height);

/// The camera: its name, intrinsics (size, focal lengths, principal point, distortion) and its
/// pose in the robot frame.
std::string cameraFingerprint(const CameraConfig& camera);

/// Several cameras watching one workspace: the camera fingerprint of the first alone, else the
/// hash of all their fingerprints in order (another camera, or the same ones in another order,
/// gives another).
std::string cameraFingerprint(const std::vector<CameraConfig>& cameras);

/// What a background `.bt` carries: "workspace=<16 hex> camera=<16 hex>".
std::string backgroundIdentity(const GridConfig& grid, double table_height, double max_height,
                               const CameraConfig& camera);
/// The same for a background fused from several cameras (cameraFingerprint of all of them).
std::string backgroundIdentity(const GridConfig& grid, double table_height, double max_height,
                               const std::vector<CameraConfig>& cameras);

/// Why two background identities differ ("the workspace grid or table", "the camera's
/// calibration or name", both), or empty when they are equal.
std::string identityDifference(const std::string& saved, const std::string& expected);

}  // namespace cellguard::geometry
