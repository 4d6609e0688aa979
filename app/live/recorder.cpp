#include "app/live/recorder.hpp"

namespace cellguard::live {

Recorder::Recorder(const std::filesystem::path& dir, const config::CellConfig& cell,
                   std::string name, bool robot_obeys)
    : dir_(dir),
      camera_(cell.cameras.at(0)),
      writer_(dir, cell, camera_),
      inputs_(dir / "live_inputs.csv"),
      name_(std::move(name)),
      robot_obeys_(robot_obeys) {}

Recorder::~Recorder() = default;

void Recorder::frame(const perception::DepthFrame& frame) {
  writer_.writeFrame(frame);
  writer_.flush();
}

void Recorder::joint(const perception::RobotState& reading) { writer_.writeJoint(reading); }

void Recorder::input(const dataset::LiveInput& input) { inputs_.write(input); }

void Recorder::finish(double duration) {
  if (finished_) return;
  finished_ = true;
  config::DatasetInfo info;
  info.name = name_;
  info.duration = duration;
  info.mode = robot_obeys_ ? "live" : "open_loop";
  writer_.finish(info);
}

}  // namespace cellguard::live
