#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "perception/change_detection.hpp"
#include "perception/safety_state.hpp"

namespace cellguard::perception {

/// What a virtual button does (paper, section 4.1).
enum class ButtonKind { kGo, kStop, kConfirm, kEnable };

/// "go", "stop", "confirm", "enable"; false when the name is not one of them.
bool parseButtonKind(const std::string& name, ButtonKind& kind);
const char* toString(ButtonKind kind);

/// A virtual button: a disk on the table, pressed by a hand held within a height band above
/// the surface for the debounce time.
struct ButtonConfig {
  ButtonKind kind = ButtonKind::kGo;
  double x = 0.0;             ///< centre in the robot frame [m]
  double y = 0.0;             ///< centre in the robot frame [m]
  double radius = 0.05;       ///< [m], > 0
  double min_height = 0.01;   ///< lowest point of a press above the table surface [m]
  double max_height = 0.20;   ///< highest point of a press above the table surface [m]
  double debounce = 0.3;      ///< how long a press must be held [s]; STOP ignores it
  double min_coverage = 0.3;  ///< share of the button's cells a press must cover, (0, 1]
  double obstruction_time = 5.0;  ///< covered longer than this [s], the button is obstructed:
                                  ///< it gives no command (an obstructed STOP is a FAULT)
};

/// One button's state after a frame.
struct ButtonStatus {
  std::string name;
  ButtonKind kind = ButtonKind::kGo;
  double coverage = 0.0;  ///< share of its cells covered by a change in its height band
  bool touched = false;   ///< coverage >= min_coverage this frame
  bool held = false;      ///< touched continuously for the debounce time
  int cluster = -1;       ///< the change cluster pressing it, -1 when not touched
};

/// The table's virtual buttons. A press is a change cluster over a button, within its height
/// band above the modelled surface, covering at least min_coverage of its cells, held for the
/// debounce time. Combinations become Commands: ENABLE held with GO → kResume, ENABLE held with
/// CONFIRM → kConfirm (the two pressed by different clusters: two hands), STOP touched → kStop at
/// once and alone. Each command fires once per press.
class ButtonPanel {
 public:
  ButtonPanel(const geometry::WorkspaceGrid& grid, std::vector<std::string> names,
              std::vector<ButtonConfig> buttons);

  /// Updates every button from this frame (heights [m], NaN = unknown; time t [s]), sets
  /// cluster_is_press[k] = 1 for clusters that press a button, appends the commands that fire
  /// and a kButton event for each button that became held (or STOP touched).
  void update(const ChangeClusters& clusters, const std::vector<float>& current,
              const std::vector<float>& model, double t,
              std::vector<std::uint8_t>& cluster_is_press, std::vector<Command>& commands,
              std::vector<std::string>& presses);

  const std::vector<ButtonStatus>& status() const { return status_; }

 private:
  bool heldPair(ButtonKind a, ButtonKind b) const;

  std::vector<ButtonConfig> buttons_;
  std::vector<std::vector<int>> cells_;
  std::vector<ButtonStatus> status_;
  std::vector<double> since_;
  bool resume_fired_ = false;
  bool confirm_fired_ = false;
};

}  // namespace cellguard::perception
