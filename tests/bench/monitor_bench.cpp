// cellguard's per-frame path (perception::Monitor::process) on the benchmark's frames. The timed
// loop is Monitor::process only; frames are rendered once, up front, and re-stamped as one gap-free
// 30 Hz sequence after the monitor's learning frames. Per-step times come from
// FrameResult::times and are reported as counters [µs] and in bench.json.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "geometry/zones.hpp"
#include "perception/height_raster.hpp"
#include "perception/mixed_pixels.hpp"
#include "perception/monitor.hpp"
#include "perception/self_filter.hpp"
#include "tests/bench/bench_frames.hpp"
#include "tests/bench/bench_report.hpp"
#include "tests/bench/benchmarks.hpp"
#include "tests/bench/result_dump.hpp"

namespace cellguard::bench {
namespace {

constexpr int kCycles = 20;         // passes over each frame set (CELLGUARD_BENCH_CYCLES)
constexpr int kScaledFrames = 600;  // frames per resolution
constexpr int kCameraCycles = 300;  // cycles per camera count

void recordSteps(const perception::StepTimes& t, SetRecord& r) {
  for (const auto& [name, value] : {std::pair<const char*, double>{"admit", t.admit},
                                    {"zones", t.zones},
                                    {"deproject", t.deproject},
                                    {"filter_raster", t.self_filter_rasterise},
                                    {"compare", t.compare},
                                    {"cluster", t.cluster},
                                    {"decide", t.decide},
                                    {"model", t.model_update},
                                    {"distance", t.distance},
                                    {"total", t.total}}) {
    r.steps_us[name].push_back(value);
  }
}

void setCounters(benchmark::State& state, const SetRecord& r) {
  for (const auto& [name, v] : r.steps_us) {
    // p10: the percentile that contention on a shared machine disturbs least, for A/B runs.
    state.counters[name + "_p10"] = percentile(v, 0.1);
    state.counters[name + "_p50"] = percentile(v, 0.5);
    state.counters[name + "_p99"] = percentile(v, 0.99);
  }
  state.counters["halt_frames"] = r.stops;
  state.counters["frame_ms_p50"] = percentile(r.frame_ms, 0.5);
}

/// `pipeline` on one frame set; the first pass over the set is checked against the reference
/// (a determinism check: the same code on the same frames).
void BM_Cellguard(benchmark::State& state, const std::string& pipeline, const std::string& name) {
  const FrameSet& set = frameSet(name);
  std::fprintf(stderr, "bench: %s on %s\n", pipeline.c_str(), name.c_str());
  SetRecord& rec = Report::get().begin(pipeline, set.name);
  std::uint64_t next = 0;
  const auto monitor = learnedMonitor(set, next);
  std::vector<BenchFrame> frames = set.frames;
  const bool check = pipeline == "cellguard";
  size_t i = 0;
  for (auto _ : state) {
    BenchFrame& f = frames[i % frames.size()];
    stamp(f, next++, set.setup.camera.rate_hz);
    const FrameTimer timer;
    const perception::FrameResult r = monitor->process(f.depth, f.robot);
    timer.stop(rec);
    benchmark::DoNotOptimize(r.state);
    recordSteps(r.times, rec);
    rec.sizes["changed_cells"].push_back(r.changed_cells);
    if (check && i < frames.size())
      Report::get().check(rec, pipeline, set, i, stops(r), reasons(r));
    if (resultDumpEnabled()) dumpResult(pipeline, set.name, i, r, *monitor);
    ++i;
  }
  setCounters(state, rec);
}

/// N monitors, one per camera, each given one frame per cycle (different frames of the set).
void BM_CellguardCameras(benchmark::State& state, int n) {
  const FrameSet& set = frameSet("reach");
  std::fprintf(stderr, "bench: cellguard with %d camera(s)\n", n);
  SetRecord& rec = Report::get().begin("cellguard_x" + std::to_string(n), set.name);
  std::vector<std::unique_ptr<perception::Monitor>> monitors;
  std::uint64_t next = 0;
  for (int j = 0; j < n; ++j) {
    next = 0;
    monitors.push_back(learnedMonitor(set, next));
  }
  std::vector<BenchFrame> frames = set.frames;
  size_t cycle = 0;
  for (auto _ : state) {
    const FrameTimer timer;
    for (int j = 0; j < n; ++j) {
      BenchFrame& f = frames[(cycle + 15 * static_cast<size_t>(j)) % frames.size()];
      stamp(f, next, set.setup.camera.rate_hz);
      benchmark::DoNotOptimize(monitors[static_cast<size_t>(j)]->process(f.depth, f.robot).state);
    }
    timer.stop(rec);
    ++next;
    ++cycle;
  }
  state.counters["cycle_ms_p50"] = percentile(rec.frame_ms, 0.5);
}

/// One monitor fusing two cameras (the two-camera engine cell), two 512x424 frames per cycle:
/// bench.json `fused_2cam`.
void BM_CellguardFused(benchmark::State& state) {
  const FrameSet& set = frameSet("reach_2cam");
  std::fprintf(stderr, "bench: cellguard fusing %zu cameras\n", 1 + set.frames.front().more.size());
  SetRecord& rec = Report::get().begin("cellguard_fused2", "reach");
  std::uint64_t next = 0;
  const auto monitor = learnedMonitor(set, next);
  std::vector<BenchFrame> frames = set.frames;
  std::vector<perception::FrameSet> sets;
  for (const BenchFrame& f : frames) sets.push_back(frameSetOf(f));
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % frames.size();
    stamp(frames[k], next++, set.setup.camera.rate_hz);
    for (perception::DepthFrame& f : sets[k]) {
      f.index = frames[k].depth.index;
      f.timestamp = frames[k].depth.timestamp;
    }
    const FrameTimer timer;
    const perception::FrameResult r = monitor->process(sets[k], frames[k].robot);
    timer.stop(rec);
    benchmark::DoNotOptimize(r.state);
    recordSteps(r.times, rec);
    if (i <= frames.size() && stops(r)) ++rec.stops;  // the first pass over the frames
    if (resultDumpEnabled()) dumpResult("cellguard_fused2", set.name, k, r, *monitor);
  }
  setCounters(state, rec);
}

// Steps 1-3 (the fused pass) on their own over the reach or changed frames, each with the robot at
// the frame's pose and the learnt background (for the shadow test), as in the monitor.
struct FusedFixture {
  const FrameSet& set;
  geometry::PinholeCamera camera{set.setup.camera};
  geometry::WorkspaceGrid grid{set.setup.grid};
  perception::Rasteriser rasteriser{grid, camera, set.setup.table_height, set.setup.max_height,
                                    set.setup.monitor.depth.mixed_pixel_gap};
  perception::SelfFilter filter{grid, perception::selfFilterPadding(set.setup.monitor.self_filter,
                                                                    set.setup.monitor.fail_safe)};
  std::vector<geometry::RobotBody> bodies;
  std::vector<geometry::Mask> robot_zones;
  perception::HeightRaster raster;

