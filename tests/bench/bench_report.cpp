#include "tests/bench/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iterator>

namespace cellguard::bench {

const char* const kBaselines[8] = {
    "pcl",         "pcl_changed_only",         "octomap",         "octomap_discretize",
    "pcl_cropped", "pcl_changed_only_cropped", "octomap_cropped", "octomap_discretize_cropped"};
const int kCameraCounts[3] = {1, 2, 4};

namespace {

const char* const kSets[3] = {"reach", "empty", "changed"};
const char* const kScales[2] = {"1/4", "1/2"};

double median(const std::vector<double>& v) { return percentile(v, 0.5); }

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Milliseconds with three significant digits at least (0.123, 12.3, 1234).
std::string ms(double v) { return v >= 100 ? fixed(v, 0) : v >= 10 ? fixed(v, 1) : fixed(v, 3); }

nlohmann::json stats(const std::vector<double>& v, const char* unit) {
  return {{std::string("median_") + unit, median(v)},
          {std::string("p99_") + unit, percentile(v, 0.99)},
          {"samples", v.size()}};
}

const char* const kHeader = "%-28s %7s %10s %9s %9s %9s %8s %11s  %s\n";

void row(std::FILE* out, const std::string& name, const SetRecord& r, double reference,
         const std::string& agree, const std::string& sets) {
  const double m = median(r.frame_ms);
  const double ratio = reference > 0 ? m / reference : 0.0;
  std::fprintf(out, "%-28s %7zu %10s %9s %9s %9s %8s %11s  %s\n", name.c_str(), r.frame_ms.size(),
               ms(m).c_str(), ms(percentile(r.frame_ms, 0.99)).c_str(),
               ms(median(r.cpu_ms)).c_str(), fixed(m > 0 ? 1000.0 / m : 0.0, 1).c_str(),
               fixed(ratio, ratio < 10 ? 2 : 0).c_str(), agree.c_str(), sets.c_str());
}

double threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

}  // namespace

FrameTimer::FrameTimer() : wall_(std::chrono::steady_clock::now()), cpu_ns_(threadCpuNs()) {}

void FrameTimer::stop(SetRecord& record) const {
  const double cpu = threadCpuNs();
  record.frame_ms.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_).count());
  record.cpu_ms.push_back((cpu - cpu_ns_) * 1e-6);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

Report& Report::get() {
  static Report report;
  return report;
}

SetRecord& Report::begin(const std::string& pipeline, const std::string& set) {
  SetRecord& r = records_[pipeline][set];
  r = SetRecord{};
  return r;
}

void Report::check(SetRecord& record, const std::string& pipeline, const FrameSet& set, size_t k,
                   bool stop, const std::string& detail) {
  const Reference& ref = referenceDecisions(set).at(k);
  ++record.checked;
  record.stops += stop ? 1 : 0;
  if (stop == ref.stop) return;
  ++record.mismatches;
  const BenchFrame& f = set.frames.at(k);
  std::fprintf(stderr,
               "bench: MISMATCH %s/%s frame %zu (t = %.2f s, truth person_in_danger = %d): "
               "cellguard %s (%s), %s %s (%s)\n",
               pipeline.c_str(), set.name.c_str(), k, f.scenario_time, f.person_in_danger ? 1 : 0,
               ref.stop ? "HALT" : "RUN", ref.reasons.c_str(), pipeline.c_str(),
               stop ? "HALT" : "RUN", detail.c_str());
}

const SetRecord* Report::find(const std::string& pipeline, const std::string& set) const {
  const auto p = records_.find(pipeline);
  if (p == records_.end()) return nullptr;
  const auto s = p->second.find(set);
  return s == p->second.end() ? nullptr : &s->second;
}

std::vector<double> Report::pooled(const std::string& pipeline, bool cpu) const {
  std::vector<double> all;
  for (const char* set : kSets) {
    if (const SetRecord* r = find(pipeline, set)) {
      const std::vector<double>& v = cpu ? r->cpu_ms : r->frame_ms;
      all.insert(all.end(), v.begin(), v.end());
    }
  }
  return all;
}

