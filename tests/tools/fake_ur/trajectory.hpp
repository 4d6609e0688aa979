#pragma once

#include <array>
#include <string>
#include <vector>

namespace cellguard::fake_ur {

/// A joint trajectory from a dataset's joints.csv (header `timestamp,q1,...,q6,gripper,
/// carried_object`; timestamps increasing, seconds; angles in rad) or a scenario's robot script.
/// Trajectory time is the file's timestamp axis: it starts at the first row and ends at the last.
class Trajectory {
 public:
  /// Throws std::runtime_error naming the file and line for a missing file, a bad header or row.
  static Trajectory load(const std::string& path);
  /// A scenario's robot script played without stops (the simulator's joint readings); throws
  /// config::ConfigError for a bad scenario. In trajectory_scenario.cpp (links the simulator).
  static Trajectory fromScenario(const std::string& path);

  double startTime() const { return rows_.front().t; }
  double endTime() const { return rows_.back().t; }
  /// Joint angles at trajectory time `t`, linear between rows, held beyond the ends.
  std::array<double, 6> at(double t) const;
  /// Joint velocities [rad/s of trajectory time] of the segment holding `t`; 0 beyond the ends.
  std::array<double, 6> velocityAt(double t) const;

 private:
  struct Row {
    double t;
    std::array<double, 6> q;
  };
  std::size_t segment(double t) const;  ///< index i with rows_[i].t <= t < rows_[i+1].t
  std::vector<Row> rows_;
};

}  // namespace cellguard::fake_ur
