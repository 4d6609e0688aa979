// The ways a review found to make the robot move with a person or an object in its way, one
// test each (docs/monitor.md lists them with the rule each proves). Exact synthetic renders of
// the engine-assembly cell, 1 mm noise; each test states what it guarantees.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "geometry/zones.hpp"
#include "tests/perception/monitor_fixture.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::perception {
namespace {

using test::MonitorHarness;
using test::Scene;

const geometry::JointVector kHome = test::reachPose(1.6);  // the arm reaches toward -y

int confirmRequests(const FrameResult& r) { return static_cast<int>(r.confirm_requests.size()); }

// A person's arm held perfectly still with the hand in Z_d: the arm rises from the table's
// edge toward a shoulder 1.3 m up, so its region reaches above max_object_height and the grid's
// border. It stays a HALT reason, is never offered, and ENABLE+CONFIRM changes nothing.
TEST(Rules, AStillArmInTheDangerZoneIsNeverOfferedForConfirm) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const Eigen::Vector2d at = h.dangerSpot();
  Scene arm;
  arm.capsules.push_back({{at.x(), at.y(), 0.06}, {at.x(), 1.3, 1.3}, 0.05});
  FrameResult r;
  for (int i = 0; i < 20; ++i) {
    r = h.step(arm, kHome);
    EXPECT_EQ(confirmRequests(r), 0) << "frame " << i;
  }
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kIntrusion));
  const long writes = h.monitor().background().columnWrites();
  r = h.pressEnableWith("CONFIRM", arm, kHome);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_EQ(h.monitor().background().columnWrites(), writes);
}

// A box in the danger zone with a hand held still just above it: the hand's region reaches the
// border (the arm comes from outside the grid), so the box beside it is not offered either.
TEST(Rules, ABoxWithAStillHandOverItIsNotOffered) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  const Eigen::Vector2d at = h.dangerSpot();
  Scene s;
  s.boxes.push_back(test::handBox(at.x(), at.y() - 0.03, 0.1, 0.08));
  s.capsules.push_back({{at.x(), at.y() + 0.03, 0.2}, {at.x(), 1.3, 1.3}, 0.04});
  FrameResult r;
  for (int i = 0; i < 20; ++i) r = h.step(s, kHome);
  EXPECT_EQ(confirmRequests(r), 0);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  // The hand goes: the box alone is an object put down and is offered once still.
  Scene box;
  box.boxes = s.boxes;
  for (int i = 0; i < 20; ++i) r = h.step(box, kHome);
  EXPECT_EQ(confirmRequests(r), 1);
}

// Objects left in Z_r while the robot is halted are not the robot's doing: the model does not
// take them, GO is refused while they stand there, and once still they are offered.
TEST(Rules, AToolLeftInTheRobotZoneDuringAHaltIsNotAbsorbedAndBlocksGo) {
  MonitorSetup setup = test::engineSetup();
  setup.monitor.confirm.still_time = 0.3;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  // A spot inside Z_r where a 5 cm tool on the table is seen and lies well clear of the body
  // (beyond the self-filter's padding): under the raised arm's zone, beside its shadow.
  const geometry::Zones zones = h.monitor().zones();
  const geometry::RobotBody body = h.robot().bodyAt(kHome);
  const auto& heights = h.monitor().currentHeights();
  std::optional<Eigen::Vector2d> spot;
  for (int c = 0; c < h.grid().size() && !spot; ++c) {
    const Eigen::Vector2d p = h.grid().center(h.grid().cellAt(c));
    bool fits = body.signedDistance({p.x(), p.y(), 0.06}) > 0.15;
    for (int dy = -4; dy <= 4 && fits; ++dy) {
      for (int dx = -4; dx <= 4 && fits; ++dx) {
        const auto n = h.grid().cellOf(p.x() + 0.01 * dx, p.y() + 0.01 * dy);
        fits = n && zones.robot.at(h.grid().index(*n)) &&
               !std::isnan(heights[static_cast<size_t>(h.grid().index(*n))]);
      }
    }
    if (fits) spot = p;
  }
  Scene reach;  // the person reaches in: HALT
  reach.capsules.push_back({{spot->x(), spot->y(), 0.1}, {spot->x(), 1.3, 1.0}, 0.05});
  ASSERT_EQ(h.step(reach, kHome).state, SafetyState::kHalt);
  Scene tool_left;
  tool_left.boxes.push_back(test::handBox(spot->x(), spot->y(), 0.05, 0.06));
  const long writes = h.monitor().background().columnWrites();
  FrameResult r;
  for (int i = 0; i < 15; ++i) {
    r = h.step(tool_left, kHome);
    EXPECT_EQ(r.model_cells_updated, 0) << "frame " << i;
  }
  EXPECT_EQ(h.monitor().background().columnWrites(), writes);
  EXPECT_EQ(confirmRequests(r), 1);
  r = h.pressEnableWith("GO", tool_left, kHome);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  bool refused = false;
  for (const Event& e : r.events) refused |= e.reason == Reason::kDangerZoneNotClear;
  EXPECT_TRUE(refused);
}

