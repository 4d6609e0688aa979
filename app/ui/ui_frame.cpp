#include "app/ui/ui_frame.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::ui {

using perception::ButtonStatus;

const char* toString(ButtonLook look) {
  switch (look) {
    case ButtonLook::kIdle:
      return "idle";
    case ButtonLook::kTouched:
      return "touched";
    case ButtonLook::kHeld:
      return "held";
    case ButtonLook::kObstructed:
      return "obstructed";
    case ButtonLook::kFired:
      return "fired";
  }
  return "idle";
}

namespace {

bool firedIn(const std::vector<perception::Event>& events, const std::string& name) {
  return std::any_of(events.begin(), events.end(), [&](const perception::Event& e) {
    return e.reason == perception::Reason::kButton && e.detail == name;
  });
}

ButtonLook lookOf(const ButtonStatus& s, bool fired) {
  if (s.obstructed) return ButtonLook::kObstructed;
  if (fired) return ButtonLook::kFired;
  if (s.held) return ButtonLook::kHeld;
  if (s.touched) return ButtonLook::kTouched;
  return ButtonLook::kIdle;
}

std::vector<ButtonView> buttonViews(const perception::Monitor& monitor,
                                    const std::vector<config::NamedButton>& buttons,
                                    const std::vector<perception::Event>& events,
                                    bool& confirm_touched) {
  std::vector<ButtonView> views;
  const std::vector<ButtonStatus>& status = monitor.buttons();
  for (std::size_t i = 0; i < status.size(); ++i) {
    ButtonView v;
    v.name = status[i].name;
    v.kind = status[i].kind;
    v.coverage = status[i].coverage;
    v.look = lookOf(status[i], firedIn(events, v.name));
    if (i < buttons.size()) {
      v.x = buttons[i].button.x;
      v.y = buttons[i].button.y;
      v.radius = buttons[i].button.radius;
    }
    if (v.kind == perception::ButtonKind::kConfirm && status[i].touched) confirm_touched = true;
    views.push_back(std::move(v));
  }
  return views;
}

}  // namespace

std::shared_ptr<UiFrame> makeUiFrame(const perception::Monitor& monitor,
                                     const std::vector<config::NamedButton>& buttons,
                                     const perception::FrameResult* result, UiContext context) {
  auto f = std::make_shared<UiFrame>();
  f->frame = context.frame;
  f->time = context.time;
  f->state = context.state;
  f->reasons = std::move(context.reasons);
  f->learning = monitor.learning();
  f->min_distance = context.min_distance;
  f->speed_fraction = context.speed_fraction;
  f->latency_ms = context.latency_ms;
  f->latency_p50_ms = context.latency_p50_ms;
  f->latency_p99_ms = context.latency_p99_ms;
  f->fps = context.fps;
  const geometry::Zones& zones = monitor.zones();
  f->grid = context.grid;
  const std::size_t cells = static_cast<std::size_t>(f->grid.width) * f->grid.height;
  // Before the first frame the monitor has no zones or heights yet: empty, and unseen.
  const auto mask = [cells](const std::vector<std::uint8_t>& m) {
    return m.size() == cells ? m : std::vector<std::uint8_t>(cells, 0);
  };
  f->danger = mask(zones.danger.data());
  f->robot = mask(zones.robot.data());
  f->changes = mask(monitor.humanChanges());
  f->hidden = mask(monitor.robotHidden());
  f->heights = monitor.currentHeights();
  if (f->heights.size() != cells) f->heights.assign(cells, std::nanf(""));
  f->table_height = context.table_height;
  bool confirm_touched = false;
  f->buttons = buttonViews(monitor, buttons, context.events, confirm_touched);
  if (result) {
    f->clusters = result->clusters;
    for (const perception::ConfirmRequest& r : result->confirm_requests) {
      f->confirm.push_back({r.cluster, r.cells, confirm_touched});
    }
  }
  f->events = std::move(context.events);
  f->camera = std::move(context.camera);
  f->links = std::move(context.links);
  return f;
}

}  // namespace cellguard::ui
