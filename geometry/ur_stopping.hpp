#pragma once

#include <optional>
#include <string>

#include "geometry/kinematics.hpp"

namespace cellguard::geometry {

/// How long a UR arm takes to stand still after a protective (safeguard) stop, and how far its
/// tool travels meanwhile, as far as UR's published data goes (docs/separation.md):
///
/// - CB3 (ur3, ur5, ur10): a safeguard stop is a stop category 2. Braking starts within 24 ms and
///   the safety system monitors the speed against a ramp from the current maximum to zero over
///   500 ms, so T_s <= 0.024 + 0.5 = 0.524 s and the tool's travel is at most
///   v·0.024 + v·0.5/2 at tool speed v (UR5 CB3 user manual v3.4.5). The UR5 manual's only
///   stopping table (Appendix A, stop category 0, 100 % extension, 183°/s, 5 kg: shoulder
///   0.70 rad in 530 ms) is the worst case of a category 0 stop, not of a safeguard stop. The
///   same figures for the CB3 UR3 and UR10 are assumed from the shared controller: unverified.
/// - e-Series (ur3e, ur5e, ur10e, ur16e): UR publishes category 0/1/2 stopping data only as
///   graphs (no numbers). The controller's Stopping Time Limit and Stopping Distance Limit are
///   configurable (tolerances 50 ms / 40 mm): the cell must state those limits; no table entry.
struct UrStopping {
  double stop_time = 0.0;      ///< T_s [s], stop command to standstill
  double stop_distance = 0.0;  ///< S_s [m], the tool's travel meanwhile at the given speed
  bool verified = false;       ///< false when the figure is assumed for this model (see above)
  std::string source;          ///< where the figures come from, for reports
};

/// The stopping data of `model` for a tool moving at `tool_speed` [m/s] (>= 0), or nullopt when
/// UR publishes no numbers for the model (the e-Series).
std::optional<UrStopping> urSafeguardStop(UrModel model, double tool_speed);

}  // namespace cellguard::geometry
