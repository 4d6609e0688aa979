// The camera stage's per-frame work after admission: steps 1-3 for every camera, the fusion of
// their rasters, and each camera's health (docs/monitor.md, "Several cameras").

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "perception/camera_stage.hpp"
#include "perception/monitor_stages.hpp"
#include "perception/vector_clones.hpp"

namespace cellguard::perception {

void CameraStage::rasterise(const RobotStage& robot, const SelfFilter& filter, HeightRaster& out) {
  // Occluded is read in Z_d only: judged there only.
  const geometry::Mask* danger = &robot.zones().danger;
  if (count() == 1) {
    Camera& c = *cameras_.front();
    c.rasteriser.rasterise(*c.frame, filter, out, danger);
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
    c->rasteriser.rasterise(*c->frame, *own, c->raster, danger);
  }
  fuse(out);
  learnCoverage();
}

namespace {

// checkHealth's blind count over the cells [begin, end) of one row of the zones' box: `watch`
// counts the Z_d cells the camera saw in its first frames (`covered`) and the model measured,
// `blind` those of them with no depth that neither the robot nor something in front explains.
// Branch-free, so that the compiler vectorises it.
void countBlind(const std::uint8_t* danger, const std::uint8_t* covered,
                const std::uint8_t* observed, const HeightRaster& in, std::size_t begin,
                std::size_t end, int& watch, int& blind) {
  const float* height = in.height.data();
  const std::uint8_t* hidden = in.hidden.data();
  const std::uint8_t* occluded = in.occluded.data();
  int w = 0, b = 0;
  for (std::size_t u = begin; u < end; ++u) {
    const int watched = (danger[u] != 0) & (covered[u] != 0) & (observed[u] != 0);
    const int none = (height[u] != height[u]) & (hidden[u] == 0) & (occluded[u] == 0);
    w += watched;
    b += watched & none;
  }
  watch += w;
  blind += b;
}

// Cells per block of the fusion: a block of every array stays in the L1 cache between steps.
constexpr std::size_t kFuseBlock = 1024;

// One block of the fusion (fuse's cells [c, c + n)): `out` becomes the merge of `a` and `b`, per
// cell the higher point (b's where it is strictly higher or a has none, so that of two at one
// height the earlier camera's stays), the robot-hidden and occluded flags or-ed. `out` may be
// `a` (a merge in place). Each step is a loop the compiler vectorises (built for AVX2 and for
// the baseline, chosen when the program loads; compares and selects only, so both give the same
// results): the former per-cell branch was a coin toss wherever both cameras see a cell.
struct Merge {
  const HeightRaster& a;
  const std::uint8_t* a_camera;  // per cell, or null: every cell of `a` is camera a_slot's
  std::uint8_t a_slot;
  const HeightRaster& b;
  std::uint8_t b_slot;
  HeightRaster& out;
};

CELLGUARD_VECTOR_CLONES
void mergeBlock(const Merge& m, std::size_t c, std::size_t n) {
  std::int32_t take[kFuseBlock];
  const float* ah = m.a.height.data() + c;
  const float* bh = m.b.height.data() + c;
  for (std::size_t i = 0; i < n; ++i)
    take[i] = -static_cast<std::int32_t>((bh[i] == bh[i]) & !(ah[i] >= bh[i]));
  float* oh = m.out.height.data() + c;
  for (std::size_t i = 0; i < n; ++i) oh[i] = take[i] != 0 ? bh[i] : ah[i];
  const int* as = m.a.source.data() + c;
  const int* bs = m.b.source.data() + c;
  int* os = m.out.source.data() + c;
  for (std::size_t i = 0; i < n; ++i) os[i] = (bs[i] & take[i]) | (as[i] & ~take[i]);
  std::uint8_t* oc = m.out.camera.data() + c;
  if (m.a_camera != nullptr) {
    const std::uint8_t* ac = m.a_camera + c;
    for (std::size_t i = 0; i < n; ++i) oc[i] = take[i] != 0 ? m.b_slot : ac[i];
  } else {
    for (std::size_t i = 0; i < n; ++i) oc[i] = take[i] != 0 ? m.b_slot : m.a_slot;
  }
  const std::uint8_t* ahid = m.a.hidden.data() + c;
  const std::uint8_t* bhid = m.b.hidden.data() + c;
  std::uint8_t* ohid = m.out.hidden.data() + c;
  for (std::size_t i = 0; i < n; ++i) ohid[i] = ahid[i] | bhid[i];
  const std::uint8_t* aocc = m.a.occluded.data() + c;
  const std::uint8_t* bocc = m.b.occluded.data() + c;
  std::uint8_t* oocc = m.out.occluded.data() + c;
  for (std::size_t i = 0; i < n; ++i) oocc[i] = aocc[i] | bocc[i];
}

// A block of the fused raster after the last merge: a seen cell is neither robot-hidden nor
// occluded (a camera's flags only say why it has no point). Returns the block's seen cells.
CELLGUARD_VECTOR_CLONES
int clearSeen(HeightRaster& out, std::size_t c, std::size_t n) {
  const float* h = out.height.data() + c;
  std::uint8_t* hidden = out.hidden.data() + c;
  std::uint8_t* occluded = out.occluded.data() + c;
  int known = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int seen = h[i] == h[i] ? 1 : 0;
    known += seen;
    hidden[i] &= static_cast<std::uint8_t>(seen ^ 1);
    occluded[i] &= static_cast<std::uint8_t>(seen ^ 1);
  }
  return known;
}

}  // namespace