int Report::sumOverBaselines(int SetRecord::*count) const {
  int n = 0;
  for (const char* b : kBaselines)
    for (const char* set : kSets)
      if (const SetRecord* r = find(b, set)) n += r->*count;
  return n;
}

int Report::mismatches() const { return sumOverBaselines(&SetRecord::mismatches); }

int Report::checkedFrames() const { return sumOverBaselines(&SetRecord::checked); }

void Report::printSteps(std::FILE* out) const {
  std::map<std::string, std::vector<double>> steps;
  for (const char* set : kSets)
    if (const SetRecord* r = find("cellguard", set))
      for (const auto& [name, v] : r->steps_us)
        steps[name].insert(steps[name].end(), v.begin(), v.end());
  if (steps.empty()) return;
  std::fprintf(out, "cellguard steps, median us (all sets):");
  for (const char* name : {"admit", "zones", "deproject", "filter_raster", "compare", "cluster",
                           "decide", "model", "distance", "total"})
    std::fprintf(out, " %s %s", name, fixed(median(steps[name]), 0).c_str());
  std::fprintf(out, "\n");
}

void Report::print(std::FILE* out) const {
  const double cg = median(pooled("cellguard"));
  std::fprintf(out, kHeader, "pipeline (512x424 frames)", "frames", "median ms", "p99 ms", "cpu ms",
               "frames/s", "x cg", "HALT agree", "median ms: reach / empty / changed");
  std::vector<std::string> names = {"cellguard"};
  names.insert(names.end(), std::begin(kBaselines), std::end(kBaselines));
  for (const std::string& name : names) {
    SetRecord all;
    all.frame_ms = pooled(name);
    all.cpu_ms = pooled(name, true);
    if (all.frame_ms.empty()) continue;
    int checked = 0, bad = 0;
    std::string sets;
    for (const char* set : kSets) {
      const SetRecord* r = find(name, set);
      sets += (sets.empty() ? "" : " / ") + (r ? ms(median(r->frame_ms)) : std::string("-"));
      checked += r ? r->checked : 0;
      bad += r ? r->mismatches : 0;
    }
    row(out, name, all, cg,
        name == "cellguard" ? "reference"
                            : std::to_string(checked - bad) + "/" + std::to_string(checked),
        sets);
  }
  std::fprintf(out, "scaling: cellguard on the reach set (x cg: over cellguard's median above)\n");
  for (const char* scale : kScales) {
    const std::string set = std::string("reach@") + scale;
    const SetRecord* r = find("cellguard@" + std::string(scale), set);
    if (!r) continue;
    const auto& k = frameSet(set).setup.camera.intrinsics;
    row(out, std::to_string(k.width) + "x" + std::to_string(k.height) + " (" + scale + " per axis)",
        *r, cg, "-", "");
  }
  if (const SetRecord* r = find("cellguard", "reach")) row(out, "512x424 (full)", *r, cg, "-", "");
  for (const int n : kCameraCounts) {
    const SetRecord* r = find("cellguard_x" + std::to_string(n), "reach");
    if (!r) continue;
    row(out, std::to_string(n) + (n == 1 ? " camera" : " cameras") + ", ms per cycle", *r, cg, "-",
        "per frame " + ms(median(r->frame_ms) / n) + " ms");
  }
}

