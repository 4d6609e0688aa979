// cellguard_bench: Google Benchmark of cellguard's per-frame path against the PCL and OctoMap
// baselines on the same frames (docs/benchmark.md). Besides Google Benchmark's flags:
//   --json=PATH   write the summary (bench.json) there
//   --quiet       no per-benchmark console output, only the summary table
//   --fail-on-mismatch   exit with 1 when a baseline decided a frame otherwise than cellguard,
//                 or when no baseline frame was checked (the test suite's smoke run)
// The summary table goes to stdout at the end; progress and decision mismatches to stderr.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "perception/row_locate.hpp"
#include "tests/bench/bench_frames.hpp"
#include "tests/bench/bench_report.hpp"
#include "tests/bench/benchmarks.hpp"

namespace {

class QuietReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

std::vector<double> loadAverage() {
  double a = 0, b = 0, c = 0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &a, &b, &c) != 3) a = b = c = 0;
    std::fclose(f);
  }
  return {a, b, c};
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path;
  bool quiet = false, fail_on_mismatch = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--json=", 0) == 0)
      json_path = a.substr(7);
    else if (a == "--quiet")
      quiet = true;
    else if (a == "--fail-on-mismatch")
      fail_on_mismatch = true;
    else
      args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  omp_set_num_threads(1);  // Debian's OctoMap is built with OpenMP: one core for every pipeline
  const std::vector<double> load_before = loadAverage();
  using namespace cellguard::bench;
  benchData();
  registerMonitorBenchmarks();
  registerBaselineBenchmarks();
  if (quiet) {
    QuietReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  Report::get().print(stdout);
  Report::get().printSteps(stdout);
  const std::vector<double> load_after = loadAverage();
  const bool avx2 = cellguard::perception::locateUsesAvx2();
  std::printf(
      "load average (1 min) %.2f before, %.2f after, on %u CPUs; one thread per pipeline; "
      "cellguard's raster pass built for %s\n",
      load_before[0], load_after[0], std::thread::hardware_concurrency(),
      avx2 ? "AVX2" : "the baseline CPU");
  nlohmann::json j = Report::get().json();
  j["machine"] = {{"load_average_before", load_before},
                  {"load_average_after", load_after},
                  {"cpus", std::thread::hardware_concurrency()},
                  {"threads", 1},
                  {"raster_pass", avx2 ? "avx2" : "baseline"},
                  {"render_seconds", benchData().render_seconds}};
  if (!json_path.empty()) {
    std::ofstream(json_path) << j.dump(2) << "\n";
    std::fprintf(stderr, "bench: wrote %s\n", json_path.c_str());
  }
  benchmark::Shutdown();
  if (fail_on_mismatch) {
    const int bad = Report::get().mismatches(), checked = Report::get().checkedFrames();
    if (bad > 0 || checked == 0) {
      std::fprintf(stderr, "bench: %d of %d checked baseline frames decided otherwise%s\n", bad,
                   checked,
                   checked == 0 ? " (none checked: does the filter name a baseline?)" : "");
      return 1;
    }
  }
  return 0;
}
