// Google Benchmark of the simulator's per-frame cost on the engine_assembly scene (Kinect V2,
// 512x424): the exact render, the noise model, and the whole Simulator::step. Not a ctest test.
// Run: build-sim/tests/app/cellguard_sim_bench

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/sim/depth_noise.hpp"
#include "app/sim/renderer.hpp"
#include "app/sim/simulator.hpp"
#include "config/scenario.hpp"

namespace {

using namespace cellguard;

config::ScenarioConfig engineAssembly() {
  return config::loadScenario(std::string(CELLGUARD_SOURCE_DIR) +
                              "/datasets/scenarios/engine_assembly.yaml");
}

// The scene at t = 40 s: the robot carries the motor frame, the operator is in view.
const sim::Simulator& sceneAt40s() {
  static const std::unique_ptr<sim::Simulator> s = [] {
    config::ScenarioConfig sc = engineAssembly();
    sc.duration = 40.0;
    sim::SimOptions fast;
    fast.render = false;
    auto out = std::make_unique<sim::Simulator>(sc, fast);
    while (!out->done()) out->step();
    return out;
  }();
  return *s;
}

void BM_Render(benchmark::State& state) {
  const sim::Simulator& s = sceneAt40s();
  const sim::Renderer renderer(s.camera());
  sim::RenderImage image;
  for (auto _ : state) {
    renderer.render(s.lastScene(), image);
    benchmark::DoNotOptimize(image.depth.data());
  }
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);

void BM_Noise(benchmark::State& state) {
  const sim::Simulator& s = sceneAt40s();
  const sim::Renderer renderer(s.camera());
  sim::RenderImage image;
  renderer.render(s.lastScene(), image);
  const auto& cam = s.scenario().cell.cameras.front();
  const sim::DepthNoise noise(sim::DepthNoiseConfig{}, cam.min_range, cam.max_range);
  std::mt19937_64 rng(1);
  std::vector<std::uint16_t> out;
  for (auto _ : state) {
    noise.apply(image, s.lastScene(), rng, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_Noise)->Unit(benchmark::kMillisecond);

// Whole steps (world, render, noise, truth) from t = 0, restarting the scenario when done.
void BM_Step(benchmark::State& state) {
  std::unique_ptr<sim::Simulator> s;
  for (auto _ : state) {
    if (!s || s->done()) {
      state.PauseTiming();
      s = std::make_unique<sim::Simulator>(engineAssembly());
      state.ResumeTiming();
    }
    const sim::SimFrame f = s->step();
    benchmark::DoNotOptimize(f.depth.depth_mm.data());
  }
}
BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond)->Iterations(600);

// The scene at t = 40 s with the arm drawn from UR's collision meshes (SimOptions::robot_meshes),
// when ../shared/data is there.
void BM_RenderMeshes(benchmark::State& state) {
  const std::string dir = std::string(CELLGUARD_DATA_DIR) + "/ur5_description/meshes";
  if (!std::filesystem::exists(dir + "/collision/base.stl")) {
    state.SkipWithError(("no UR5 meshes in " + dir).c_str());
    return;
  }
  config::ScenarioConfig sc = engineAssembly();
  sc.duration = 40.0;
  sim::SimOptions options;
  options.render = false;
  options.robot_meshes = dir;
  sim::Simulator s(sc, options);
  while (!s.done()) s.step();
  const sim::Renderer renderer(s.camera());
  sim::RenderImage image;
  for (auto _ : state) {
    renderer.render(s.lastScene(), image);
    benchmark::DoNotOptimize(image.depth.data());
  }
}
BENCHMARK(BM_RenderMeshes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
