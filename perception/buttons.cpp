#include "perception/buttons.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cellguard::perception {

namespace {
/// Hold times are whole frame periods apart, and a recording keeps timestamps to the
/// microsecond: a press held exactly the debounce time counts whether its times were rounded
/// or not.
constexpr double kTimeTolerance = 1e-6;  // [s]
}  // namespace

ButtonPanel::ButtonPanel(const geometry::WorkspaceGrid& grid, std::vector<std::string> names,
                         std::vector<ButtonConfig> buttons)
    : buttons_(std::move(buttons)),
      cells_(buttons_.size()),
      status_(buttons_.size()),
      spent_(buttons_.size(), 0) {
  for (size_t b = 0; b < buttons_.size(); ++b) {
    const ButtonConfig& cfg = buttons_[b];
    status_[b].name = b < names.size() ? names[b] : toString(cfg.kind);
    status_[b].kind = cfg.kind;
    for (int c = 0; c < grid.size(); ++c) {
      const Eigen::Vector2d p = grid.center(grid.cellAt(c));
      if (std::hypot(p.x() - cfg.x, p.y() - cfg.y) <= cfg.radius) cells_[b].push_back(c);
    }
  }
}

void ButtonPanel::updateButton(size_t b, const ChangeClusters& clusters,
                               const std::vector<float>& current, const std::vector<float>& model,
                               double t, PanelOutput& out) {
  const ButtonConfig& cfg = buttons_[b];
  ButtonStatus& s = status_[b];
  int covered = 0;
  int best_cluster = -1, best_count = 0;
  // Count covered cells per cluster; buttons are small, so a linear scan of candidates is fine.
  for (const int c : cells_[b]) {
    const int k = clusters.label[static_cast<size_t>(c)];
    if (k < 0) continue;
    const float above = current[static_cast<size_t>(c)] - model[static_cast<size_t>(c)];
    if (!(above >= cfg.min_height && above <= cfg.max_height)) continue;
    ++covered;
    int count = 0;
    for (const int o : cells_[b]) count += clusters.label[static_cast<size_t>(o)] == k ? 1 : 0;
    if (count > best_count) best_count = count, best_cluster = k;
  }
  s.coverage = cells_[b].empty() ? 0.0 : static_cast<double>(covered) / cells_[b].size();
  const bool was_touched = s.touched, was_held = s.held, was_obstructed = s.obstructed;
  s.touched = s.coverage >= cfg.min_coverage && best_cluster >= 0;
  s.cluster = s.touched ? best_cluster : -1;
  if (s.touched && !was_touched) s.touched_since = t;
  if (!s.touched) spent_[b] = 0;  // released: its next touch may command again
  s.held = s.touched && t - s.touched_since >= cfg.debounce - kTimeTolerance;
  s.obstructed = s.touched && t - s.touched_since > cfg.obstruction_time;
  if (s.obstructed && !was_obstructed) out.obstructed.push_back(s.name);
  if (cfg.kind == ButtonKind::kStop) {
    out.stop_obstructed |= s.obstructed;
    // Stopping is always safe and delaying it is not: STOP acts on first touch.
    if (s.touched && !spent_[b]) {
      out.commands.push_back({CommandKind::kStop, "button " + s.name});
      out.presses.push_back(s.name);
      spent_[b] = 1;
    }
  } else if (s.held && !was_held) {
    out.presses.push_back(s.name);
  }
}

void ButtonPanel::firePair(ButtonKind partner, CommandKind kind, const char* source,
                           PanelOutput& out) {
  for (size_t e = 0; e < status_.size(); ++e) {
    const ButtonStatus& enable = status_[e];
    if (enable.kind != ButtonKind::kEnable || !enable.held || enable.obstructed || spent_[e])
      continue;
    for (size_t o = 0; o < status_.size(); ++o) {
      const ButtonStatus& other = status_[o];
      if (other.kind != partner || !other.held || other.obstructed || spent_[o]) continue;
      if (other.cluster == enable.cluster) continue;  // one hand over both: not two hands
      if (std::abs(other.touched_since - enable.touched_since) > kSynchronousWindow) continue;
      out.commands.push_back({kind, source});
      spent_[e] = spent_[o] = 1;  // both must be released before they command again
      return;
    }
  }
}

void ButtonPanel::update(const ChangeClusters& clusters, const std::vector<float>& current,
                         const std::vector<float>& model, double t,
                         std::vector<std::uint8_t>& cluster_is_press, PanelOutput& out) {
  for (size_t b = 0; b < buttons_.size(); ++b) {
    updateButton(b, clusters, current, model, t, out);
    if (status_[b].touched) cluster_is_press[static_cast<size_t>(status_[b].cluster)] = 1;
  }
  firePair(ButtonKind::kGo, CommandKind::kResume, "buttons ENABLE+GO", out);
  firePair(ButtonKind::kConfirm, CommandKind::kConfirm, "buttons ENABLE+CONFIRM", out);
}

}  // namespace cellguard::perception
