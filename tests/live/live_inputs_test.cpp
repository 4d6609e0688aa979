// live_inputs.csv: what a live run gave the monitor between frames, read back exactly.
#include "app/dataset/live_inputs.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "app/dataset/dataset_reader.hpp"
#include "tests/live/live_support.hpp"

namespace cellguard::dataset {
namespace {

TEST(LiveInputs, RoundTripKeepsOrderTimesAndSources) {
  const auto file = test::freshDir("inputs") / "live_inputs.csv";
  {
    LiveInputWriter w(file);
    w.write({LiveInput::Kind::kTick, -1, 0.05, {}});
    w.write({LiveInput::Kind::kCommand, 7, 1.234567, {perception::CommandKind::kStop, "ur: a, b"}});
    w.write({LiveInput::Kind::kCommand, 7, 1.3, {perception::CommandKind::kResume, "ui"}});
  }
  const auto in = readLiveInputs(file);
  ASSERT_EQ(in.size(), 3u);
  EXPECT_EQ(in[0].kind, LiveInput::Kind::kTick);
  EXPECT_EQ(in[0].after_frame, -1);
  EXPECT_DOUBLE_EQ(in[1].time, 1.234567);
  EXPECT_EQ(in[1].command.kind, perception::CommandKind::kStop);
  EXPECT_EQ(in[1].command.source, "ur: a; b");  // commas would break the CSV
  EXPECT_EQ(in[2].command.kind, perception::CommandKind::kResume);
}

TEST(LiveInputs, BadRowsNameTheFileAndLine) {
  const auto dir = test::freshDir("inputs_bad");
  const auto check = [&](const std::string& body, const std::string& expected) {
    std::ofstream(dir / "x.csv") << "after_frame,time,kind,source\n" << body;
    try {
      readLiveInputs(dir / "x.csv");
      ADD_FAILURE() << "accepted: " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  check("3,1.0,jump,\n", "x.csv:2: expected");
  check("3,abc,tick,\n", "x.csv:2:");
  check("3,1.0,tick,\n2,1.1,tick,\n", "x.csv:3: after_frame goes backwards");
}

}  // namespace
}  // namespace cellguard::dataset
