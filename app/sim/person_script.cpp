#include "app/sim/person_script.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cellguard::sim {
namespace {

constexpr double kSpread = 0.12;     // half the distance between two hands on one box [m]
constexpr double kStepLength = 0.7;  // one leg swing per this walked distance [m]
constexpr double kPi = 3.14159265358979323846;

std::array<bool, 2> sidesOf(const std::string& hand) {
  if (hand == "both") return {true, true};
  return {hand == "left", hand == "right"};
}

double orDefault(double value, double fallback) { return value > 0.0 ? value : fallback; }

}  // namespace

PersonScript::PersonScript(const config::PersonScriptConfig& script, const config::CellConfig& cell,
                           const PersonBody& body, double floor_z, double table_z,
                           SignalBoard* signals)
    : script_(script),
      cell_(cell),
      signals_(signals),
      person_(body, floor_z),
      table_z_(table_z),
      present_(script.present) {
  for (const auto& a : script_.actions) checkSignals(a);
  person_.setBase({script.start[0], script.start[1]}, script.yaw);
  if (!script.carrying.empty()) {
    held_ = script.carrying;
    for (int s = 0; s < 2; ++s) {
      hands_[s].active = true;
      hands_[s].pos = hands_[s].goal = carryPosition(s);
      person_.setHand(static_cast<Hand>(s), &hands_[s].pos);
    }
  }
}

void PersonScript::checkSignals(const config::PersonActionConfig& a) const {
  if (!signals_ && (a.type == "signal" || a.type == "wait"))
    throw std::invalid_argument("PersonScript: a '" + a.type + "' action without a signal board");
}

void PersonScript::append(const config::PersonActionConfig& action) {
  checkSignals(action);
  script_.actions.push_back(action);
}

Eigen::Vector3d PersonScript::sideOffset(int side, double spread) const {
  const double y = person_.yaw();
  const Eigen::Vector3d left(-std::sin(y), std::cos(y), 0.0);
  return (side == 0 ? spread : -spread) * left;
}

Eigen::Vector3d PersonScript::carryPosition(int side) const {
  const double y = person_.yaw();
  const Eigen::Vector3d f(std::cos(y), std::sin(y), 0.0);
  const Eigen::Vector3d base(person_.base().x(), person_.base().y(),
                             person_.floorZ() + person_.body().hip_height + 0.15);
  return base + 0.35 * f + sideOffset(side, kSpread);
}

