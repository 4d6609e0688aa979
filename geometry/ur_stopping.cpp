#include "geometry/ur_stopping.hpp"

namespace cellguard::geometry {

namespace {

// UR5 CB3 user manual v3.4.5: a safeguard stop is a category 2 stop; braking starts within
// 24 ms; the speed is monitored against a ramp from its maximum to zero over 500 ms.
constexpr double kCb3BrakeOnset = 0.024;  // [s]
constexpr double kCb3Ramp = 0.5;          // [s]

}  // namespace

std::optional<UrStopping> urSafeguardStop(UrModel model, double tool_speed) {
  const double v = tool_speed > 0.0 ? tool_speed : 0.0;
  UrStopping s;
  s.stop_time = kCb3BrakeOnset + kCb3Ramp;
  // Full speed until braking starts, then at most the monitored linear ramp.
  s.stop_distance = v * kCb3BrakeOnset + v * kCb3Ramp / 2.0;
  switch (model) {
    case UrModel::kUR5:
      s.verified = true;
      s.source = "UR5 CB3 manual v3.4.5: safeguard stop = cat. 2, braking <= 24 ms, 500 ms ramp";
      return s;
    case UrModel::kUR3:
    case UrModel::kUR10:
      s.verified = false;
      s.source = "CB3 safeguard stop as in the UR5 CB3 manual v3.4.5 (unverified for " +
                 toString(model) + ")";
      return s;
    default:
      return std::nullopt;  // e-Series: graphs only; the cell states its configured limits
  }
}

}  // namespace cellguard::geometry
