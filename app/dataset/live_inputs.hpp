#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "perception/safety_state.hpp"

namespace cellguard::dataset {

/// Something a live run gave the monitor between frames: a watchdog tick or a command (an
/// external STOP from a PLC or a robot link, a command from another input). A live recording
/// lists them in live_inputs.csv so that `cellguard process` gives the monitor exactly the same
/// calls in the same order, and so reproduces every live decision.
struct LiveInput {
  /// kFault: a fault event the live loop logged (a camera lost or back); its message is
  /// command.source.
  enum class Kind { kTick, kCommand, kFault };
  Kind kind = Kind::kTick;
  /// Index of the last frame the monitor had processed before this input; -1: none yet.
  std::int64_t after_frame = -1;
  double time = 0.0;            ///< monitor clock [s]: tick(time) or command(command, time)
  perception::Command command;  ///< kCommand only
};

/// live_inputs.csv: `after_frame,time,kind,source` with kind tick, stop, resume, confirm or
/// fault and the command's source or the fault's message (commas replaced by ';'). Flushed on every
/// row. Throws std::runtime_error naming the file when it cannot be written.
class LiveInputWriter {
 public:
  explicit LiveInputWriter(const std::filesystem::path& path);
  ~LiveInputWriter();
  LiveInputWriter(const LiveInputWriter&) = delete;
  LiveInputWriter& operator=(const LiveInputWriter&) = delete;

  void write(const LiveInput& input);
  void flush();

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

/// Reads live_inputs.csv. Throws InputError naming the file and line for a bad row, or rows
/// whose after_frame goes backwards.
std::vector<LiveInput> readLiveInputs(const std::filesystem::path& path);

}  // namespace cellguard::dataset
