#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "app/ui/ui_frame.hpp"

namespace cellguard::ui::web {

/// Keeps an offline run's snapshots (`cellguard process --serve`) for the dashboard's replay
/// page (/replay, with a time slider): one snapshot per `period_s` of monitor time and every
/// snapshot with events, encoded as the live dashboard's frame messages. For offline runs
/// only: publish() encodes the snapshot on the caller's thread (about a millisecond for a
/// 160 x 160 grid), which a live loop must not pay.
class RecordingSink : public UiSink {
 public:
  struct Options {
    double period_s = 0.1;          ///< [s, monitor time] between kept snapshots without events
    std::size_t max_frames = 3000;  ///< when reached, every other eventless snapshot is dropped
                                    ///< and the period doubles (a long run stays bounded)
    std::string cell_name;
    double robot_margin = 0.10;            ///< ω [m]
    double danger_margin = 0.25;           ///< Δω [m]
    std::vector<Eigen::Vector3d> markers;  ///< [m] the AR registration markers of the run
  };
  explicit RecordingSink(Options options);

  void publish(std::shared_ptr<const UiFrame> frame) override;
  /// Every frame: the feed builds a snapshot per frame, and this sink thins them by monitor time.
  double maxRateHz() const override { return 1e6; }
  live::LinkHealth health() const override;
  void close() override {}

  std::size_t frames() const { return frames_.size(); }
  /// {"cell": the cell message, "frames": [frame messages with their events]}.
  std::string document() const;

 private:
  struct Kept {
    std::string json;
    double time;
    bool events;
  };
  void thin();

  Options options_;
  std::string cell_;
  std::vector<Kept> frames_;
  double period_;
  double last_time_ = -1e300;
};

}  // namespace cellguard::ui::web
