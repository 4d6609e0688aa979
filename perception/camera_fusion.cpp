// The camera stage's per-frame work after admission: steps 1-3 for every camera, the fusion of
// their rasters, and each camera's health (docs/monitor.md, "Several cameras").

#include <algorithm>
#include <cmath>

#include "perception/camera_stage.hpp"
#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

void CameraStage::rasterise(const RobotStage& robot, const SelfFilter& filter, HeightRaster& out) {
  if (count() == 1) {
    Camera& c = *cameras_.front();
    c.rasteriser.rasterise(*c.frame, filter, out);
    return;
  }
  for (auto& c : cameras_) {
    if (!c->frame) continue;
    const SelfFilter* own = &filter;
    if (c->own_body) {
      // The body at this frame's time lies within the set's Z_r: it moves less than the margin
      // ω less the padding in one frame period at the speed the padding assumes.
      c->filter.setBody(c->body, robot.zones().robot);
      own = &c->filter;
    }
    c->rasteriser.rasterise(*c->frame, *own, c->raster);
  }
  fuse(out);
  learnCoverage();
}

void CameraStage::fuse(HeightRaster& out) const {
  // Camera-major: the first camera's raster as it is, then each other one merged in. Per cell
  // the highest point wins; an unseen cell is robot-hidden (or occluded) when any camera says so.
  bool first = true;
  out.robot_points = 0;
  for (size_t k = 0; k < cameras_.size(); ++k) {
    const Camera& c = *cameras_[k];
    if (!c.frame) continue;
    const HeightRaster& in = c.raster;
    out.robot_points += in.robot_points;
    if (first) {
      out.height = in.height;
      out.source = in.source;
      out.hidden = in.hidden;
      out.occluded = in.occluded;
      out.camera.assign(in.height.size(), static_cast<std::uint8_t>(k));
      first = false;
      continue;
    }
    for (size_t i = 0, n = in.height.size(); i < n; ++i) {
      const float h = in.height[i];
      if (h == h && !(out.height[i] >= h)) {  // NaN compares false: an unseen cell takes it
        out.height[i] = h;
        out.source[i] = in.source[i];
        out.camera[i] = static_cast<std::uint8_t>(k);
      }
      out.hidden[i] |= in.hidden[i];
      out.occluded[i] |= in.occluded[i];
    }
  }
  int known = 0;
  for (size_t i = 0, n = out.height.size(); i < n; ++i) {
    const int seen = out.height[i] == out.height[i] ? 1 : 0;
    known += seen;
    out.hidden[i] &= static_cast<std::uint8_t>(seen ^ 1);
    out.occluded[i] &= static_cast<std::uint8_t>(seen ^ 1);
  }
  out.known_cells = known;
}

void CameraStage::learnCoverage() {
  if (coverage_sets_ >= setup_.monitor.background.frames) return;
  ++coverage_sets_;
  for (auto& c : cameras_) {
    if (!c->frame) continue;
    const std::vector<float>& h = c->raster.height;
    for (size_t i = 0; i < h.size(); ++i) c->covered[i] |= h[i] == h[i] ? 1 : 0;
  }
}

void CameraStage::judge(const geometry::Zones& zones, const BackgroundModel& model,
                        FrameFacts& facts, std::string& detail, SafetyStateMachine& machine,
                        FrameResult& r) {
  if (count() > 1) {
    for (auto& c : cameras_) {
      if (c->frame) checkHealth(*c, zones, model, machine, r);
    }
    std::string out;
    bool moved = false;
    for (const auto& c : cameras_) {
      if (!c->status.fault) continue;
      out += (out.empty() ? "" : ", ") + ("'" + c->status.name + "'");
      moved |= c->status.reason == Reason::kCameraMoved;
    }
    const int patch = out.empty() ? 0 : uncoveredDanger(zones);
    if (patch >= setup_.detection.min_cluster_size) {
      const std::string why = "camera " + out + " out, and a patch of " + std::to_string(patch) +
                              " Z_d cells it saw is seen by no other camera; ";
      if (moved && !facts.fault) {
        facts.fault = Reason::kCameraMoved;
        facts.fault_detail = why + "recalibrate the camera";
      } else {
        facts.camera_lost = true;
        detail += why;
      }
    }
  }
  for (size_t k = 0; k < cameras_.size(); ++k) status_[k] = cameras_[k]->status;
}

