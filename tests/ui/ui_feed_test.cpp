// The feed between the monitor loop and the operator views: what it hands over, how often,
// and that a view can stop the robot but never make it move.
#include "app/ui/ui_feed.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "config/cell_config.hpp"
#include "tests/support/data.hpp"

namespace cellguard::ui {
namespace {

using perception::Command;
using perception::CommandKind;

/// A view that keeps what it is given and sends what the test queues.
class RecordingSink : public UiSink {
 public:
  explicit RecordingSink(double rate) : rate_(rate) {}
  void publish(std::shared_ptr<const UiFrame> frame) override { frames.push_back(frame); }
  double maxRateHz() const override { return rate_; }
  std::vector<Command> takeCommands() override { return std::move(outgoing); }
  live::LinkHealth health() const override {
    live::LinkHealth h;
    h.name = "recording";
    h.connected = true;
    return h;
  }
  void close() override {
    ++closed;
    if (closes) ++*closes;
  }

  std::vector<std::shared_ptr<const UiFrame>> frames;
  std::vector<Command> outgoing;
  int closed = 0;
  int* closes = nullptr;  ///< counts close() calls outside the sink, which the feed destroys

 private:
  double rate_;
};

class UiFeedTest : public ::testing::Test {
 protected:
  UiFeedTest()
      : cell(config::loadCellConfig(test::sourcePath("config/cells/engine_assembly.yaml"))),
        monitor(config::monitorSetup(cell)) {}

  UiFeed makeFeed(double rate) {
    auto sink = std::make_unique<RecordingSink>(rate);
    recorder = sink.get();
    std::vector<std::unique_ptr<UiSink>> sinks;
    sinks.push_back(std::move(sink));
    return UiFeed(cell, std::move(sinks));
  }

  static UiContext context() {
    UiContext c;
    c.frame = 7;
    c.state = perception::SafetyState::kHalt;
    c.reasons = {"intrusion"};
    return c;
  }

  config::CellConfig cell;
  perception::Monitor monitor;
  RecordingSink* recorder = nullptr;
};

TEST_F(UiFeedTest, ASnapshotHoldsTheGridTheZonesAndTheCellsButtons) {
  UiFeed feed = makeFeed(30.0);
  perception::FrameResult result;
  result.clusters.resize(1);
  result.confirm_requests.push_back({0, {5, 6, 7}});
  feed.update(monitor, &result, context);
  ASSERT_EQ(recorder->frames.size(), 1u);
  const UiFrame& f = *recorder->frames[0];
  const std::size_t cells =
      static_cast<std::size_t>(cell.workspace.grid.width) * cell.workspace.grid.height;
  EXPECT_EQ(f.seq, 1u);
  EXPECT_EQ(f.frame, 7u);
  EXPECT_EQ(f.reasons, std::vector<std::string>{"intrusion"});
  EXPECT_EQ(f.danger.size(), cells);
  EXPECT_EQ(f.robot.size(), cells);
  EXPECT_EQ(f.heights.size(), cells);
  EXPECT_EQ(f.grid.width, cell.workspace.grid.width);
  EXPECT_DOUBLE_EQ(f.table_height, cell.workspace.table_height);
  ASSERT_EQ(f.confirm.size(), 1u);
  EXPECT_EQ(f.confirm[0].cells, (std::vector<int>{5, 6, 7}));
  ASSERT_EQ(f.buttons.size(), cell.buttons.size());
  for (std::size_t i = 0; i < f.buttons.size(); ++i) {
    EXPECT_EQ(f.buttons[i].name, cell.buttons[i].name);
    EXPECT_DOUBLE_EQ(f.buttons[i].x, cell.buttons[i].button.x);
    EXPECT_DOUBLE_EQ(f.buttons[i].radius, cell.buttons[i].button.radius);
    EXPECT_EQ(f.buttons[i].look, ButtonLook::kIdle);
  }
}

TEST_F(UiFeedTest, SnapshotsComeNoFasterThanTheViewAsksUnlessThereAreEvents) {
  UiFeed feed = makeFeed(2.0);  // one every 0.5 s
  perception::FrameResult result;
  for (int i = 0; i < 20; ++i) feed.update(monitor, &result, context);
  EXPECT_EQ(recorder->frames.size(), 1u) << "20 frames in far less than 0.5 s: one snapshot";

  perception::Event press;
  press.reason = perception::Reason::kButton;
  press.detail = cell.buttons.at(0).name;
  result.events = {press};
  feed.update(monitor, &result, context);
  ASSERT_EQ(recorder->frames.size(), 2u) << "an event is shown at once";
  ASSERT_EQ(recorder->frames[1]->events.size(), 1u);
  EXPECT_EQ(recorder->frames[1]->buttons.at(0).look, ButtonLook::kFired);

  feed.addEvents({press});  // between frames: a tick or a command's events
  feed.update(monitor, nullptr, context);
  EXPECT_EQ(recorder->frames.size(), 3u);
  std::this_thread::sleep_for(std::chrono::milliseconds(520));
  result.events.clear();
  feed.update(monitor, &result, context);
  EXPECT_EQ(recorder->frames.size(), 4u) << "due again after the view's period";
  EXPECT_TRUE(recorder->frames[3]->events.empty()) << "events are shown once";
}

TEST_F(UiFeedTest, OnlyStopIsTakenFromAView) {
  UiFeed feed = makeFeed(10.0);
  recorder->outgoing = {{CommandKind::kResume, "page"},
                        {CommandKind::kStop, "page"},
                        {CommandKind::kConfirm, "page"}};
  const std::vector<Command> taken = feed.takeCommands();
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].kind, CommandKind::kStop);
  EXPECT_EQ(taken[0].source, "page");
  EXPECT_TRUE(feed.takeCommands().empty());
}

TEST_F(UiFeedTest, ClosingTheFeedClosesEveryView) {
  int closes = 0;
  {
    UiFeed feed = makeFeed(10.0);
    recorder->closes = &closes;
    feed.close();
    EXPECT_EQ(closes, 1);
  }
  EXPECT_EQ(closes, 2) << "the feed closes its views again when it is destroyed (close() is "
                          "idempotent for a view)";
}

}  // namespace
}  // namespace cellguard::ui