// The footprint of the cells the resting arm hid while learning touches the base, which never
// leaves Z_r. It must still expire where the arm has gone: release_settle after the robot left.
TEST(Rules, TheRestFootprintExpiresWhereTheRobotHasLeft) {
  MonitorSetup setup = test::fastLearningSetup();
  setup.monitor.confirm.release_settle = 0.3;
  MonitorHarness h(setup, Scene{}, /*learn=*/true);
  for (int i = 0; i < 10; ++i) h.step({}, kHome);
  ASSERT_FALSE(h.monitor().learning());
  const Eigen::Vector3d elbow = h.robot().bodyAt(kHome).links[3].a;
  const int under_elbow = h.grid().index(*h.grid().cellOf(elbow.x(), elbow.y()));
  h.step({}, kHome);
  ASSERT_TRUE(h.monitor().zones().robot.at(under_elbow));
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  geometry::JointVector q = kHome;
  for (int i = 0; i < 40; ++i) {  // swing a right angle away, then stay
    q[0] = kHome[0] - std::min(1.0, i / 20.0) * M_PI / 2;
    h.step({}, q);
  }
  const geometry::Zones own = geometry::computeZones(h.grid(), h.robot().bodyAt(q), setup.zones);
  ASSERT_FALSE(own.robot.at(under_elbow));
  EXPECT_FALSE(h.monitor().zones().robot.at(under_elbow));
}

// A change seen only inside Z_r whose neighbours are unseen cells joined to Z_d (a hand may be
// there, unseen) halts even while the robot works.
TEST(Rules, ARobotZoneChangeRunningIntoUnseenDangerHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  const geometry::Zones zones = h.monitor().zones();
  const Eigen::Vector3d tool = h.robot().tool(kHome).translation();
  // From beside the tool outward along +x: the last Z_r cells, then Z_d.
  double edge = tool.x();
  while (zones.robot.at(h.grid().index(*h.grid().cellOf(edge + 0.01, tool.y())))) edge += 0.01;
  const double box_x = edge - 0.035;
  const auto strip = test::pixelsOverTable(h, [&](double x, double y) {
    return x > box_x + 0.025 && x < edge + 0.12 && std::abs(y - tool.y()) < 0.04;
  });
  Scene box;
  box.boxes.push_back(test::handBox(box_x, tool.y(), 0.05, 0.06));
  geometry::JointVector q = kHome;
  FrameResult r;
  for (int i = 0; i < 3; ++i) {
    q[5] += 0.01;  // the wrist turns: the robot is working
    r = h.step(box, q, "", 0.0, test::noDepth(strip));
    if (r.state != SafetyState::kRun) break;
  }
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kUnseenIntrusion));
  EXPECT_EQ(r.model_cells_updated, 0);
}

// A forearm-sized patch at the danger zone's edge that stops returning depth (a black sleeve),
// far below the blind share, halts at once; a few scattered dropouts do not.
TEST(Rules, ABlindPatchAtTheZoneEdgeHaltsAtOnce) {
  MonitorHarness h;
  h.startRunning(kHome);
  const Eigen::Vector2d at = h.dangerSpot();
  const auto sleeve = test::pixelsOverTable(h, [&](double x, double y) {
    return std::abs(x - at.x()) < 0.04 && y > at.y() - 0.2 && y < at.y() + 0.3;
  });
  const FrameResult r = h.step({}, kHome, "", 0.0, test::noDepth(sleeve));
  EXPECT_LT(r.blind_cells, 0.05 * r.danger_cells);  // the share rule alone would not halt
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kBlindDangerZone));
}

TEST(Rules, ScatteredDropoutsInTheDangerZoneDoNotHalt) {
  MonitorHarness h;
  h.startRunning(kHome);
  const Eigen::Vector2d at = h.dangerSpot();
  int k = 0;
  const auto specks = test::pixelsOverTable(h, [&](double x, double y) {
    return std::abs(x - at.x()) < 0.2 && std::abs(y - at.y()) < 0.2 && (k++ % 7) == 0;
  });
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(h.step({}, kHome, "", 0.0, test::noDepth(specks)).state, SafetyState::kRun);
  }
}

// A zone that reaches the grid's edge is partly unwatched: HALT, naming why.
TEST(Rules, AZoneReachingTheGridEdgeHalts) {
  MonitorSetup setup = test::engineSetup();
  setup.grid.origin_y = -0.3;  // the grid starts where the arm's danger zone still reaches
  setup.grid.height = 140;
  MonitorHarness h(setup);
  h.step({}, kHome);
  h.monitor().command({CommandKind::kResume, "test"}, h.time());
  EXPECT_EQ(h.monitor().state(), SafetyState::kHalt);
  const FrameResult r = h.step({}, kHome);
  EXPECT_TRUE(test::hasReason(r, Reason::kZoneOutsideGrid));
}

