#include "tests/run/run_support.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

#include "app/sim/sim_dataset_writer.hpp"
#include "app/sim/simulator.hpp"
#include "config/scenario.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace fs = std::filesystem;

namespace {

// This process's scratch root, removed when the process ends (ctest runs each test in its own
// process, and every run of a recorded dataset is hundreds of MB): set CELLGUARD_KEEP_TEST_FILES
// to keep it for a look afterwards.
struct ScratchRoot {
  fs::path path = fs::temp_directory_path() / ("cellguard_run_" + std::to_string(::getpid()));
  ~ScratchRoot() {
    if (std::getenv("CELLGUARD_KEEP_TEST_FILES") != nullptr) return;
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

const fs::path& scratchRoot() {
  static const ScratchRoot root;
  return root.path;
}

}  // namespace

fs::path freshDir(const std::string& name) {
  const fs::path dir = scratchRoot() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path simulateDataset(const std::string& name, double seconds, const fs::path& dir,
                         bool clouds) {
  const fs::path file = sourcePath("datasets/scenarios/" + name + ".yaml");
  config::ScenarioConfig scenario = config::loadScenario(file);
  scenario.duration = seconds;
  scenario.mode = "open_loop";
  sim::Simulator simulator(scenario);
  sim::SimDatasetWriter writer(dir, scenario.cell, simulator.camera(), {clouds, 1});
  while (!simulator.done()) writer.write(simulator.step());
  config::DatasetInfo info;
  info.name = scenario.name;
  info.duration = seconds;
  info.mode = "open_loop";
  writer.finish(info);
  return dir;
}

std::vector<std::string> readLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void writeLines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& l : lines) out << l << "\n";
}

}  // namespace cellguard::test
