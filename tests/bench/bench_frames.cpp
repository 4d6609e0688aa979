#include "tests/bench/bench_frames.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>

#include "app/sim/depth_noise.hpp"
#include "app/sim/renderer.hpp"
#include "app/sim/scene.hpp"
#include "app/sim/simulator.hpp"
#include "config/cell_config.hpp"
#include "config/scenario.hpp"

namespace cellguard::bench {
namespace {

/// Which part of which scenario a frame set is.
struct SetSpec {
  const char* name;
  const char* description;
  const char* scenario;  ///< relative to the source tree
  double t0;             ///< scenario time of the first frame [s]
  int count;             ///< frames
  bool board;            ///< add a large board over the table (much of the view changes)
};

// Intrusion 6 of intrusions.yaml (the benchmark's frozen copy): both hands at 2 m/s into the path
// of the sweeping arm, held 0.5 s, retracted; the frames run from before the entry to after the
// exit.
const SetSpec kReach{"reach",
                     "intrusions.yaml 23.6-25.6 s: both hands into the moving arm's path",
                     "tests/bench/intrusions_reach.yaml",
                     23.6,
                     60,
                     false};
// The arm travelling to the motor frame's fixture, nobody in the cell (before the pick-up: after
// it, the motor frame lies elsewhere, which no static background knows).
const SetSpec kEmpty{"empty",
                     "empty_cell.yaml 3.0-5.0 s: the arm moving, nobody in the cell",
                     "datasets/scenarios/empty_cell.yaml",
                     3.0,
                     60,
                     false};
const SetSpec kChanged{"changed",
                       "empty_cell.yaml 3.0-3.3 s + a 1.6 x 1.0 m board 0.9 m over the table",
                       "datasets/scenarios/empty_cell.yaml",
                       3.0,
                       10,
                       true};

// The two-camera engine cell's own scenario: the operator's hand under the raised arm, which the
// arm hides from the ceiling camera and the second camera sees (the first reach, 6.0-8.0 s).
const SetSpec kBehind{"reach_2cam",
                      "behind_the_arm_2cam.yaml 6.0-8.0 s: a hand under the raised arm",
                      "datasets/scenarios/behind_the_arm_2cam.yaml",
                      6.0,
                      60,
                      false};

/// Ray casting plus the Kinect V2 noise model, for one camera.
class FrameRenderer {
 public:
  FrameRenderer(const geometry::CameraConfig& config, std::uint64_t seed)
      : camera_(config),
        renderer_(camera_),
        noise_(sim::DepthNoiseConfig{}, config.min_range, config.max_range),
        rng_(seed) {}
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  perception::DepthFrame render(const sim::Scene& scene) {
    renderer_.render(scene, image_);
    perception::DepthFrame f;
    noise_.apply(image_, scene, rng_, f.depth_mm);
    f.width = image_.width;
    f.height = image_.height;
    return f;
  }

 private:
  geometry::PinholeCamera camera_;  // before renderer_, which keeps a reference to it
  sim::Renderer renderer_;
  sim::DepthNoise noise_;
  std::mt19937_64 rng_;
  sim::RenderImage image_;
};

/// The camera with its image scaled by s per axis (intrinsics scaled, pixel centres kept).
geometry::CameraConfig scaledCamera(geometry::CameraConfig c, double s) {
  geometry::Intrinsics& k = c.intrinsics;
  k.width = static_cast<int>(std::lround(k.width * s));
  k.height = static_cast<int>(std::lround(k.height * s));
  k.fx *= s;
  k.fy *= s;
  k.cx = (k.cx + 0.5) * s - 0.5;
  k.cy = (k.cy + 0.5) * s - 0.5;
  return c;
}

std::string scaleSuffix(double s) {
  return s == 1.0 ? "" : "@1/" + std::to_string(static_cast<int>(std::lround(1.0 / s)));
}

void addBoard(sim::Scene& scene) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.1, 0.9);
  const auto id = scene.addObject("board", sim::ObjectKind::kMovable, sim::Material::kMatte);
  scene.addBox(id, sim::makeBox(pose, Eigen::Vector3d(1.6, 1.0, 0.02)));
}

