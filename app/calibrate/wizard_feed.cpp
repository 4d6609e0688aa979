#include "app/calibrate/wizard_feed.hpp"

#include "app/live/factory.hpp"

namespace cellguard::app::calibrate {

WizardFeed::WizardFeed(const std::string& source, const std::vector<std::string>& robots,
                       const config::CellConfig& cell)
    : source_(live::makeSource(source, cell, clock_)),
      links_(live::makeLinks(robots, cell, clock_)) {
  for (auto& l : links_) {
    if (l->providesJoints()) reader_ = l.get();
  }
}

WizardFeed::~WizardFeed() { close(); }

live::SourceStatus WizardFeed::next(perception::DepthFrame& frame) {
  readings_.clear();
  const live::SourceStatus st = source_->next(clock_.now() + 1.0, frame, readings_);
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

void WizardFeed::close() {
  for (auto& l : links_) l->close();
  links_.clear();
  reader_ = nullptr;
}

}  // namespace cellguard::app::calibrate
