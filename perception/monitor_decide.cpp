// Step 7 of the per-frame path: the decision, in the paper's order (section 3.4). Every cluster
// is tested against Z_d before anything may update the model (DESIGN rule 2).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "perception/monitor_impl.hpp"
#include "perception/unseen_flood.hpp"

namespace cellguard::perception {

namespace {

// Cells of the whole grid with a known height, and cells set in `mask`: loops without branches,
// which vectorise.
int knownCells(const std::vector<float>& height) {
  const float* h = height.data();
  int n = 0;
  for (size_t i = 0, size = height.size(); i < size; ++i) n += h[i] == h[i] ? 1 : 0;
  return n;
}

int setCells(const std::vector<std::uint8_t>& mask) {
  const std::uint8_t* m = mask.data();
  int n = 0;
  for (size_t i = 0, size = mask.size(); i < size; ++i) n += m[i];
  return n;
}

}  // namespace

CellCounts Monitor::Impl::scanCells() {
  // Everything that looks at every cell: unseen-danger seeds, the stillness reset of cells that
  // left every cluster, and the counts for the scene checks. Z_d and Z_r lie within
  // zones.bounds; outside it only the static counts need a look, which are whole-grid totals
  // less those of Z_r.
  CellCounts n;
  for (const int c : unseen_cells) unseen_danger[static_cast<size_t>(c)] = 0;
  for (const int c : human_cells) human_changes[static_cast<size_t>(c)] = 0;
  unseen_cells.clear();
  human_cells.clear();
  stack.clear();
  resetStillness();
  const std::uint8_t* danger = zones.danger.data().data();
  const std::uint8_t* robot = zones.robot.data().data();
  const std::uint8_t* observed = model->observed().data();
  const std::uint8_t* hidden = current.hidden.data();
  const std::uint8_t* occluded = current.occluded.data();
  const std::uint8_t* wide = wide_changes.data();
  const float* height = current.height.data();
  int robot_known = 0, robot_changed = 0;
  const geometry::CellBox& box = zones.bounds;
  seed_row.resize(static_cast<size_t>(std::max(0, box.x1 - box.x0)) + 8);
  std::uint8_t* seed = seed_row.data();
  for (int y = box.y0; y < box.y1; ++y) {
    const int begin = y * grid.width() + box.x0, end = y * grid.width() + box.x1;
    // The counts, without branches (they vectorise), and the seeds of the unseen-danger flood:
    // the unseen cells of Z_d.
    for (int c = begin; c < end; ++c) {
      const size_t i = static_cast<size_t>(c);
      const int known = height[i] == height[i] ? 1 : 0;
      const int in_danger = danger[i], in_robot = robot[i], seen_before = observed[i];
      n.danger += in_danger;
      n.watchable += in_danger & seen_before;
      // Blind means no depth where the camera should see this cell's surface. A cell hidden by
      // the robot or by something else in front (its pixel reads a depth), or never seen while
      // learning (the floor in the table's shadow), says nothing about the sensor; an
      // intrusion there is caught where it is seen, or by the unseen-Z_d rule.
      const int excused = hidden[i] | occluded[i] | (seen_before ^ 1);
      n.blind += in_danger & (known ^ 1) & (excused ^ 1);
      robot_known += in_robot & known;
      robot_changed += in_robot & wide[i];
      seed[c - begin] = static_cast<std::uint8_t>(in_danger & (known ^ 1));
    }
    // Eight at a time past the cells that are no seed (most). Only seeds next to a cell outside
    // Z_d can spread the flood: every unseen cell of Z_d is a seed already.
    for (int c = begin; c < end; ++c) {
      std::uint64_t word = 0;
      if (c + 8 <= end && (std::memcpy(&word, seed + (c - begin), 8), word == 0)) {
        c += 7;
        continue;
      }
      if (!seed[c - begin]) continue;
      unseen_danger[static_cast<size_t>(c)] = 1;
      unseen_cells.push_back(c);
      if (!insideDanger(c)) stack.push_back(c);
    }
  }
  n.static_known = knownCells(current.height) - robot_known;
  n.static_changed = setCells(wide_changes) - robot_changed;
  return n;
}

void Monitor::Impl::markUnseenDanger() {
  // Unseen cells joined to an unseen part of Z_d: a hand there may reach into Z_d unseen. The
  // flood runs through cells that are hidden now, not through those never seen (the floor in
  // the table's shadow), which would join every change along the table's edge to Z_d.
  floodUnseen(grid.width(), grid.height(), current.height.data(), model->observed().data(), stack,
              unseen_danger.data(), unseen_cells, flood_runs);
}

bool Monitor::Impl::insideDanger(int cell) const {
  const int w = grid.width(), h = grid.height(), x = cell % w, y = cell / w;
  for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
    for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
      if (!zones.danger.at(ny * w + nx)) return false;
    }
  }
  return true;
}

