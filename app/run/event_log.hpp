#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "perception/safety_state.hpp"

namespace cellguard::run {

/// What an event-log line records.
enum class EventKind {
  kHalt,            ///< a transition into HALT
  kConfirmRequest,  ///< a transition into WAIT_CONFIRM (still regions meet Z_d)
  kConfirm,         ///< ENABLE+CONFIRM accepted
  kResume,          ///< ENABLE+GO: back to RUN
  kStop,            ///< STOP
  kButton,          ///< a virtual button press
  kRefusal,         ///< a command refused (danger zone not clear)
  kFault,           ///< the monitor's FAULT, or a bad input frame skipped with --keep-going
  kTransition,      ///< any other transition
};
const char* toString(EventKind kind);

/// The kind of a monitor event.
EventKind classify(const perception::Event& event);

/// events.jsonl: one JSON object per line ({"frame", "time", "kind", "from", "state", "reason",
/// "detail"}), flushed to the OS after every line, so that each event is on disk before the
/// next frame is processed (nothing is lost).
class EventLog {
 public:
  /// Creates (truncates) the file. Throws std::runtime_error naming it when it cannot.
  explicit EventLog(const std::filesystem::path& path);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  /// Writes one monitor event; returns its kind.
  EventKind write(const perception::Event& event);
  /// Writes an input fault (a frame skipped or a timeline problem) in state `state`.
  void writeFault(std::uint64_t frame, double time, perception::SafetyState state,
                  const std::string& message);
  int lines() const { return lines_; }

 private:
  void line(const std::string& json);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  int lines_ = 0;
};

}  // namespace cellguard::run