void CameraStage::checkHealth(Camera& c, const geometry::Zones& zones, const BackgroundModel& model,
                              SafetyStateMachine& machine, FrameResult& r) {
  const auto& fs = setup_.monitor.fail_safe;
  const HeightRaster& in = c.raster;
  // Blind: of the Z_d cells this camera saw in its first frames and the model measured, those
  // without depth now that neither the robot nor something in front explains. (A cell the model
  // never measured says nothing about the sensor, as with one camera.)
  const std::vector<std::uint8_t>& observed = model.observed();
  int watch = 0, blind = 0;
  const geometry::CellBox& box = zones.bounds;
  for (int y = box.y0; y < box.y1; ++y) {
    for (int i = y * grid_.width() + box.x0, end = y * grid_.width() + box.x1; i < end; ++i) {
      const size_t u = static_cast<size_t>(i);
      if (!zones.danger.at(i) || !c.covered[u] || !observed[u]) continue;
      ++watch;
      blind += std::isnan(in.height[u]) && !in.hidden[u] && !in.occluded[u] ? 1 : 0;
    }
  }
  const double blind_share = watch > 0 ? static_cast<double>(blind) / watch : 0.0;
  if (c.blind.update(blind_share >= fs.invalid_share)) {
    fail(c, Reason::kBlindDangerZone,
         std::to_string(blind) + " of the " + std::to_string(watch) +
             " Z_d cells it saw have no depth for " + std::to_string(c.blind.run()) + " frames",
         true, machine, r);
  }
  // Moved: the table check on its own raster, against the fused background. A share of the
  // whole static scene: every third row and column of it tells as well as all of it.
  constexpr int kStride = 3;
  const float tau = static_cast<float>(setup_.detection.change_threshold);
  const std::vector<float>& bg = model.heights();
  int known = 0, changed = 0;
  for (int y = 0; y < grid_.height(); y += kStride) {
    for (int x = 0; x < grid_.width(); x += kStride) {
      const size_t i = static_cast<size_t>(y * grid_.width() + x);
      const float h = in.height[i];
      if (!(h == h) || zones.robot.at(static_cast<int>(i)) || !observed[i]) continue;
      ++known;
      changed += std::abs(h - bg[i]) >= tau ? 1 : 0;
    }
  }
  const double moved_share = known > 0 ? static_cast<double>(changed) / known : 0.0;
  if (c.moved.update(moved_share >= fs.camera_moved_share)) {
    fail(c, Reason::kCameraMoved,
         std::to_string(changed) + " of the " + std::to_string(known) +
             " static cells it sees changed (every third row and column); recalibrate it",
         true, machine, r);
  }
}

int CameraStage::uncoveredDanger(const geometry::Zones& zones) {
  // The Z_d cells some camera saw in its first frames that no working camera saw. Cells no
  // camera ever saw (under the resting arm) are the unseen rules' to judge, as with one camera.
  lost_.resize(static_cast<size_t>(grid_.size()), 0);
  lost_cells_.clear();
  const geometry::CellBox& box = zones.bounds;
  for (int y = box.y0; y < box.y1; ++y) {
    for (int i = y * grid_.width() + box.x0, end = y * grid_.width() + box.x1; i < end; ++i) {
      if (!zones.danger.at(i)) continue;
      const size_t u = static_cast<size_t>(i);
      bool seen = false, working = false;
      for (const auto& c : cameras_) {
        seen |= c->covered[u] != 0;
        working |= !c->status.fault && c->covered[u];
      }
      if (seen && !working) {
        lost_[u] = 1;
        lost_cells_.push_back(i);
      }
    }
  }
  // Their largest 8-connected patch: a patch smaller than the smallest change the monitor
  // detects (a cell at the edge of a view that one camera's noise let through) hides nobody.
  int largest = 0;
  std::vector<int> stack;
  const int w = grid_.width(), h = grid_.height();
  for (const int start : lost_cells_) {
    if (lost_[static_cast<size_t>(start)] != 1) continue;
    int size = 0;
    stack.assign(1, start);
    lost_[static_cast<size_t>(start)] = 2;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++size;
      const int x = c % w, y = c / w;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const size_t n = static_cast<size_t>(ny * w + nx);
          if (lost_[n] != 1) continue;
          lost_[n] = 2;
          stack.push_back(static_cast<int>(n));
        }
      }
    }
    largest = std::max(largest, size);
  }
  for (const int c : lost_cells_) lost_[static_cast<size_t>(c)] = 0;
  return largest;
}

void CameraStage::fillPoints(const std::vector<std::uint8_t>& cells, HeightRaster& out,
                             std::size_t begin, std::size_t end) const {
  if (count() == 1) {
    const Camera& c = *cameras_.front();
    c.rasteriser.fillPoints(*c.frame, cells, out, begin, end);
    return;
  }
  for (size_t k = 0; k < cameras_.size(); ++k) {
    const Camera& c = *cameras_[k];
    if (c.frame) c.rasteriser.fillPoints(*c.frame, cells, out, begin, end, static_cast<int>(k));
  }
}

void CameraStage::setBackground(const BackgroundModel& model) {
  for (auto& c : cameras_) c->rasteriser.setBackground(model.heights(), model.observed());
}

void CameraStage::updateBackground(const std::vector<int>& cells,
                                   const std::vector<float>& heights) {
  for (auto& c : cameras_) c->rasteriser.updateBackground(cells, heights);
}

bool CameraStage::expired(double now) const {
  return std::all_of(cameras_.begin(), cameras_.end(),
                     [now](const auto& c) { return c->guard.expired(now); });
}

double CameraStage::watchdogLimit() const { return cameras_.front()->guard.limit(); }

}  // namespace cellguard::perception
