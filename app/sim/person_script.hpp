#pragma once

#include <array>
#include <string>
#include <vector>

#include "app/sim/person.hpp"
#include "app/sim/scene.hpp"
#include "app/sim/signals.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"

namespace cellguard::sim {

/// Who holds a movable object.
enum class Holder { kNone, kRobot, kPerson };

/// A box that can be placed, taken or carried (scene objects marked movable and the cell's
/// robot objects). Robot frame, metres.
struct MovableObject {
  std::string name;
  geometry::OrientedBox box;
  Material material = Material::kMatte;
  Holder holder = Holder::kNone;
  bool in_scene = true;  ///< false for a robot object that has no starting pose yet
};

/// Default speeds of the person's actions [m/s].
struct PersonSpeeds {
  double walk = 1.0;
  double hand = 1.0;
  double place = 0.8;
};

/// Runs the person's scripted actions (config::PersonActionConfig) one after another, each no
/// earlier than its `at` time: walking moves the body in a straight line at constant speed
/// (legs swing), reaching moves the hand's centre in a straight line at constant speed, a press
/// puts the hand on the button's centre inside its height band and holds it, place and take
/// move both hands to the box's top and hand the box over, install brings one hand to a hidden
/// part's place, holds it there and the part appears, signal raises a signal and wait waits for
/// one (on `signals`).
class PersonScript {
 public:
  /// `signals`: the board signal and wait actions use (not owned, outlives this); null: none
  /// of the actions may be signal or wait.
  PersonScript(const config::PersonScriptConfig& script, const config::CellConfig& cell,
               const PersonBody& body, double floor_z, double table_z,
               SignalBoard* signals = nullptr);

  /// Advances from time t to t + dt [s]; moves held objects in `objects`.
  void advance(double t, double dt, std::vector<MovableObject>& objects);

  const Person& person() const { return person_; }
  bool present() const { return present_; }
  /// Index of the running action; the number of actions when the script is done.
  size_t actionIndex() const { return index_; }
  /// True when every action so far has run to its end.
  bool idle() const { return index_ >= script_.actions.size(); }
  /// Adds an action at the end of the script (a driver that decides as the run goes, such as
  /// the study's operator model). Its `at` counts as usual: an earlier one starts at once.
  /// Throws std::invalid_argument for a signal or wait action without a board.
  void append(const config::PersonActionConfig& action);
  /// Where the person stands (x, y) [m].
  Eigen::Vector2d position() const { return person_.base(); }

 private:
  struct HandMotion {
    bool active = false;  // false: hanging at rest
    bool to_rest = false;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    Eigen::Vector3d goal = Eigen::Vector3d::Zero();
    double speed = 1.0;
  };
  void checkSignals(const config::PersonActionConfig& action) const;
  void startAction(std::vector<MovableObject>& objects);
  bool stepAction(double dt, std::vector<MovableObject>& objects);
  bool stepHands(double dt);
  bool stepWalk(double dt);
  void moveHand(int side, const Eigen::Vector3d& goal, double speed);
  void retractHand(int side, double speed);
  Eigen::Vector3d carryPosition(int side) const;
  Eigen::Vector3d sideOffset(int side, double spread) const;
  MovableObject* find(std::vector<MovableObject>& objects, const std::string& name) const;
  const config::NamedButton* button(const std::string& name) const;
  void syncHeld(std::vector<MovableObject>& objects);

  config::PersonScriptConfig script_;
  const config::CellConfig& cell_;
  SignalBoard* signals_ = nullptr;
  double time_ = 0.0;
  Person person_;
  double table_z_;
  PersonSpeeds speeds_;
  bool present_;
  size_t index_ = 0;
  bool started_ = false;
  int phase_ = 0;
  double phase_time_ = 0.0;
  std::array<HandMotion, 2> hands_;
  Eigen::Vector2d walk_goal_ = Eigen::Vector2d::Zero();
  double walk_speed_ = 1.0;
  double gait_ = 0.0;
  std::string held_;
  Eigen::Vector3d held_offset_ = Eigen::Vector3d::Zero();
};

}  // namespace cellguard::sim