BenchFrame makeFrame(const sim::SimFrame& f, perception::DepthFrame depth) {
  BenchFrame b;
  b.depth = std::move(depth);
  b.robot = f.robot_state;
  b.joint_age = f.depth.timestamp - f.robot_state.timestamp;
  b.scenario_time = f.depth.timestamp;
  b.person_in_danger = f.truth.person_in_danger;
  return b;
}

/// Renders the spec's frames once per scale; the scenes come from the simulator (world and
/// truth only), the depth images from one renderer per scale.
std::vector<FrameSet> renderSet(const SetSpec& spec, const std::vector<double>& scales) {
  const config::ScenarioConfig scenario =
      config::loadScenario(std::string(CELLGUARD_SOURCE_DIR) + "/" + spec.scenario);
  const perception::MonitorSetup setup = config::monitorSetup(scenario.cell);
  std::vector<FrameSet> out;
  std::vector<std::unique_ptr<FrameRenderer>> renderers;
  for (const double s : scales) {
    FrameSet set;
    set.name = spec.name + scaleSuffix(s);
    set.description = spec.description;
    set.setup = setup;
    set.setup.robot_obeys =
        false;  // the recorded robot obeys no monitor: its joints say when it moves
    set.setup.camera = scaledCamera(setup.camera, s);
    renderers.push_back(std::make_unique<FrameRenderer>(set.setup.camera, 1000 + out.size()));
    out.push_back(std::move(set));
  }
  sim::SimOptions options;
  options.render = false;  // scenes and truth only; the renderers above draw the images
  config::ScenarioConfig empty = scenario;
  empty.person.present = false;  // the empty cell the monitor learns from
  sim::Simulator learn(empty, options);
  for (int i = 0; i < setup.monitor.background.frames; ++i) {
    const sim::SimFrame f = learn.step();
    for (size_t k = 0; k < out.size(); ++k)
      out[k].background.push_back(makeFrame(f, renderers[k]->render(learn.lastScene())));
  }
  sim::Simulator simulator(scenario, options);
  const long first = std::lround(spec.t0 * setup.camera.rate_hz);
  for (long i = 0; i < first; ++i) simulator.step();
  for (int i = 0; i < spec.count; ++i) {
    const sim::SimFrame f = simulator.step();
    sim::Scene scene = simulator.lastScene();
    if (spec.board) addBoard(scene);
    for (size_t k = 0; k < out.size(); ++k)
      out[k].frames.push_back(makeFrame(f, renderers[k]->render(scene)));
  }
  return out;
}

/// The spec's frames from every camera of its scenario's cell: camera 0 in BenchFrame::depth,
/// the others in BenchFrame::more.
FrameSet renderCameras(const SetSpec& spec) {
  const config::ScenarioConfig scenario =
      config::loadScenario(std::string(CELLGUARD_SOURCE_DIR) + "/" + spec.scenario);
  const config::CellConfig& cell = scenario.cell;
  FrameSet set;
  set.name = spec.name;
  set.description = spec.description;
  set.setup = config::monitorSetup(cell);
  set.setup.robot_obeys = false;  // the scenario's robot obeys no monitor here
  std::vector<std::unique_ptr<FrameRenderer>> renderers;
  for (size_t k = 0; k < cell.cameras.size(); ++k)
    renderers.push_back(std::make_unique<FrameRenderer>(cell.cameras[k], 2000 + 17 * k));
  auto frameOf = [&](const sim::SimFrame& f, const sim::Scene& scene) {
    BenchFrame b = makeFrame(f, renderers[0]->render(scene));
    for (size_t k = 1; k < renderers.size(); ++k) {
      b.more.push_back(renderers[k]->render(scene));
      b.more.back().camera = static_cast<int>(k);
    }
    return b;
  };
  sim::SimOptions options;
  options.render = false;  // scenes and truth only; the renderers above draw the images
  config::ScenarioConfig empty = scenario;
  empty.person.present = false;
  sim::Simulator learn(empty, options);
  for (int i = 0; i < set.setup.monitor.background.frames; ++i) {
    const sim::SimFrame f = learn.step();
    set.background.push_back(frameOf(f, learn.lastScene()));
  }
  sim::Simulator simulator(scenario, options);
  const long first = std::lround(spec.t0 * set.setup.camera.rate_hz);
  for (long i = 0; i < first; ++i) simulator.step();
  for (int i = 0; i < spec.count; ++i) {
    const sim::SimFrame f = simulator.step();
    set.frames.push_back(frameOf(f, simulator.lastScene()));
  }
  return set;
}

