#include "tests/tools/fake_ur/event_log.hpp"

#include <cmath>
#include <stdexcept>

namespace cellguard::fake_ur {

EventLog::EventLog(const std::string& path)
    : file_(std::fopen(path.c_str(), "w")), start_(std::chrono::steady_clock::now()) {
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot create the log");
}

EventLog::~EventLog() {
  if (file_ != nullptr) std::fclose(file_);
}

double EventLog::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void EventLog::write(const std::string& kind, nlohmann::json fields) {
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(wall).count();
  fields["t"] = std::round(now() * 1e6) / 1e6;
  fields["wall"] = static_cast<double>(us) / 1e6;
  fields["kind"] = kind;
  const std::string line = fields.dump() + "\n";
  std::fwrite(line.data(), 1, line.size(), file_);
  std::fflush(file_);
}

}  // namespace cellguard::fake_ur