void CameraStage::fuse(HeightRaster& out) const {
  // Per cell the highest point of any camera; an unseen cell is robot-hidden (or occluded) when
  // any camera says so. The first two cameras' rasters are merged into `out` (no copy of the
  // first), each further one merged into it in place; in blocks that stay in the L1 cache.
  // The cameras with a frame in this set, by slot; `first` is the lowest.
  size_t first = cameras_.size();
  out.robot_points = 0;
  for (size_t k = 0; k < cameras_.size(); ++k) {
    if (!cameras_[k]->frame) continue;
    first = std::min(first, k);
    out.robot_points += cameras_[k]->raster.robot_points;
  }
  if (first == cameras_.size()) {  // never (rasterise runs for an admitted set only)
    std::fill(out.height.begin(), out.height.end(), std::numeric_limits<float>::quiet_NaN());
    std::fill(out.source.begin(), out.source.end(), -1);
    std::fill(out.hidden.begin(), out.hidden.end(), 0);
    std::fill(out.occluded.begin(), out.occluded.end(), 0);
    out.known_cells = 0;  // unseen is not empty
    return;
  }
  const HeightRaster& a = cameras_[first]->raster;
  const size_t cells = a.height.size();
  out.height.resize(cells);
  out.source.resize(cells);
  out.camera.resize(cells);
  out.hidden.resize(cells);
  out.occluded.resize(cells);
  bool merged = false;  // whether any camera after `first` has a frame
  for (size_t k = first + 1; k < cameras_.size(); ++k) merged |= cameras_[k]->frame != nullptr;
  if (!merged) {
    out.height = a.height;
    out.source = a.source;
    out.hidden = a.hidden;
    out.occluded = a.occluded;
    out.camera.assign(cells, static_cast<std::uint8_t>(first));
  }
  int known = 0;
  for (size_t c = 0; c < cells; c += kFuseBlock) {
    const size_t n = std::min(kFuseBlock, cells - c);
    bool pair = true;  // the first merge reads the first camera's raster
    for (size_t k = first + 1; k < cameras_.size(); ++k) {
      if (!cameras_[k]->frame) continue;
      const Merge m{
          pair ? a : out,      pair ? nullptr : out.camera.data(), static_cast<std::uint8_t>(first),
          cameras_[k]->raster, static_cast<std::uint8_t>(k),       out};
      mergeBlock(m, c, n);
      pair = false;
    }
    known += clearSeen(out, c, n);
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
    const size_t row = static_cast<size_t>(y) * static_cast<size_t>(grid_.width());
    const size_t begin = row + static_cast<size_t>(box.x0), end = row + static_cast<size_t>(box.x1);
    countBlind(zones.danger.data().data(), c.covered.data(), observed.data(), in, begin, end, watch,
               blind);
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
