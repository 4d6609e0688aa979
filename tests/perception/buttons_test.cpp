// ButtonPanel on hand-made change clusters: coverage, height band, debounce, combinations.

#include "perception/buttons.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cellguard::perception {
namespace {

struct Panel : ::testing::Test {
  geometry::GridConfig cfg{0.0, 0.0, 0.01, 60, 20};
  geometry::WorkspaceGrid grid{cfg};
  std::vector<float> model = std::vector<float>(static_cast<size_t>(grid.size()), 0.0f);
  std::vector<float> current = model;
  ChangeClusters clusters;
  std::vector<ButtonConfig> buttons;
  std::unique_ptr<ButtonPanel> panel;
  PanelOutput last;  ///< what the latest run() gave

  void SetUp() override {
    for (const auto& [kind, x] :
         {std::pair{ButtonKind::kEnable, 0.1}, {ButtonKind::kGo, 0.3}, {ButtonKind::kStop, 0.5}}) {
      ButtonConfig b;
      b.kind = kind;
      b.x = x;
      b.y = 0.1;
      b.radius = 0.05;
      buttons.push_back(b);
    }
    panel = std::make_unique<ButtonPanel>(grid, std::vector<std::string>{"ENABLE", "GO", "STOP"},
                                          buttons);
    clusters.label.assign(static_cast<size_t>(grid.size()), -1);
  }
  // A hand of the given cluster id over a disk, `above` metres over the table.
  void hand(double x, double radius, float above, int id) {
    for (int c = 0; c < grid.size(); ++c) {
      const Eigen::Vector2d p = grid.center(grid.cellAt(c));
      if (std::hypot(p.x() - x, p.y() - 0.1) <= radius) {
        clusters.label[static_cast<size_t>(c)] = id;
        current[static_cast<size_t>(c)] = above;
      }
    }
    clusters.count = std::max(clusters.count, id + 1);
  }
  std::vector<Command> run(double t) {
    std::vector<std::uint8_t> press(static_cast<size_t>(clusters.count), 0);
    PanelOutput out;
    panel->update(clusters, current, model, t, press, out);
    last = out;
    return out.commands;
  }
};

TEST_F(Panel, GoAloneNeverResumes) {
  hand(0.3, 0.06, 0.08f, 0);
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(run(i / 30.0).empty());
  EXPECT_TRUE(panel->status()[1].held);
}

TEST_F(Panel, EnableAndGoHeldForTheDebounceTimeResumeOnce) {
  hand(0.1, 0.06, 0.08f, 0);
  hand(0.3, 0.06, 0.08f, 1);
  int resumes = 0;
  double first = -1;
  for (int i = 0; i < 30; ++i) {
    for (const auto& c : run(i / 30.0)) {
      resumes += c.kind == CommandKind::kResume;
      if (first < 0) first = i / 30.0;
    }
  }
  EXPECT_EQ(resumes, 1);
  EXPECT_NEAR(first, 0.3, 0.034);
}

// A live recording keeps timestamps to the microsecond: a press held exactly the debounce time
// (9 frames at 30 Hz) counts on the same frame whether its times were rounded or not.
TEST_F(Panel, MicrosecondRoundedTimesFireOnTheSameFrame) {
  hand(0.1, 0.06, 0.08f, 0);
  hand(0.3, 0.06, 0.08f, 1);
  const double start = 2.9333333333333331;  // frame 88 at 30 Hz
  for (const bool rounded : {false, true}) {
    SetUp();
    hand(0.1, 0.06, 0.08f, 0);
    hand(0.3, 0.06, 0.08f, 1);
    int fired_at = -1;
    for (int i = 0; i < 20 && fired_at < 0; ++i) {
      double t = start + i / 30.0;
      if (rounded) t = std::round(t * 1e6) / 1e6;
      for (const auto& c : run(t))
        if (c.kind == CommandKind::kResume) fired_at = i;
    }
    EXPECT_EQ(fired_at, 9) << (rounded ? "rounded" : "exact") << " times";
  }
}

TEST_F(Panel, OneHandOverBothButtonsIsNotTwoHands) {
  hand(0.2, 0.16, 0.08f, 0);
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(run(i / 30.0).empty());
}

TEST_F(Panel, OutsideTheHeightBandOrTooLittleCoverageIsNoPress) {
  hand(0.1, 0.06, 0.5f, 0);   // 50 cm above the table: a forearm passing over, not a press
  hand(0.3, 0.02, 0.08f, 1);  // a fingertip: 16 % of GO
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(run(i / 30.0).empty());
  EXPECT_FALSE(panel->status()[0].touched);
  EXPECT_FALSE(panel->status()[1].touched);
}

TEST_F(Panel, StopActsOnTheFirstFrame) {
  hand(0.5, 0.06, 0.08f, 0);
  const auto commands = run(0.0);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].kind, CommandKind::kStop);
  EXPECT_TRUE(run(1.0 / 30).empty());  // once per press
}