bool Monitor::Impl::nearUnseenDanger(int cell) const {
  const int w = grid.width(), h = grid.height(), x = cell % w, y = cell / w;
  for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
    for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
      if (unseen_danger[static_cast<size_t>(ny * w + nx)]) return true;
    }
  }
  return false;
}

void Monitor::Impl::summariseClusters(FrameResult& r) {
  r.clusters.assign(static_cast<size_t>(clusters.count), {});
  for (int k = 0; k < clusters.count; ++k) {
    ClusterSummary& s = r.clusters[static_cast<size_t>(k)];
    s.size = clusters.size(k);
    s.robot_zone_only = true;
    s.top = -INFINITY;
    s.max_rise = -INFINITY;
    double sx = 0.0, sy = 0.0;
    bool touches_footprint = false;
    for (int i = clusters.start[static_cast<size_t>(k)];
         i < clusters.start[static_cast<size_t>(k) + 1]; ++i) {
      const int c = clusters.cells[static_cast<size_t>(i)];
      const bool danger = zones.danger.at(c);
      s.in_danger |= danger;
      s.danger_cells += danger ? 1 : 0;
      s.robot_zone_only &= zones.robot.at(c);
      touches_footprint |= footprint_cells.at(c);
      const float height = current.height[static_cast<size_t>(c)];
      s.top = std::max(s.top, height);
      s.max_rise = std::max(s.max_rise, height - model->heights()[static_cast<size_t>(c)]);
      const Eigen::Vector2d centre = grid.center(grid.cellAt(c));
      sx += centre.x();
      sy += centre.y();
      if (!s.unseen_danger && !unseen_cells.empty()) s.unseen_danger = nearUnseenDanger(c);
    }
    // Reaching into a footprint from outside Z_r is reaching where the robot just worked.
    s.in_danger |= !s.robot_zone_only && touches_footprint;
    s.centroid_x = static_cast<float>(sx / s.size);
    s.centroid_y = static_cast<float>(sy / s.size);
  }
}

void Monitor::Impl::checkSceneHealth(const CellCounts& n, FrameResult& r, Assessment& a) {
  const auto& fs = setup.monitor.fail_safe;
  const int danger = n.danger, blind_cells = n.blind;
  const int static_known = n.static_known, static_changed = n.static_changed;
  r.danger_cells = danger;
  r.blind_cells = blind_cells;
  // A danger zone lying wholly where the camera never saw counts as blind.
  const double blind_share = n.watchable > 0 ? static_cast<double>(blind_cells) / n.watchable
                             : danger > 0    ? 1.0
                                             : 0.0;
  if (blind_danger.update(blind_share >= fs.invalid_share)) {
    r.halt_reasons.push_back(Reason::kBlindDangerZone);
    a.verdict.detail += std::to_string(blind_cells) + " of " + std::to_string(danger) +
                        " Z_d cells without depth for " + std::to_string(blind_danger.run()) +
                        " frames; ";
  }
  const double moved_share =
      static_known > 0 ? static_cast<double>(static_changed) / static_known : 0.0;
  if (camera_moved.update(moved_share >= fs.camera_moved_share)) {
    r.halt_reasons.push_back(Reason::kCameraMoved);
    a.verdict.fault = true;
    a.verdict.detail += std::to_string(static_changed) + " of " + std::to_string(static_known) +
                        " static cells changed; recalibrate the camera; ";
  }
}

