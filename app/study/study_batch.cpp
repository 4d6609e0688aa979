#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "app/study/study_format.hpp"
#include "app/study/study_run.hpp"
#include "app/version.hpp"
#include "config/scenario.hpp"

namespace cellguard::study {
namespace {

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

bool same(double a, double b) { return std::abs(a - b) < 1e-9; }

std::filesystem::path runFolder(const std::filesystem::path& out, const RunSpec& s) {
  std::string variant = s.variant;
  std::replace(variant.begin(), variant.end(), ' ', '_');
  return out / "runs" / (variant + "_" + modeName(s.mode) + "_seed" + std::to_string(s.seed));
}

std::vector<RunSpec> specs(const StudyOptions& o, double nominal_margin) {
  const Mode modes[] = {Mode::kFenced, Mode::kShared, Mode::kSharedIdeal};
  std::vector<RunSpec> out;
  auto add = [&](const std::string& variant, double speed, double margin, int seeds) {
    for (int seed = 1; seed <= seeds; ++seed)
      for (Mode m : modes) {
        RunSpec s;
        s.mode = m;
        s.seed = seed;
        s.variant = variant;
        s.speed_scale = speed;
        s.danger_margin = margin;
        out.push_back(s);
      }
  };
  add("nominal", 1.0, nominal_margin, o.seeds);
  const int n = std::min(o.sensitivity_seeds, o.seeds);
  if (n <= 0) return out;
  for (double s : o.speed_scales)
    if (!same(s, 1.0)) add("speed " + fixed(s, 2), s, nominal_margin, n);
  for (double m : o.danger_margins)
    if (!same(m, nominal_margin)) add("margin " + fixed(m, 2), 1.0, m, n);
  return out;
}

}  // namespace

StudyResult runStudy(const StudyOptions& options,
                     const std::function<void(int, int, const RunResult&)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const std::filesystem::path cell_file = config::shippedConfig("cells/engine_assembly.yaml");
  const double nominal =
      config::loadScenario(config::shippedConfig("../datasets/scenarios/engine_assembly.yaml"))
          .cell.zones.danger_margin;
  StudyOptions o = options;
  if (o.danger_margins.empty()) o.danger_margins = {nominal, nominal + 0.1, nominal + 0.2};
  const std::vector<RunSpec> todo = specs(o, nominal);

  StudyResult result;
  result.info.seeds = o.seeds;
  result.info.sensitivity_seeds = std::min(o.sensitivity_seeds, o.seeds);
  result.info.speed_scales = o.speed_scales;
  result.info.danger_margins = o.danger_margins;
  std::sort(result.info.speed_scales.begin(), result.info.speed_scales.end());
  std::sort(result.info.danger_margins.begin(), result.info.danger_margins.end());
  result.info.nominal_danger_margin = nominal;
  result.info.cell = cell_file.string();
  result.info.version = kVersion;
  result.runs.resize(todo.size());

  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (size_t i = next++; i < todo.size(); i = next++) {
      try {
        const RunSpec& s = todo[i];
        const std::filesystem::path dir = o.out.empty() || s.mode != Mode::kShared
                                              ? std::filesystem::path()
                                              : runFolder(o.out, s);
        result.runs[i] = runAssembly(s, o.model, dir);
        std::lock_guard<std::mutex> lock(mutex);
        if (progress) progress(++done, static_cast<int>(todo.size()), result.runs[i]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = todo.size();
      }
    }
  };
  const int jobs =
      o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(todo.size())); ++j)
    threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  result.info.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace cellguard::study
