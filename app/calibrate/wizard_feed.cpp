#include "app/calibrate/wizard_feed.hpp"

#include <stdexcept>

#include "app/live/factory.hpp"

namespace cellguard::app::calibrate {
namespace {

// Sources that carry the cell's cameras in its order (a recording, a simulation), rather than
// being one camera.
bool carriesCellCameras(const std::string& source) {
  return source.rfind("sim:", 0) == 0 || source.rfind("replay:", 0) == 0;
}

// The cell as a device source of camera k sees it: that camera first.
config::CellConfig cellOfCamera(const config::CellConfig& cell, int k) {
  config::CellConfig c = cell;
  c.cameras = {cell.cameras.at(static_cast<size_t>(k))};
  return c;
}

}  // namespace

WizardFeed::WizardFeed(const std::string& source, const std::vector<std::string>& robots,
                       const config::CellConfig& cell, int camera)
    : source_(live::makeSource(
          source, carriesCellCameras(source) ? cell : cellOfCamera(cell, camera), clock_)),
      slot_(carriesCellCameras(source) ? camera : 0),
      links_(live::makeLinks(robots, cell, clock_)) {
  if (slot_ >= source_->cameraCount()) {
    throw std::runtime_error(source + " delivers " + std::to_string(source_->cameraCount()) +
                             " camera(s), not camera " + std::to_string(camera + 1) + " ('" +
                             cell.cameras.at(static_cast<size_t>(camera)).name +
                             "') of the cell: give a source of that camera");
  }
  for (auto& l : links_) {
    if (l->providesJoints()) reader_ = l.get();
  }
}

WizardFeed::~WizardFeed() { close(); }

live::SourceStatus WizardFeed::next(perception::DepthFrame& frame) {
  readings_.clear();
  live::SourceStatus st = source_->next(clock_.now() + 1.0, frame, readings_);
  if (st == live::SourceStatus::kFrame && slot_ > 0) {
    frame = source_->moreFrames().at(static_cast<size_t>(slot_ - 1));
  }
  // A set without this camera's frame (dropped) is nothing for the wizard.
  if (st == live::SourceStatus::kFrame && frame.depth_mm.empty()) st = live::SourceStatus::kTimeout;
  if (!reader_ && !readings_.empty()) latest_ = readings_.back();
  if (reader_) {
    const std::vector<perception::RobotState> r = reader_->poll().joints;
    if (!r.empty()) {
      latest_ = r.back();
      source_->followRobot(r);
    }
  }
  return st;
}

const std::vector<std::uint16_t>& WizardFeed::amplitude() const {
  static const std::vector<std::uint16_t> none;
  return source_->amplitudeCamera() == slot_ ? source_->amplitude() : none;
}

std::string WizardFeed::amplitudeProblem() const {
  const std::string name = source_->health().name;
  if (source_->amplitudeCamera() != slot_ && !source_->amplitude().empty()) {
    return name + " delivers the amplitude (IR) image of its camera " +
           std::to_string(source_->amplitudeCamera() + 1) + " only, not of camera " +
           std::to_string(slot_ + 1) + " (a sim scenario's calibration.camera names it)";
  }
  return name + " delivers no amplitude (IR) image to find the board in";
}

void WizardFeed::close() {
  for (auto& l : links_) l->close();
  links_.clear();
  reader_ = nullptr;
}

}  // namespace cellguard::app::calibrate