Assessment Monitor::Impl::assess(double t, FrameResult& r) {
  Assessment a;
  const CellCounts counts = scanCells();
  markUnseenDanger();
  summariseClusters(r);
  cluster_is_press.assign(static_cast<size_t>(clusters.count), 0);
  panel.update(clusters, current.height, model->heights(), t, cluster_is_press, a.commands,
               a.presses);
  for (int k = 0; k < clusters.count; ++k) {
    r.clusters[static_cast<size_t>(k)].press = cluster_is_press[static_cast<size_t>(k)] != 0;
  }
  updateStillness(t, r);
  findConfirmRequests(r);
  // HALT first: every cluster is tested, and a hand on a button in Z_d halts like any other.
  int intrusions = 0, unseen = 0;
  for (const ClusterSummary& s : r.clusters) {
    if (s.robot_zone_only) continue;
    const bool confirmable = s.still && !s.press;
    if (confirmable) continue;
    intrusions += s.in_danger ? 1 : 0;
    unseen += (!s.in_danger && s.unseen_danger) ? 1 : 0;
  }
  if (intrusions > 0) {
    r.halt_reasons.push_back(Reason::kIntrusion);
    a.verdict.detail += std::to_string(intrusions) + " cluster(s) in Z_d; ";
  }
  if (unseen > 0) {
    r.halt_reasons.push_back(Reason::kUnseenIntrusion);
    a.verdict.detail += std::to_string(unseen) + " cluster(s) run into unseen Z_d; ";
  }
  checkSceneHealth(counts, r, a);
  a.verdict.halt = !r.halt_reasons.empty();
  if (a.verdict.halt) a.verdict.halt_reason = r.halt_reasons.front();
  a.verdict.confirm_needed = !r.confirm_requests.empty();
  if (a.verdict.confirm_needed && !a.verdict.halt) {
    a.verdict.detail = std::to_string(r.confirm_requests.size()) + " still region(s) in Z_d";
  }
  a.clear_after_confirm = !a.verdict.halt;
  a.danger_clear = a.clear_after_confirm && !a.verdict.confirm_needed;
  return a;
}

void Monitor::Impl::decide(const DepthFrame& frame, FrameResult& r) {
  const Assessment a = assess(frame.timestamp, r);
  r.evaluated = true;
  machine.onFrame(a.verdict, frame.index, frame.timestamp, r.events);
  for (const std::string& name : a.presses) {
    machine.note(Reason::kButton, frame.index, frame.timestamp, name, r.events);
  }
  last_clear = a.danger_clear;
  last_clear_after_confirm = a.clear_after_confirm;
  last_requests = r.confirm_requests;
  last_evaluated = true;
  last_frame = frame.index;
  last_time = frame.timestamp;
  for (const Command& c : a.commands) applyCommand(c, frame.timestamp, r.events);
}

void Monitor::Impl::applyCommand(const Command& c, double t, std::vector<Event>& events) {
  bool clear = last_evaluated && last_clear;
  if (c.kind == CommandKind::kConfirm && last_evaluated && !last_requests.empty()) {
    accept_cells.clear();
    accept_heights.clear();
    for (const ConfirmRequest& q : last_requests) {
      for (const int cell : q.cells) {
        accept_cells.push_back(cell);
        accept_heights.push_back(current.height[static_cast<size_t>(cell)]);
      }
    }
    acceptIntoModel();
    machine.note(Reason::kConfirmed, last_frame, t,
                 std::to_string(last_requests.size()) + " region(s), " +
                     std::to_string(accept_cells.size()) + " cells accepted from " + c.source,
                 events);
    last_requests.clear();
    clear = last_clear_after_confirm;
    last_clear = clear;
  }
  machine.onCommand(c, clear, last_frame, t, events);
}

}  // namespace cellguard::perception
