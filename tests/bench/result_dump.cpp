#include "tests/bench/result_dump.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace cellguard::bench {

namespace {

// FNV-1a over raw bytes: equal views give equal sums; the floats by their bit patterns.
std::uint64_t fnv(const void* data, std::size_t bytes, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

template <typename T>
std::uint64_t fnv(const std::vector<T>& v, std::uint64_t h = 1469598103934665603ull) {
  return fnv(v.data(), v.size() * sizeof(T), h);
}

std::FILE* out() {
  static std::FILE* f = [] {
    const char* path = std::getenv("CELLGUARD_BENCH_RESULTS");
    return path && *path ? std::fopen(path, "w") : nullptr;
  }();
  return f;
}

}  // namespace

bool resultDumpEnabled() { return out() != nullptr; }

void dumpResult(const std::string& pipeline, const std::string& set, std::size_t i,
                const perception::FrameResult& r, const perception::Monitor& monitor) {
  std::FILE* f = out();
  if (!f) return;
  std::fprintf(f, "%s/%s %zu frame=%llu t=%.17g eval=%d state=%s changed=%d danger=%d blind=%d",
               pipeline.c_str(), set.c_str(), i, static_cast<unsigned long long>(r.frame),
               r.timestamp, r.evaluated ? 1 : 0, perception::toString(r.state), r.changed_cells,
               r.danger_cells, r.blind_cells);
  std::fprintf(f, " model=%d dist=%.17g skew=%.17g speed=%.17g halt=", r.model_cells_updated,
               r.min_distance, r.joint_skew, r.speed_fraction);
  for (const perception::Reason reason : r.halt_reasons)
    std::fprintf(f, "%s,", perception::toString(reason));
  for (const perception::ClusterSummary& c : r.clusters) {
    std::fprintf(f, " [%d %d%d%d%d%d%d %.9g %d %.9g %.9g %.9g]", c.size, c.in_danger,
                 c.robot_zone_only, c.unseen_danger, c.press, c.robot_explained, c.still, c.top,
                 c.danger_cells, c.centroid_x, c.centroid_y, c.max_rise);
  }
  for (const perception::ConfirmRequest& q : r.confirm_requests)
    std::fprintf(f, " confirm=%d:%zu:%016llx", q.cluster, q.cells.size(),
                 static_cast<unsigned long long>(fnv(q.cells)));
  for (const perception::Event& e : r.events) {
    std::fprintf(f, " event={%s>%s %s %llu %.17g %s}", perception::toString(e.from),
                 perception::toString(e.to), perception::toString(e.reason),
                 static_cast<unsigned long long>(e.frame), e.time, e.detail.c_str());
  }
  if (!monitor.learning()) {
    const geometry::Zones& z = monitor.zones();
    const perception::ChangeClusters& c = monitor.clusters();
    std::uint64_t zones = fnv(z.robot.data(), fnv(z.danger.data(), fnv(z.human.data())));
    zones = fnv(&z.bounds, sizeof z.bounds, zones);
    std::fprintf(f, " views=%016llx:%016llx:%016llx:%016llx:%016llx:%016llx:%d",
                 static_cast<unsigned long long>(zones),
                 static_cast<unsigned long long>(fnv(monitor.currentHeights())),
                 static_cast<unsigned long long>(fnv(monitor.robotHidden())),
                 static_cast<unsigned long long>(fnv(monitor.humanChanges())),
                 static_cast<unsigned long long>(fnv(c.label, fnv(c.start, fnv(c.cells)))),
                 static_cast<unsigned long long>(fnv(monitor.background().heights())), c.count);
  }
  std::fputc('\n', f);
  std::fflush(f);
}

}  // namespace cellguard::bench
