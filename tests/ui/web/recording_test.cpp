#include "app/ui/web/recording.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace cellguard::ui::web {
namespace {

std::shared_ptr<UiFrame> snapshot(double time, bool event) {
  auto f = std::make_shared<UiFrame>();
  f->time = time;
  f->frame = static_cast<std::uint64_t>(time * 30);
  f->grid.width = f->grid.height = 4;
  f->danger.assign(16, 0);
  f->robot.assign(16, 0);
  f->changes.assign(16, 0);
  f->hidden.assign(16, 0);
  f->heights.assign(16, 0.0f);
  if (event) f->events.push_back({});
  return f;
}

TEST(RecordingSink, KeepsOneSnapshotPerPeriodAndEveryOneWithEvents) {
  RecordingSink::Options o;
  o.period_s = 0.1;
  o.cell_name = "cell";
  o.markers = {{0.1, 0.2, 0.0}, {0.5, 0.2, 0.0}, {0.5, 0.6, 0.0}};
  RecordingSink rec(o);
  for (int i = 0; i < 30; ++i) rec.publish(snapshot(i / 30.0, i == 7));  // 1 s at 30 Hz
  // 0, 0.1, ..., 0.9 s: ten, and frame 7's event (0.233 s) between them.
  EXPECT_GE(rec.frames(), 10u);
  EXPECT_LE(rec.frames(), 12u);
  const nlohmann::json doc = nlohmann::json::parse(rec.document());
  EXPECT_EQ(doc["cell"]["name"], "cell");
  EXPECT_EQ(doc["cell"]["grid"]["width"], 4);
  ASSERT_EQ(doc["cell"]["markers"].size(), 3u);
  EXPECT_EQ(doc["cell"]["markers"][2]["y"], 0.6);
  ASSERT_EQ(doc["frames"].size(), rec.frames());
  int events = 0;
  for (const auto& f : doc["frames"]) events += static_cast<int>(f["events"].size());
  EXPECT_EQ(events, 1);
}

TEST(RecordingSink, ALongRunStaysBounded) {
  RecordingSink::Options o;
  o.period_s = 0.1;
  o.max_frames = 100;
  RecordingSink rec(o);
  for (int i = 0; i < 30 * 600; ++i) rec.publish(snapshot(i / 30.0, i % 900 == 0));  // 10 min
  EXPECT_LT(rec.frames(), 100u);
  EXPECT_GT(rec.frames(), 30u);
  const nlohmann::json doc = nlohmann::json::parse(rec.document());
  int events = 0;
  double last = -1;
  for (const auto& f : doc["frames"]) {
    events += static_cast<int>(f["events"].size());
    EXPECT_GT(f["time"].get<double>(), last);
    last = f["time"].get<double>();
  }
  EXPECT_EQ(events, 20);  // no event is thinned away
}

}  // namespace
}  // namespace cellguard::ui::web