  explicit FusedFixture(const std::string& name) : set(frameSet(name)) {
    const geometry::RobotModel robot(set.setup.robot);
    for (const BenchFrame& f : set.frames) {
      bodies.push_back(robot.bodyAt(f.robot.q));
      robot_zones.push_back(geometry::computeZones(grid, bodies.back(), set.setup.zones).robot);
    }
    std::uint64_t next = 0;
    const auto learnt = learnedMonitor(set, next);
    rasteriser.setBackground(learnt->background().heights(), learnt->background().observed());
  }
};

void BM_Fused(benchmark::State& state, const std::string& name) {
  FusedFixture f(name);
  size_t i = 0;
  SetRecord rec;
  for (auto _ : state) {
    const size_t k = i++ % f.set.frames.size();
    f.filter.setBody(f.bodies[k], f.robot_zones[k]);  // as the monitor does, before step 1
    const FrameTimer timer;
    f.rasteriser.rasterise(f.set.frames[k].depth, f.filter, f.raster);
    timer.stop(rec);
    benchmark::DoNotOptimize(f.raster.height.data());
  }
  // The low percentiles are the ones that contention on a shared machine disturbs least.
  state.counters["us_p10"] = 1e3 * percentile(rec.frame_ms, 0.1);
  state.counters["us_p50"] = 1e3 * percentile(rec.frame_ms, 0.5);
}

// The mixed-pixel filter alone, every row of the reach frames at the monitor's gap.
void BM_MixedPixels(benchmark::State& state) {
  const FrameSet& set = frameSet("reach");
  const auto gap = static_cast<std::uint16_t>(set.setup.monitor.depth.mixed_pixel_gap * 1000.0);
  std::vector<std::uint8_t> flags(4096);
  size_t i = 0;
  for (auto _ : state) {
    const perception::DepthFrame& f = set.frames[i++ % set.frames.size()].depth;
    for (int v = 0; v < f.height; ++v) {
      perception::flagMixedPixels(f.depth_mm.data(), f.width, f.height, v, gap, flags.data());
      benchmark::DoNotOptimize(flags.data());
    }
  }
}

// Passes over each frame set; CELLGUARD_BENCH_CYCLES lowers it for runs under callgrind.
int cycles() {
  const char* env = std::getenv("CELLGUARD_BENCH_CYCLES");
  const int n = env ? std::atoi(env) : 0;
  return n > 0 ? n : kCycles;
}

}  // namespace

void registerMonitorBenchmarks() {
  const auto us = benchmark::kMicrosecond;
  for (const char* name : {"reach", "changed"}) {
    benchmark::RegisterBenchmark((std::string("steps1-3/") + name).c_str(), BM_Fused,
                                 std::string(name))
        ->Unit(us)
        ->Iterations(600);
  }
  benchmark::RegisterBenchmark("mixed_pixels/reach", BM_MixedPixels)->Unit(us)->Iterations(600);
  for (const FrameSet& s : benchData().sets) {
    benchmark::RegisterBenchmark(("cellguard/" + s.name).c_str(), BM_Cellguard,
                                 std::string("cellguard"), s.name)
        ->Unit(us)
        ->Iterations(static_cast<benchmark::IterationCount>(cycles() * s.frames.size()));
  }
  for (const FrameSet& s : benchData().scaled) {
    const std::string scale = s.name.substr(s.name.find('@') + 1);
    benchmark::RegisterBenchmark(("cellguard/" + s.name).c_str(), BM_Cellguard,
                                 "cellguard@" + scale, s.name)
        ->Unit(us)
        ->Iterations(kScaledFrames);
  }
  benchmark::RegisterBenchmark("cellguard/fused_2cam", BM_CellguardFused)
      ->Unit(us)
      ->Iterations(
          static_cast<benchmark::IterationCount>(cycles() * frameSet("reach").frames.size()));
  for (const int n : kCameraCounts) {
    benchmark::RegisterBenchmark(("cellguard/cameras:" + std::to_string(n)).c_str(),
                                 BM_CellguardCameras, n)
        ->Unit(us)
        ->Iterations(kCameraCycles);
  }
}

}  // namespace cellguard::bench
