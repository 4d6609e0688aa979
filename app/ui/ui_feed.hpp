#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "app/ui/ui_frame.hpp"

namespace cellguard::ui {

/// Feeds the operator's views from the monitor loop: builds a snapshot after a decision when a
/// view is due for one (no faster than the fastest view asks, at once when there are new
/// events), hands it to every view, and collects the views' commands. Called from the monitor
/// loop's thread only; it never blocks on a view.
class UiFeed {
 public:
  UiFeed(const config::CellConfig& cell, std::vector<std::unique_ptr<UiSink>> sinks);
  ~UiFeed();
  UiFeed(const UiFeed&) = delete;
  UiFeed& operator=(const UiFeed&) = delete;

  bool empty() const { return sinks_.empty(); }

  /// Events that happened between frames (watchdog ticks, commands), shown with the next
  /// snapshot, which is then taken at once.
  void addEvents(const std::vector<perception::Event>& events);

  /// After a frame's decision (`result` set) or a tick or command (`result` null: the latest
  /// frame's clusters and confirm regions are shown again). `context` is called only when a
  /// snapshot is due (it may be costly); the events it returns are ignored: the feed adds the
  /// events of `result` and those given to addEvents() since the last snapshot. `force`: take
  /// one now, due or not.
  void update(const perception::Monitor& monitor, const perception::FrameResult* result,
              const std::function<UiContext()>& context, bool force = false);

  /// STOP commands from the views since the previous call; any other kind a view sends is
  /// dropped here (a screen must never make the robot move) with a line on stderr.
  std::vector<perception::Command> takeCommands();

  std::vector<live::LinkHealth> health() const;

  /// Closes every view (idempotent).
  void close();

 private:
  std::vector<config::NamedButton> buttons_;
  geometry::GridConfig grid_;
  double table_height_ = 0.0;
  std::vector<std::unique_ptr<UiSink>> sinks_;
  std::chrono::steady_clock::duration period_{};
  std::chrono::steady_clock::time_point last_{};
  std::vector<perception::Event> pending_;
  perception::FrameResult last_result_;
  bool have_result_ = false;
  std::uint64_t seq_ = 0;
};

}  // namespace cellguard::ui
