// An hour of simulated time through `cellguard monitor` (label `long`, not in the default
// suite: `scripts/test -L long`): resident memory stays flat and the event log is complete.
// CELLGUARD_LONG_RUN_S shortens the run (seconds of simulated time, default 3600).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

double runSeconds() {
  const char* env = std::getenv("CELLGUARD_LONG_RUN_S");
  return env ? std::atof(env) : 3600.0;
}

TEST(LongRun, MonitorKeepsMemoryFlatAndTheEventLogComplete) {
  const auto dir = freshDir("long_run");
  const double seconds = runSeconds();
  const auto status = dir / "status.json";
  const std::string scenario = sourcePath("datasets/scenarios/engine_assembly.yaml").string();
  const std::string cmd = std::string(CELLGUARD_EXE) + " monitor " +
                          sourcePath("config/cells/engine_assembly.yaml").string() +
                          " --source sim:" + scenario + "@max --duration " +
                          std::to_string(seconds) + " --quiet --status " + status.string() +
                          " --out " + (dir / "out").string() + " 2>" + (dir / "log.txt").string() +
                          " & echo $! > " + (dir / "pid").string() + "; wait";
  std::thread runner([&] { EXPECT_EQ(runCommand("sh -c '" + cmd + "'"), 0); });
  // Sample the status file: resident memory after the first simulated minute and its peak.
  double rss_at_minute = 0.0, rss_peak = 0.0, last_time = 0.0;
  std::ofstream samples(dir / "rss.csv");
  samples << "time_s,rss_mb,frames,halts\n";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::hours(3);
  while (!std::filesystem::exists(dir / "out" / "summary.json") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    std::ifstream in(status);
    if (!in) continue;
    const auto s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_discarded()) continue;
    const double t = s["time_s"].get<double>(), rss = s["rss_mb"].get<double>();
    if (t <= last_time) continue;
    last_time = t;
    samples << t << "," << rss << "," << s["frames"] << "," << s["halts"] << "\n" << std::flush;
    if (t >= 60.0 && rss_at_minute == 0.0) rss_at_minute = rss;
    if (t >= 60.0) rss_peak = std::max(rss_peak, rss);
  }
  runner.join();
  ASSERT_GT(rss_at_minute, 0.0) << "no status after the first simulated minute";
  EXPECT_LT(rss_peak - rss_at_minute, 5.0)
      << "resident memory grew from " << rss_at_minute << " MB to " << rss_peak << " MB";
  std::cout << "long run: " << seconds << " s simulated, rss after 1 min " << rss_at_minute
            << " MB, peak " << rss_peak << " MB (samples in " << (dir / "rss.csv") << ")\n";

  // Every event is a whole JSON line, and the halts the log lists are the summary's.
  const auto summary = nlohmann::json::parse(std::ifstream(dir / "out" / "summary.json"));
  int halts = 0, lines_read = 0;
  for (const std::string& line : lines(dir / "out" / "events.jsonl")) {
    const auto e = nlohmann::json::parse(line, nullptr, false);
    ASSERT_FALSE(e.is_discarded()) << "broken event line: " << line;
    ++lines_read;
    halts += e.value("kind", "") == "halt" ? 1 : 0;
  }
  EXPECT_EQ(halts, summary["halts"].get<int>());
  EXPECT_NEAR(summary["duration_s"].get<double>(), seconds, 1.0);
  std::cout << "long run: " << summary["frames"] << " frames, " << lines_read << " events, "
            << halts << " halts\n";
}

}  // namespace
}  // namespace cellguard::test
