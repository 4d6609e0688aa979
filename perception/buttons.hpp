#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "perception/button_config.hpp"
#include "perception/change_detection.hpp"
#include "perception/safety_state.hpp"

namespace cellguard::perception {

/// One button's state after a frame.
struct ButtonStatus {
  std::string name;
  ButtonKind kind = ButtonKind::kGo;
  double coverage = 0.0;     ///< share of its cells covered by a change in its height band
  bool touched = false;      ///< coverage >= min_coverage this frame
  bool held = false;         ///< touched continuously for the debounce time
  bool obstructed = false;   ///< touched continuously for longer than obstruction_time
  double touched_since = 0;  ///< when the current touch began [s]; meaningless untouched
  int cluster = -1;          ///< the change cluster pressing it, -1 when not touched
};

/// What the buttons did in one frame.
struct PanelOutput {
  std::vector<Command> commands;        ///< commands that fired
  std::vector<std::string> presses;     ///< buttons that became held (STOP: touched)
  std::vector<std::string> obstructed;  ///< buttons that became obstructed this frame
  bool stop_obstructed = false;         ///< a STOP button is obstructed now
};

/// Two buttons of a pair must be touched within this of each other [s] (ISO 13851 type III:
/// synchronous actuation).
constexpr double kSynchronousWindow = 0.5;

/// The table's virtual buttons. A press is a change cluster over a button, within its height
/// band above the modelled surface, covering at least min_coverage of its cells. STOP fires on
/// the first frame it is touched. ENABLE with GO (kResume) or with CONFIRM (kConfirm) is a
/// two-hand control after ISO 13851 type III: the two buttons are pressed by different
/// clusters, touched within kSynchronousWindow of each other, held together for their
/// debounce time, and both released before they give another command. A button touched for
/// longer than its obstruction_time is obstructed (something left on it): it gives no command
/// until it is released.
class ButtonPanel {
 public:
  ButtonPanel(const geometry::WorkspaceGrid& grid, std::vector<std::string> names,
              std::vector<ButtonConfig> buttons);

  /// Updates every button from this frame (heights [m], NaN = unknown; time t [s]), sets
  /// cluster_is_press[k] = 1 for clusters that touch a button, and fills `out`.
  void update(const ChangeClusters& clusters, const std::vector<float>& current,
              const std::vector<float>& model, double t,
              std::vector<std::uint8_t>& cluster_is_press, PanelOutput& out);

  const std::vector<ButtonStatus>& status() const { return status_; }

 private:
  void updateButton(size_t b, const ChangeClusters& clusters, const std::vector<float>& current,
                    const std::vector<float>& model, double t, PanelOutput& out);
  /// Fires `kind` when an ENABLE and a `partner` button form a two-hand press.
  void firePair(ButtonKind partner, CommandKind kind, const char* source, PanelOutput& out);

  std::vector<ButtonConfig> buttons_;
  std::vector<std::vector<int>> cells_;
  std::vector<ButtonStatus> status_;
  std::vector<std::uint8_t> spent_;  ///< per button: its current touch already gave a command
};

}  // namespace cellguard::perception
