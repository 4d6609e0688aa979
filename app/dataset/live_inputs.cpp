#include "app/dataset/live_inputs.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "app/dataset/csv.hpp"
#include "app/dataset/dataset_reader.hpp"
#include "app/dataset/dataset_writer.hpp"

namespace cellguard::dataset {

namespace {

constexpr const char* kHeader = "after_frame,time,kind,source";

bool parseKind(const std::string& text, LiveInput& input) {
  using perception::CommandKind;
  if (text == "tick" || text == "fault") {
    input.kind = text == "tick" ? LiveInput::Kind::kTick : LiveInput::Kind::kFault;
    return true;
  }
  input.kind = LiveInput::Kind::kCommand;
  for (CommandKind k : {CommandKind::kStop, CommandKind::kResume, CommandKind::kConfirm}) {
    if (text == perception::toString(k)) {
      input.command.kind = k;
      return true;
    }
  }
  return false;
}

bool parseAfter(const std::string& text, std::int64_t& after) {
  if (text == "-1") {
    after = -1;
    return true;
  }
  std::uint64_t v = 0;
  if (!toIndex(text, v) || v > static_cast<std::uint64_t>(INT64_MAX)) return false;
  after = static_cast<std::int64_t>(v);
  return true;
}

}  // namespace

LiveInputWriter::LiveInputWriter(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  checkWritten(file_ != nullptr, path);
  std::fprintf(file_, "%s\n", kHeader);
  std::fflush(file_);
}

LiveInputWriter::~LiveInputWriter() {
  if (file_) std::fclose(file_);
}

void LiveInputWriter::write(const LiveInput& in) {
  std::string source;
  const char* kind = "tick";
  if (in.kind != LiveInput::Kind::kTick) {
    kind = in.kind == LiveInput::Kind::kFault ? "fault" : perception::toString(in.command.kind);
    source = in.command.source;
    std::replace(source.begin(), source.end(), ',', ';');
    std::replace(source.begin(), source.end(), '\n', ' ');
  }
  const int n = std::fprintf(file_, "%lld,%.6f,%s,%s\n", static_cast<long long>(in.after_frame),
                             in.time, kind, source.c_str());
  if (n < 0 || std::fflush(file_) != 0) throw std::runtime_error(path_.string() + ": write failed");
}

void LiveInputWriter::flush() { std::fflush(file_); }

std::vector<LiveInput> readLiveInputs(const std::filesystem::path& path) {
  std::vector<LiveInput> out;
  for (const auto& [line, text] : csvRows(path, kHeader)) {
    const std::vector<std::string> f = splitCsv(text);
    LiveInput in;
    if (f.size() != 4 || !parseAfter(f[0], in.after_frame) || !toDouble(f[1], in.time) ||
        !parseKind(f[2], in)) {
      throw InputError(where(path, line) + "expected after_frame,time,kind,source with kind " +
                       "tick, stop, resume, confirm or fault; got '" + text + "'");
    }
    if (!out.empty() && in.after_frame < out.back().after_frame) {
      throw InputError(where(path, line) + "after_frame goes backwards");
    }
    in.command.source = f[3];
    out.push_back(std::move(in));
  }
  return out;
}

}  // namespace cellguard::dataset
