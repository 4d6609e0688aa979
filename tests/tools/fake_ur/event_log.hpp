#pragma once

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace cellguard::fake_ur {

/// fake_ur's JSON-lines log: one object per line, flushed at once so a test can read it while
/// fake_ur runs. Every line has "t" (steady seconds since fake_ur started), "wall" (unix time,
/// µs resolution) and "kind"; the caller adds the rest.
class EventLog {
 public:
  /// Throws std::runtime_error when the file cannot be created.
  explicit EventLog(const std::string& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  double now() const;  ///< [s] steady time since start
  void write(const std::string& kind, nlohmann::json fields);

 private:
  std::FILE* file_ = nullptr;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace cellguard::fake_ur
