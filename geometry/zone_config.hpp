#pragma once

// The zones' configuration, plain data (cellguard_config_types): geometry/zones.hpp computes the
// zone masks from it.

namespace cellguard::geometry {

/// The paper's zone parameters.
struct ZoneConfig {
  double robot_margin = 0.10;   ///< ω: robot zone margin around the body [m], > 0
  double danger_margin = 0.25;  ///< Δω: width of the danger ring around the robot zone [m], > 0
  int disk_segments = 32;       ///< polygon sides used for each control-point disk, >= 8
};

}  // namespace cellguard::geometry