int countResumes(const std::vector<Command>& commands) {
  int n = 0;
  for (const auto& c : commands) n += c.kind == CommandKind::kResume ? 1 : 0;
  return n;
}

// ISO 13851 type III: a box left on ENABLE plus a hand on GO later is not a two-hand press.
TEST_F(Panel, TouchesMoreThanHalfASecondApartNeverResume) {
  hand(0.1, 0.06, 0.08f, 0);  // a box on ENABLE from t = 0
  int resumes = 0;
  for (int i = 0; i < 30; ++i) resumes += countResumes(run(i / 30.0));
  hand(0.3, 0.06, 0.08f, 1);  // a hand on GO at t = 1 s
  for (int i = 30; i < 60; ++i) resumes += countResumes(run(i / 30.0));
  EXPECT_EQ(resumes, 0);
  EXPECT_TRUE(panel->status()[0].held);
  EXPECT_TRUE(panel->status()[1].held);
}

TEST_F(Panel, BothButtonsMustBeReleasedBeforeTheNextCommand) {
  hand(0.1, 0.06, 0.08f, 0);
  hand(0.3, 0.06, 0.08f, 1);
  int resumes = 0, i = 0;
  for (; i < 20; ++i) resumes += countResumes(run(i / 30.0));
  ASSERT_EQ(resumes, 1);
  // GO released and pressed again while ENABLE stays held: ENABLE was not released.
  clusters.label.assign(static_cast<size_t>(grid.size()), -1);
  clusters.count = 0;
  hand(0.1, 0.06, 0.08f, 0);
  for (int k = 0; k < 3; ++k, ++i) resumes += countResumes(run(i / 30.0));
  hand(0.3, 0.06, 0.08f, 1);
  for (int k = 0; k < 20; ++k, ++i) resumes += countResumes(run(i / 30.0));
  EXPECT_EQ(resumes, 1);
  // Both released, both pressed again together: a new command.
  clusters.label.assign(static_cast<size_t>(grid.size()), -1);
  clusters.count = 0;
  for (int k = 0; k < 3; ++k, ++i) run(i / 30.0);
  hand(0.1, 0.06, 0.08f, 0);
  hand(0.3, 0.06, 0.08f, 1);
  for (int k = 0; k < 20; ++k, ++i) resumes += countResumes(run(i / 30.0));
  EXPECT_EQ(resumes, 2);
}

TEST_F(Panel, AButtonCoveredPastItsObstructionTimeIsObstructedAndGivesNoCommand) {
  hand(0.1, 0.06, 0.08f, 0);  // ENABLE covered for good
  hand(0.5, 0.06, 0.08f, 2);  // and STOP
  int obstructed_events = 0, stops = 0;
  bool stop_obstructed = false;
  for (int i = 0; i <= 6 * 30; ++i) {
    for (const auto& c : run(i / 30.0)) stops += c.kind == CommandKind::kStop ? 1 : 0;
    obstructed_events += static_cast<int>(last.obstructed.size());
    stop_obstructed |= last.stop_obstructed;
    EXPECT_EQ(panel->status()[0].obstructed, i / 30.0 > buttons[0].obstruction_time) << i;
  }
  EXPECT_EQ(obstructed_events, 2);  // ENABLE and STOP, once each
  EXPECT_TRUE(stop_obstructed);
  EXPECT_EQ(stops, 1);  // the first touch stopped; covering it on gives nothing more
  // An obstructed ENABLE does not count for a press of GO that starts now.
  hand(0.3, 0.06, 0.08f, 1);
  int resumes = 0;
  for (int i = 6 * 30 + 1; i < 7 * 30; ++i) resumes += countResumes(run(i / 30.0));
  EXPECT_EQ(resumes, 0);
}

}  // namespace
}  // namespace cellguard::perception
