#include "tests/run/run_support.hpp"

#include <fstream>

#include "app/sim/sim_dataset_writer.hpp"
#include "app/sim/simulator.hpp"
#include "config/scenario.hpp"
#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::test {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) { return scratchDir(name); }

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
