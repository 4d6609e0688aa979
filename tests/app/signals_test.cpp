// The scripts' synchronisation (docs/simulator.md, "Signals"): a robot waypoint that waits for the
// person's signal, a person who waits for the robot's, and a hidden part the person installs.
#include <gtest/gtest.h>

#include <string>

#include "app/sim/simulator.hpp"
#include "config/config_error.hpp"
#include "config/scenario.hpp"

namespace cellguard::sim {
namespace {

const std::string kHead =
    "name: signals\ncell: " + config::shippedConfig("cells/engine_assembly.yaml").string() +
    "\nduration: 8\n";

// The robot reaches its first waypoint at 1 s and waits there for `go`, which the person raises
// at 3 s; on reaching the second (at 4 s) it raises `there`, for which the person waits before
// walking off. The person also installs a hidden part, absent from the scene until then.
const std::string kScript = R"(
objects:
  - {name: part, shape: box, pose: {xyz: [0.3, 1.0, 0.03], rpy: [0, 0, 0]}, size: [0.04, 0.1, 0.06],
     movable: true, hidden: true}
robot:
  trajectory:
    - {q: [0.3, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 1.0, wait: go}
    - {q: [0.6, -1.5708, 1.5708, -1.5708, -1.5708, 0.0], duration: 1.0, signal: there}
person:
  start: [0.3, 1.6]
  actions:
    - {type: install, object: part, hand: right, duration: 0.5}
    - {type: signal, at: 3.0, signal: go}
    - {type: wait, signal: there}
    - {type: walk, to: [0.3, 2.2], speed: 1.0}
)";

TEST(SignalsTest, TheRobotWaitsForThePersonAndThePersonForTheRobot) {
  const config::ScenarioConfig s = config::parseScenario(kHead + kScript, "signals.yaml", ".");
  SimOptions fast;
  fast.render = false;
  Simulator sim(s, fast);
  double left = -1.0, installed = -1.0;
  while (!sim.done()) {
    const SimFrame f = sim.step();
    const double t = f.truth.timestamp;
    const double q0 = sim.robot().q()[0];
    if (t > 1.05 && t < 3.0) {
      EXPECT_NEAR(q0, 0.3, 1e-9) << "t " << t;  // waiting for `go`
      EXPECT_TRUE(sim.robot().waiting());
      EXPECT_EQ(sim.robot().waitingFor(), "go");
    }
    if (left < 0.0 && sim.personScript()->position().y() > 1.61) left = t;
    const bool in_scene = f.truth.objects_mask.count() > 0;
    if (installed < 0.0 && in_scene) installed = t;
  }
  EXPECT_NEAR(sim.signals().time("go"), 3.0, 0.01);
  EXPECT_NEAR(sim.signals().time("there"), 4.0, 0.05);  // 1 s of motion after `go`
  EXPECT_GT(left, sim.signals().time("there"));
  EXPECT_LT(left, sim.signals().time("there") + 0.1);
  EXPECT_GT(installed, 0.3);  // the hand first travels there and holds 0.5 s
  EXPECT_LT(installed, 2.0);
  EXPECT_NEAR(sim.robot().q()[0], 0.6, 1e-9);
}

std::string errorOf(const std::string& yaml) {
  try {
    config::parseScenario(kHead + yaml, "bad.yaml", ".");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SignalsTest, AWaitForASignalNobodyRaisesAndInstallingAVisibleBoxAreErrors) {
  EXPECT_NE(errorOf("robot: {trajectory: [{q: [0, 0, 0, 0, 0, 0], duration: 1, wait: x}]}\n")
                .find("bad.yaml: robot.trajectory[0].wait: 'x' is not raised by any"),
            std::string::npos)
      << errorOf("robot: {trajectory: [{q: [0, 0, 0, 0, 0, 0], duration: 1, wait: x}]}\n");
  EXPECT_NE(errorOf("person: {start: [0, 2], actions: [{type: wait, signal: y}]}\n")
                .find("person.actions[0].signal: 'y' is not raised"),
            std::string::npos);
  const std::string box =
      "objects: [{name: b, shape: box, pose: {xyz: [0, 1, 0.03], rpy: [0, 0, 0]}, size: [0.1, "
      "0.1, 0.06], movable: true}]\n";
  EXPECT_NE(errorOf(box + "person: {start: [0, 2], actions: [{type: install, object: b}]}\n")
                .find("person.actions[0].object: 'b' is not a hidden movable box"),
            std::string::npos);
  EXPECT_NE(errorOf("person: {start: [0, 2], actions: [{type: walk, to: [0, 1], signal: z}]}\n")
                .find("person.actions[0].signal: does not apply to 'walk'"),
            std::string::npos);
}

}  // namespace
}  // namespace cellguard::sim