// Learning waits while the robot moves and while the scene does not hold still, and says why.
TEST(Rules, LearningWaitsForAStillRobotAndAStableScene) {
  MonitorHarness h(test::fastLearningSetup(), Scene{}, /*learn=*/true);
  std::vector<std::string> why;
  auto collect = [&](const FrameResult& r) {
    for (const Event& e : r.events) {
      if (e.reason == Reason::kLearning) why.push_back(e.detail);
    }
  };
  for (int i = 0; i < 20; ++i) collect(h.step({}, test::reachPose(1.6 + 0.02 * i)));
  EXPECT_TRUE(h.monitor().learning());
  for (int i = 0; i < 9; ++i) {  // a person walks through the first still frames
    Scene walker;
    walker.boxes.push_back(test::handBox(-0.8 + 0.15 * i, 0.7, 0.2, 0.5));
    collect(h.step(walker, test::reachPose(2.0)));
  }
  collect(h.step({}, test::reachPose(2.0)));
  EXPECT_TRUE(h.monitor().learning());
  for (int i = 0; i < 11; ++i) collect(h.step({}, test::reachPose(2.0)));
  EXPECT_FALSE(h.monitor().learning());
  ASSERT_EQ(why.size(), 3u);
  EXPECT_NE(why[0].find("moving"), std::string::npos) << why[0];
  EXPECT_NE(why[1].find("changed height"), std::string::npos) << why[1];
  EXPECT_NE(why[2].find("learnt"), std::string::npos) << why[2];
  for (const float z : h.monitor().background().heights()) ASSERT_NEAR(z, 0.0f, 0.006f);
}

// A background loaded from a file that does not match the scene is a FAULT, not a new model:
// the model below has a box that the scene lacks.
TEST(Rules, ALoadedBackgroundThatDoesNotMatchTheSceneFaults) {
  Scene with_box;
  with_box.boxes.push_back(test::handBox(-0.6, 0.7, 0.2, 0.15));
  const MonitorHarness saved(test::engineSetup(), with_box);
  const auto path = test::scratchFile("rules.bt");
  saved.monitor().saveBackground(path);
  MonitorHarness h;  // renders the empty table
  const MonitorSetup& s = h.setup();
  Monitor loaded(s, BackgroundModel::load(path, h.grid(), s.table_height, s.max_height,
                                          backgroundIdentity(s)));
  std::filesystem::remove(path);
  Scene scene;
  scene.addRobot(h.robot().bodyAt(kHome));
  const DepthFrame frame = h.renderer().render(scene, 0, 10.0, 1.0, 7);
  RobotState joints;
  joints.timestamp = 10.0;
  joints.q = kHome;
  joints.valid = true;
  const FrameResult r = loaded.process(frame, joints);
  EXPECT_EQ(r.state, SafetyState::kFault);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kFault, Reason::kBackgroundMismatch));
}

// Two joint readings 0.1 s apart around the frame (a dropped stream): not interpolated across.
TEST(Rules, AGapInTheJointStreamHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  // The previous reading came with the previous frame, 33 ms before this one; the next comes
  // 50 ms after it: 83 ms between the two, more than 3 periods of a 125 Hz stream.
  const FrameResult r = h.step({}, kHome, "", /*skew=*/-0.05);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kStaleJointState));
}

// A frame from another camera of the cell is not this monitor's frame.
TEST(Rules, AFrameFromTheWrongCameraHalts) {
  MonitorHarness h;
  h.startRunning(kHome);
  const FrameResult r = h.step({}, kHome, "", 0.0, [](DepthFrame& f) { f.camera = 1; });
  EXPECT_FALSE(r.evaluated);
  EXPECT_EQ(r.state, SafetyState::kHalt);
  EXPECT_TRUE(test::hasReason(r, Reason::kBadFrame));
}

// A box left on STOP: the first touch stops; covered past its obstruction time, the operator
// can no longer stop with it: FAULT.
TEST(Rules, AnObstructedStopButtonFaults) {
  MonitorSetup setup = test::engineSetup();
  for (auto& b : setup.buttons) b.button.obstruction_time = 1.0;
  MonitorHarness h(setup);
  h.startRunning(kHome);
  Scene box;
  box.boxes.push_back(h.onButton("STOP"));
  FrameResult r = h.step(box, kHome);
  EXPECT_EQ(r.state, SafetyState::kStop);
  bool obstructed = false;
  for (int i = 0; i < 40 && r.state != SafetyState::kFault; ++i) {
    r = h.step(box, kHome);
    for (const Event& e : r.events) obstructed |= e.reason == Reason::kButtonObstructed;
  }
  EXPECT_TRUE(obstructed);
  EXPECT_EQ(r.state, SafetyState::kFault);
  EXPECT_TRUE(test::hasTransition(r, SafetyState::kFault, Reason::kStopObstructed));
}

}  // namespace
}  // namespace cellguard::perception