MovableObject* PersonScript::find(std::vector<MovableObject>& objects,
                                  const std::string& name) const {
  for (auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

const config::NamedButton* PersonScript::button(const std::string& name) const {
  for (const auto& b : cell_.buttons)
    if (b.name == name) return &b;
  return nullptr;
}

void PersonScript::moveHand(int side, const Eigen::Vector3d& goal, double speed) {
  HandMotion& h = hands_[side];
  if (!h.active) h.pos = person_.handPosition(static_cast<Hand>(side));
  h.active = true;
  h.to_rest = false;
  h.goal = goal;
  h.speed = speed;
}

void PersonScript::retractHand(int side, double speed) {
  if (!held_.empty()) {
    moveHand(side, carryPosition(side), speed);
    return;
  }
  if (!hands_[side].active) return;
  hands_[side].to_rest = true;
  hands_[side].speed = speed;
}

bool PersonScript::stepHands(double dt) {
  bool done = true;
  for (int s = 0; s < 2; ++s) {
    HandMotion& h = hands_[s];
    if (!h.active) continue;
    if (h.to_rest) h.goal = person_.restPosition(static_cast<Hand>(s));
    const Eigen::Vector3d delta = h.goal - h.pos;
    const double step = h.speed * dt;
    if (delta.norm() <= step) {
      h.pos = h.goal;
      if (h.to_rest) h.active = false;
    } else {
      h.pos += delta.normalized() * step;
      done = false;
    }
    person_.setHand(static_cast<Hand>(s), h.active ? &h.pos : nullptr);
  }
  return done;
}

bool PersonScript::stepWalk(double dt) {
  const Eigen::Vector2d delta = walk_goal_ - person_.base();
  const double step = walk_speed_ * dt;
  const bool arrived = delta.norm() <= step;
  const Eigen::Vector2d next =
      arrived ? walk_goal_ : Eigen::Vector2d(person_.base() + delta.normalized() * step);
  gait_ = arrived ? 0.0 : gait_ + (next - person_.base()).norm() / kStepLength * kPi;
  person_.setBase(next, person_.yaw());
  person_.setGaitPhase(gait_);
  for (int s = 0; s < 2; ++s)
    if (hands_[s].active && !held_.empty()) hands_[s].pos = hands_[s].goal = carryPosition(s);
  stepHands(dt);
  return arrived;
}

void PersonScript::startAction(std::vector<MovableObject>& objects) {
  const auto& a = script_.actions[index_];
  const auto sides = sidesOf(a.hand);
  const double hand_speed = orDefault(a.speed, speeds_.hand);
  if (a.type == "walk" || a.type == "leave") {
    walk_goal_ = a.type == "walk" || a.to_xy != std::array<double, 2>{0, 0}
                     ? Eigen::Vector2d(a.to_xy[0], a.to_xy[1])
                     : Eigen::Vector2d(person_.base().x(), 3.0);
    walk_speed_ = orDefault(a.speed, speeds_.walk);
    present_ = true;
  } else if (a.type == "reach") {
    for (int s = 0; s < 2; ++s)
      if (sides[s])
        moveHand(s, a.to + (sides[0] && sides[1] ? sideOffset(s, 0.1) : Eigen::Vector3d::Zero()),
                 hand_speed);
  } else if (a.type == "retract") {
    for (int s = 0; s < 2; ++s)
      if (sides[s] || a.hand == "both") retractHand(s, hand_speed);
  } else if (a.type == "place" || a.type == "take") {
    MovableObject* o = find(objects, a.object);
    const Eigen::Vector3d top =
        a.type == "place"
            ? Eigen::Vector3d(a.to_xy[0], a.to_xy[1], table_z_ + 2 * o->box.half_extents.z())
            : Eigen::Vector3d(o->box.pose.translation() +
                              o->box.half_extents.z() * Eigen::Vector3d::UnitZ());
    const double r = person_.body().hand_radius;
    for (int s = 0; s < 2; ++s)
      moveHand(s, top + Eigen::Vector3d(0, 0, r) + sideOffset(s, kSpread),
               orDefault(a.speed, speeds_.place));
  } else if (a.type == "install") {
    const MovableObject* o = find(objects, a.object);
    const Eigen::Vector3d top =
        o->box.pose.translation() +
        (o->box.half_extents.z() + person_.body().hand_radius) * Eigen::Vector3d::UnitZ();
    moveHand(a.hand == "left" ? 0 : 1, top, hand_speed);
  } else if (a.type == "signal") {
    signals_->raise(a.signal, time_);
  } else if (a.type == "press") {
    const int side = a.hand == "left" ? 0 : 1;
    auto target = [&](const config::NamedButton& b) {
      const auto& c = b.button;
      return Eigen::Vector3d(c.x, c.y,
                             table_z_ + c.min_height + 0.3 * (c.max_height - c.min_height));
    };
    moveHand(side, target(*button(a.button)), hand_speed);
    if (!a.with.empty()) moveHand(1 - side, target(*button(a.with)), hand_speed);
  }
}

bool PersonScript::stepAction(double dt, std::vector<MovableObject>& objects) {
  const auto& a = script_.actions[index_];
  phase_time_ += dt;
  if (a.type == "walk") return stepWalk(dt);
  if (a.type == "leave") {
    if (!stepWalk(dt)) return false;
    present_ = false;
    return true;
  }
  if (a.type == "hold") return phase_time_ >= a.duration;
  if (a.type == "signal") return true;
  if (a.type == "wait") return signals_->raised(a.signal);
  const double hand_speed = orDefault(a.speed, speeds_.hand);
  if (a.type == "reach" || a.type == "retract") return stepHands(dt);
  if (a.type == "install") {
    if (phase_ == 0 && stepHands(dt)) phase_ = 1, phase_time_ = 0.0;
    if (phase_ == 1 && phase_time_ >= a.duration) {
      // The part travelled inside the hand; it is in place when the hand lets go.
      find(objects, a.object)->in_scene = true;
      phase_ = 2;
      retractHand(a.hand == "left" ? 0 : 1, hand_speed);
    }
    return phase_ == 2 && stepHands(dt);
  }
  if (a.type == "press") {
    if (phase_ == 0 && stepHands(dt)) phase_ = 1, phase_time_ = 0.0;
    const double hold = a.duration > 0 ? a.duration : button(a.button)->button.debounce + 0.4;
    if (phase_ == 1 && phase_time_ >= hold) {
      phase_ = 2;
      for (int s = 0; s < 2; ++s) retractHand(s, hand_speed);
    }
    return phase_ == 2 && stepHands(dt);
  }
  // place / take: reach the box, hand it over, bring the hands back.
  if (phase_ == 0 && stepHands(dt)) {
    MovableObject* o = find(objects, a.object);
    if (a.type == "place") {
      o->box.pose.translation() =
          Eigen::Vector3d(a.to_xy[0], a.to_xy[1], table_z_ + o->box.half_extents.z());
      o->holder = Holder::kNone;
      held_.clear();
    } else {
      const Eigen::Vector3d mid = (hands_[0].pos + hands_[1].pos) / 2;
      held_ = o->name;
      held_offset_ = o->box.pose.translation() - mid;
      o->holder = Holder::kPerson;
    }
    phase_ = 1;
    for (int s = 0; s < 2; ++s) retractHand(s, orDefault(a.speed, speeds_.place));
  }
  return phase_ == 1 && stepHands(dt);
}

void PersonScript::syncHeld(std::vector<MovableObject>& objects) {
  if (held_.empty()) return;
  MovableObject* o = find(objects, held_);
  if (o == nullptr) return;
  if (o->holder != Holder::kPerson) {
    o->holder = Holder::kPerson;
    held_offset_ = Eigen::Vector3d(0, 0, -(o->box.half_extents.z() + person_.body().hand_radius));
  }
  // The commanded hand points, not the reach-limited ones, so the box never jumps on hand-over.
  o->box.pose.translation() = (hands_[0].pos + hands_[1].pos) / 2 + held_offset_;
}

void PersonScript::advance(double t, double dt, std::vector<MovableObject>& objects) {
  time_ = t;
  if (index_ < script_.actions.size() && !started_ && t >= script_.actions[index_].at) {
    started_ = true;
    phase_ = 0;
    phase_time_ = 0.0;
    startAction(objects);
  }
  if (started_ && stepAction(dt, objects)) {
    started_ = false;
    ++index_;
  } else if (!started_) {
    stepHands(dt);
  }
  syncHeld(objects);
}

}  // namespace cellguard::sim
