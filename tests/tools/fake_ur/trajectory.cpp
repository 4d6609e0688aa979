#include "tests/tools/fake_ur/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cellguard::fake_ur {

namespace {

bool parseRow(const std::string& line, double& t, std::array<double, 6>& q) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(item);
  if (f.size() < 8) return false;
  for (std::size_t i = 0; i < 7; ++i) {
    char* end = nullptr;
    const double v = std::strtod(f[i].c_str(), &end);
    if (f[i].empty() || end != f[i].c_str() + f[i].size() || !std::isfinite(v)) return false;
    if (i == 0)
      t = v;
    else
      q[i - 1] = v;
  }
  return true;
}

}  // namespace

Trajectory Trajectory::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind("timestamp,q1,q2,q3,q4,q5,q6", 0) != 0) {
    throw std::runtime_error(path + ":1: header '" + line + "', expected timestamp,q1,...,q6,...");
  }
  Trajectory traj;
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    Row r{};
    if (!parseRow(line, r.t, r.q) || (!traj.rows_.empty() && !(r.t > traj.rows_.back().t))) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": bad row '" + line + "'");
    }
    traj.rows_.push_back(r);
  }
  if (traj.rows_.empty()) throw std::runtime_error(path + ": no rows");
  return traj;
}

std::size_t Trajectory::segment(double t) const {
  const auto it = std::upper_bound(rows_.begin(), rows_.end(), t,
                                   [](double v, const Row& r) { return v < r.t; });
  const auto i = static_cast<std::size_t>(it - rows_.begin());
  return i == 0 ? 0 : i - 1;
}

std::array<double, 6> Trajectory::at(double t) const {
  if (t <= startTime()) return rows_.front().q;
  if (t >= endTime()) return rows_.back().q;
  const std::size_t i = segment(t);
  const Row& a = rows_[i];
  const Row& b = rows_[i + 1];
  const double w = (t - a.t) / (b.t - a.t);
  std::array<double, 6> q{};
  for (std::size_t j = 0; j < 6; ++j) q[j] = a.q[j] + w * (b.q[j] - a.q[j]);
  return q;
}

std::array<double, 6> Trajectory::velocityAt(double t) const {
  std::array<double, 6> v{};
  if (t < startTime() || t >= endTime()) return v;
  const std::size_t i = segment(t);
  const Row& a = rows_[i];
  const Row& b = rows_[i + 1];
  for (std::size_t j = 0; j < 6; ++j) v[j] = (b.q[j] - a.q[j]) / (b.t - a.t);
  return v;
}

}  // namespace cellguard::fake_ur