nlohmann::json Report::pipelineJson(const std::string& pipeline, double cellguard_median) const {
  const std::vector<double> all = pooled(pipeline);
  nlohmann::json j = {{"median_ms", median(all)},
                      {"p99_ms", percentile(all, 0.99)},
                      {"cpu_median_ms", median(pooled(pipeline, true))},
                      {"fps", median(all) > 0 ? 1000.0 / median(all) : 0.0},
                      {"frames", all.size()}};
  if (pipeline != "cellguard") {
    j["ratio"] = cellguard_median > 0 ? median(all) / cellguard_median : 0;
    const double cg_cpu = median(pooled("cellguard", true));
    j["cpu_ratio"] = cg_cpu > 0 ? median(pooled(pipeline, true)) / cg_cpu : 0;
  }
  int checked = 0, bad = 0;
  std::map<std::string, std::vector<double>> steps, sizes;
  for (const char* set : kSets) {
    const SetRecord* r = find(pipeline, set);
    if (!r) continue;
    j["sets"][set] = {{"median_ms", median(r->frame_ms)},
                      {"cpu_median_ms", median(r->cpu_ms)},
                      {"p99_ms", percentile(r->frame_ms, 0.99)},
                      {"frames", r->frame_ms.size()},
                      {"halt_frames", r->stops},
                      {"frames_checked", r->checked},
                      {"mismatches", r->mismatches}};
    checked += r->checked;
    bad += r->mismatches;
    for (const auto& [name, v] : r->steps_us)
      steps[name].insert(steps[name].end(), v.begin(), v.end());
    for (const auto& [name, v] : r->sizes)
      sizes[name].insert(sizes[name].end(), v.begin(), v.end());
  }
  for (const auto& [name, v] : steps) j["steps"][name] = stats(v, "us");
  for (const auto& [name, v] : sizes) j["per_frame_median"][name] = median(v);
  j["frames_checked"] = checked;
  j["mismatches"] = bad;
  return j;
}

nlohmann::json Report::scalingJson() const {
  nlohmann::json j;
  j["resolution"] = nlohmann::json::array();
  for (const std::string scale : {"1/4", "1/2", "1"}) {
    const std::string set = scale == "1" ? "reach" : "reach@" + scale;
    const SetRecord* r = find(scale == "1" ? "cellguard" : "cellguard@" + scale, set);
    if (!r) continue;
    const auto& k = frameSet(set).setup.camera.intrinsics;
    nlohmann::json e = stats(r->frame_ms, "ms");
    e["scale_per_axis"] = scale;
    e["width"] = k.width;
    e["height"] = k.height;
    j["resolution"].push_back(e);
  }
  j["cameras"] = nlohmann::json::array();
  for (const int n : kCameraCounts) {
    const SetRecord* r = find("cellguard_x" + std::to_string(n), "reach");
    if (!r) continue;
    nlohmann::json e = stats(r->frame_ms, "ms_per_cycle");
    e["cameras"] = n;
    e["median_ms_per_frame"] = median(r->frame_ms) / n;
    j["cameras"].push_back(e);
  }
  j["cameras_mode"] =
      "N monitors (one per camera, each with its own background and state), run one after the "
      "other on one thread; each cycle gives every monitor one frame of the reach set";
  return j;
}

nlohmann::json Report::json() const {
  nlohmann::json j;
  const double cg = median(pooled("cellguard"));
  j["cellguard"] = pipelineJson("cellguard", cg);
  for (const char* b : kBaselines)
    if (!pooled(b).empty()) j["baselines"][b] = pipelineJson(b, cg);
  j["scaling"] = scalingJson();
  if (const SetRecord* r = find("cellguard_fused2", "reach")) {
    nlohmann::json f = {{"median_ms", median(r->frame_ms)},
                        {"p99_ms", percentile(r->frame_ms, 0.99)},
                        {"cpu_median_ms", median(r->cpu_ms)},
                        {"frames", r->frame_ms.size()},
                        {"halt_frames", r->stops},
                        {"mode",
                         "one monitor fusing the two cameras of the two-camera engine cell; each "
                         "cycle gives it both cameras' 512x424 frames of one moment of the reach "
                         "set"}};
    for (const auto& [name, v] : r->steps_us) f["steps"][name] = stats(v, "us");
    j["fused_2cam"] = f;
  }
  j["mismatches"] = mismatches();
  for (const FrameSet& s : benchData().sets) {
    int stop = 0, truth = 0, missed = 0;
    for (size_t k = 0; k < s.frames.size(); ++k) {
      const bool halts = referenceDecisions(s)[k].stop, danger = s.frames[k].person_in_danger;
      stop += halts ? 1 : 0;
      truth += danger ? 1 : 0;
      missed += danger && !halts ? 1 : 0;
    }
    j["frame_sets"][s.name] = {{"description", s.description},
                               {"frames", s.frames.size()},
                               {"cellguard_halt_frames", stop},
                               {"truth_person_in_danger_frames", truth},
                               {"cellguard_runs_while_truth_in_danger", missed}};
  }
  return j;
}

}  // namespace cellguard::bench
