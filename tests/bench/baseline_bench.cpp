// The baselines (pcl_baseline.hpp, octomap_baseline.hpp) on the same frames as cellguard. Each
// frame's driver cloud (camera frame, what a ROS driver publishes) is made outside the timed
// part; the rest of the pipeline is timed, and its HALT decision is checked against cellguard's.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <utility>

#include "tests/bench/bench_frames.hpp"
#include "tests/bench/bench_report.hpp"
#include "tests/bench/benchmarks.hpp"
#include "tests/bench/octomap_baseline.hpp"
#include "tests/bench/pcl_baseline.hpp"

namespace cellguard::bench {
namespace {

constexpr const char kCropped[] = "_cropped";

/// The bench name's pipeline ("pcl", "pcl_changed_only", "octomap", "octomap_discretize") and
/// extent (a "_cropped" suffix: the workspace only; none: the whole frame).
std::pair<std::string, Extent> parseName(const std::string& name) {
  const size_t n = sizeof kCropped - 1;
  if (name.size() > n && name.compare(name.size() - n, n, kCropped) == 0)
    return {name.substr(0, name.size() - n), Extent::kWorkspace};
  return {name, Extent::kWholeFrame};
}

/// Every stride-th frame of a set is timed, so that each baseline takes some tens of seconds
/// (the stride still picks frames before, during and after the intrusion). Per frame, about:
/// pcl_changed_only 0.15 s (cropped 0.04 s), pcl 1.2 s (cropped 0.35 s), the OctoMap variants
/// 2.5 s (cropped 0.5 s).
int strideOf(const std::string& name, const std::string& set) {
  const auto [pipeline, extent] = parseName(name);
  const bool whole = extent == Extent::kWholeFrame;
  // Every 6th, 20th, 5th frame of reach, empty, changed; or every 12th, 30th, 10th.
  const int sparse = set == "reach" ? 6 : set == "empty" ? 20 : 5;
  const int sparser = set == "reach" ? 12 : set == "empty" ? 30 : 10;
  if (pipeline == "pcl_changed_only") return 1;
  if (pipeline == "pcl") return whole ? sparse : 2;
  return whole ? sparser : sparse;
}

std::unique_ptr<Baseline> makeBaseline(const std::string& name, const FrameSet& set) {
  const auto [pipeline, extent] = parseName(name);
  if (pipeline == "pcl")
    return std::make_unique<PclBaseline>(set, PclBaseline::Clustering::kAllPoints, extent);
  if (pipeline == "pcl_changed_only")
    return std::make_unique<PclBaseline>(set, PclBaseline::Clustering::kChangedOnly, extent);
  return std::make_unique<OctomapBaseline>(set, pipeline == "octomap_discretize", extent);
}

std::string detail(const BaselineResult& r) {
  return std::to_string(r.changed) + " changed voxels, " + std::to_string(r.clusters) +
         " clusters, " + std::to_string(r.danger_clusters) + " over Z_d, " +
         std::to_string(r.unseen_clusters) + " into unseen Z_d" +
         (r.where.empty() ? "" : ":" + r.where);
}

void record(const BaselineResult& r, SetRecord& rec) {
  for (const auto& [step, us] : r.steps_us) rec.steps_us[step].push_back(us);
  rec.sizes["points"].push_back(r.points);
  rec.sizes["voxels"].push_back(r.voxels);
  rec.sizes["changed_voxels"].push_back(r.changed);
  rec.sizes["clusters"].push_back(r.clusters);
}

void BM_Baseline(benchmark::State& state, const std::string& name, const std::string& set_name) {
  const FrameSet& set = frameSet(set_name);
  const size_t stride = static_cast<size_t>(strideOf(name, set_name));
  std::fprintf(stderr, "bench: %s on %s (%zu frames)\n", name.c_str(), set_name.c_str(),
               (set.frames.size() + stride - 1) / stride);
  const std::unique_ptr<Baseline> baseline = makeBaseline(name, set);
  SetRecord& rec = Report::get().begin(name, set.name);
  Cloud driver;
  size_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    baseline->scene().driverCloud(set.frames[k].depth, driver);
    state.ResumeTiming();
    const FrameTimer timer;
    const BaselineResult r = baseline->process(driver, set.frames[k].robot);
    timer.stop(rec);
    record(r, rec);
    Report::get().check(rec, name, set, k, r.halt, detail(r));
    k += stride;
  }
  state.counters["frame_ms_p50"] = percentile(rec.frame_ms, 0.5);
  state.counters["halt_frames"] = rec.stops;
  state.counters["mismatches"] = rec.mismatches;
}

}  // namespace

void registerBaselineBenchmarks() {
  for (const char* name : kBaselines) {
    for (const FrameSet& s : benchData().sets) {
      const size_t stride = static_cast<size_t>(strideOf(name, s.name));
      benchmark::RegisterBenchmark((std::string(name) + "/" + s.name).c_str(), BM_Baseline,
                                   std::string(name), s.name)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(
              static_cast<benchmark::IterationCount>((s.frames.size() + stride - 1) / stride));
    }
  }
}

}  // namespace cellguard::bench
