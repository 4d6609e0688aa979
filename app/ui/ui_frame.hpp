#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/live/live_io.hpp"
#include "config/cell_config.hpp"
#include "geometry/grid_config.hpp"
#include "perception/button_config.hpp"
#include "perception/monitor.hpp"

namespace cellguard::ui {

/// How a virtual button is drawn for the operator.
enum class ButtonLook {
  kIdle,        ///< nothing on it
  kTouched,     ///< covered this frame, not yet for the debounce time
  kHeld,        ///< covered for the debounce time (a pair's member waits for the other)
  kObstructed,  ///< covered for longer than obstruction_time: gives no command
  kFired,       ///< its command fired in this snapshot's frame
};
const char* toString(ButtonLook look);

/// One virtual button as the operator sees it.
struct ButtonView {
  std::string name;
  perception::ButtonKind kind = perception::ButtonKind::kGo;
  ButtonLook look = ButtonLook::kIdle;
  double coverage = 0.0;  ///< share of its cells covered [0, 1]
  double x = 0.0;         ///< [m, robot frame] its centre on the table
  double y = 0.0;
  double radius = 0.0;  ///< [m]
};

/// A still region waiting for CONFIRM.
struct RegionView {
  int cluster = -1;        ///< index into UiFrame::clusters
  std::vector<int> cells;  ///< row-major grid indices
  bool pressed = false;    ///< a CONFIRM button is touched now: drawn filled
};

/// One snapshot of everything the operator's views show (the projected table UI, the web
/// dashboard, the AR view), taken on the monitor loop's thread after a decision was sent, and
/// then read-only: views on other threads share it through a shared_ptr<const UiFrame>.
/// Grid masks are row-major over `grid` (cell (ix, iy) at iy * width + ix, x along the row) and
/// always hold width × height cells (all 0, heights NaN, before the monitor's first frame).
struct UiFrame {
  std::uint64_t seq = 0;    ///< +1 per snapshot
  std::uint64_t frame = 0;  ///< the latest frame seen
  double time = 0.0;        ///< [s, monitor clock] of that frame (or the tick/command after it)
  perception::SafetyState state = perception::SafetyState::kHalt;
  std::vector<std::string> reasons;  ///< why not RUN (perception::toString of each reason, and
                                     ///< a link's hold), empty in RUN
  bool learning = false;             ///< still building the background
  double min_distance = -1.0;        ///< nearest change to the robot [m]; -1: none or unknown
  double speed_fraction = 0.0;       ///< [0, 1] allowed share of programmed speed
  double latency_ms = -1.0;          ///< arrival to permit of the latest frame; -1: offline
  double latency_p50_ms = -1.0;      ///< over the run so far; -1: offline
  double latency_p99_ms = -1.0;
  double fps = 0.0;  ///< frames processed per second, about the last second

  geometry::GridConfig grid;
  std::vector<std::uint8_t> danger;   ///< 1: the cell is in Z_d
  std::vector<std::uint8_t> robot;    ///< 1: the cell is in Z_r
  std::vector<std::uint8_t> changes;  ///< 1: a change attributed to a person (M_h)
  std::vector<std::uint8_t> hidden;   ///< 1: hidden from the camera by the arm
  std::vector<float> heights;         ///< the current height I [m, robot z]; NaN: unseen
  double table_height = 0.0;          ///< [m, robot z]
  std::vector<perception::ClusterSummary> clusters;
  std::vector<RegionView> confirm;
  std::vector<ButtonView> buttons;
  /// The events since the previous snapshot (state changes, presses, refusals), oldest first.
  std::vector<perception::Event> events;

  live::LinkHealth camera;              ///< empty name offline
  std::vector<live::LinkHealth> links;  ///< robot links
};

/// An operator view fed with snapshots. Views run their own threads (a window, a server): the
/// monitor loop only hands snapshots over and collects commands, so no view can slow or block
/// the per-frame path.
class UiSink {
 public:
  virtual ~UiSink() = default;

  /// Takes one snapshot. Must return within microseconds and never block on a client, a
  /// display or a disk: a busy view keeps only the newest snapshot. Never throws.
  virtual void publish(std::shared_ptr<const UiFrame> frame) = 0;

  /// The highest rate [Hz] this view wants snapshots at; building one copies the grid, so the
  /// loop builds them no faster than the fastest view asks.
  virtual double maxRateHz() const = 0;

  /// Commands from the view since the previous call. Only STOP is ever obeyed from a view
  /// (nothing on a screen can make the robot move: GO, CONFIRM and ENABLE stay with the table
  /// buttons); the loop drops any other kind and logs it. Never throws.
  virtual std::vector<perception::Command> takeCommands() { return {}; }

  /// For the progress line and `--status`.
  virtual live::LinkHealth health() const = 0;

  /// Stops the view's threads and flushes what it writes. Idempotent.
  virtual void close() = 0;
};

/// What the loop knows beside the monitor when it takes a snapshot.
struct UiContext {
  std::uint64_t frame = 0;
  double time = 0.0;
  std::vector<std::string> reasons;
  double min_distance = -1.0;
  double speed_fraction = 0.0;
  double latency_ms = -1.0;
  double latency_p50_ms = -1.0;
  double latency_p99_ms = -1.0;
  double fps = 0.0;
  perception::SafetyState state = perception::SafetyState::kHalt;  ///< as sent to the robot
  std::vector<perception::Event> events;  ///< since the previous snapshot, oldest first
  geometry::GridConfig grid;              ///< the cell's workspace grid
  double table_height = 0.0;              ///< [m, robot z]
  live::LinkHealth camera;
  std::vector<live::LinkHealth> links;
};

/// Builds a snapshot from the monitor's state after its latest frame. `result` is that frame's
/// result (its confirm requests and clusters), or null between frames (the previous ones are
/// then show none). `buttons` are the cell's (their place and size, in the order
/// Monitor::buttons() reports them); a button with a press event among `context.events` is
/// drawn as fired.
std::shared_ptr<UiFrame> makeUiFrame(const perception::Monitor& monitor,
                                     const std::vector<config::NamedButton>& buttons,
                                     const perception::FrameResult* result, UiContext context);

}  // namespace cellguard::ui
