#include "app/robot/modbus/modbus_map.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::robot::modbus_map {
namespace {

// A non-negative quantity in register units: NaN or negative is unknown, large values saturate
// just below the "unknown" code so that a PLC never mistakes a far reading for no reading.
std::uint16_t saturate(double value_in_units) {
  if (!std::isfinite(value_in_units) || value_in_units < 0.0) {
    return value_in_units > 0.0 ? kUnknown - 1 : kUnknown;  // +inf: far; NaN, <0: unknown
  }
  return static_cast<std::uint16_t>(std::min(std::round(value_in_units), double{kUnknown - 1}));
}

}  // namespace

OutputTables initialTables() {
  OutputTables tables;
  tables.safe_to_move = false;
  tables.input[kStateCode] = static_cast<std::uint16_t>(perception::SafetyState::kHalt);
  tables.input[kMinDistanceMm] = kUnknown;
  tables.input[kFrameAgeMs] = kUnknown;
  return tables;
}

OutputTables encodeDecision(const live::Decision& decision, double frame_age) {
  OutputTables tables;
  const bool run = decision.state == perception::SafetyState::kRun;
  // The permit needs both: a decision that claims may_move in a stopped state is refused.
  tables.safe_to_move = decision.may_move && run;
  tables.input[kStateCode] = static_cast<std::uint16_t>(decision.state);
  tables.input[kReasonsLow] = static_cast<std::uint16_t>(decision.reasons & 0xffffu);
  tables.input[kReasonsHigh] = static_cast<std::uint16_t>(decision.reasons >> 16);
  tables.input[kHeartbeat] = static_cast<std::uint16_t>(decision.seq & 0xffffu);
  tables.input[kMinDistanceMm] =
      decision.min_distance < 0.0 ? kUnknown : saturate(decision.min_distance * 1000.0);
  const double speed = std::isfinite(decision.speed_fraction) ? decision.speed_fraction : 0.0;
  tables.input[kSpeedPermille] =
      tables.safe_to_move
          ? static_cast<std::uint16_t>(std::round(std::clamp(speed, 0.0, 1.0) * 1000.0))
          : 0;
  tables.input[kFrameAgeMs] = frame_age < 0.0 ? kUnknown : saturate(frame_age * 1000.0);
  return tables;
}

}  // namespace cellguard::robot::modbus_map