BenchData render() {
  const auto start = std::chrono::steady_clock::now();
  std::fprintf(stderr, "bench: rendering the frames (simulator, Kinect V2 noise)...\n");
  BenchData d;
  std::vector<FrameSet> reach = renderSet(kReach, {1.0, 0.5, 0.25});
  d.sets.push_back(std::move(reach[0]));
  d.scaled.push_back(std::move(reach[2]));
  d.scaled.push_back(std::move(reach[1]));
  d.sets.push_back(std::move(renderSet(kEmpty, {1.0})[0]));
  d.sets.push_back(std::move(renderSet(kChanged, {1.0})[0]));
  d.two_cameras = renderCameras(kBehind);
  d.render_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "bench: frames ready in %.1f s\n", d.render_seconds);
  return d;
}

}  // namespace

const BenchData& benchData() {
  static const BenchData data = render();
  return data;
}

perception::FrameSet frameSetOf(const BenchFrame& frame) {
  perception::FrameSet set{frame.depth};
  set.insert(set.end(), frame.more.begin(), frame.more.end());
  return set;
}

const FrameSet& frameSet(const std::string& name) {
  const BenchData& d = benchData();
  if (name == d.two_cameras.name) return d.two_cameras;
  for (const auto* list : {&d.sets, &d.scaled})
    for (const FrameSet& s : *list)
      if (s.name == name) return s;
  throw std::invalid_argument("bench: no frame set '" + name + "'");
}

void stamp(BenchFrame& frame, std::uint64_t i, double rate_hz) {
  frame.depth.index = i;
  frame.depth.timestamp = static_cast<double>(i) / rate_hz;
  for (perception::DepthFrame& m : frame.more) {
    m.index = i;
    m.timestamp = frame.depth.timestamp;
  }
  frame.robot.timestamp = frame.depth.timestamp - frame.joint_age;
}

std::unique_ptr<perception::Monitor> learnedMonitor(const FrameSet& set, std::uint64_t& next) {
  auto monitor = std::make_unique<perception::Monitor>(set.setup);
  for (BenchFrame f : set.background) {
    stamp(f, next++, set.setup.camera.rate_hz);
    if (f.more.empty()) {
      monitor->process(f.depth, f.robot);
    } else {
      monitor->process(frameSetOf(f), f.robot);
    }
  }
  if (monitor->learning())
    throw std::runtime_error("bench: " + set.name + ": the monitor did not learn a background");
  return monitor;
}

bool stops(const perception::FrameResult& r) {
  return !r.halt_reasons.empty() || !r.confirm_requests.empty();
}

std::string reasons(const perception::FrameResult& r) {
  std::string out;
  for (const perception::Reason reason : r.halt_reasons)
    out += (out.empty() ? "" : "+") + std::string(perception::toString(reason));
  if (!r.confirm_requests.empty()) out += (out.empty() ? "" : "+") + std::string("confirm");
  return out.empty() ? "none" : out;
}

const std::vector<Reference>& referenceDecisions(const FrameSet& set) {
  static std::map<std::string, std::vector<Reference>> cache;
  auto [it, inserted] = cache.try_emplace(set.name);
  if (!inserted) return it->second;
  std::uint64_t next = 0;
  const auto monitor = learnedMonitor(set, next);
  for (BenchFrame f : set.frames) {
    stamp(f, next++, set.setup.camera.rate_hz);
    const perception::FrameResult r = monitor->process(f.depth, f.robot);
    it->second.push_back({stops(r), reasons(r)});
  }
  return it->second;
}

}  // namespace cellguard::bench
