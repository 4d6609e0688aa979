#include "app/live/replay_source.hpp"

#include <algorithm>
#include <iostream>

#include "app/live/paced_wait.hpp"
#include "app/run/process_dataset.hpp"

namespace cellguard::live {

ReplaySource::ReplaySource(const std::filesystem::path& dataset, const config::CellConfig& cell,
                           bool paced, const MonitorClock& clock)
    : paced_(paced), clock_(clock), name_("replay:" + dataset.string() + (paced ? "" : "@max")) {
  dataset::ListOptions list;
  list.rate_hz = cell.cameras.at(0).rate_hz;
  listing_ = dataset::listDataset(dataset, list);
  const auto& own = cell.cameras.front().intrinsics;
  if (!listing_.info || listing_.info->cameras.empty()) {
    config::DatasetCamera plain;
    plain.name = cell.cameras.front().name;
    plain.width = own.width;
    plain.height = own.height;
    cameras_.push_back(plain);
  } else {
    cameras_ = listing_.info->cameras;
    cameras_.resize(std::min(cameras_.size(), cell.cameras.size()));
  }
  for (size_t k = 0; k < cameras_.size(); ++k) {
    const config::DatasetCamera& c = cameras_[k];
    const auto& in = cell.cameras[k].intrinsics;
    if (c.width != in.width || c.height != in.height) {
      throw dataset::InputError((dataset / "dataset.yaml").string() + ": camera " + c.name +
                                " is " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                                ", the cell's camera " + std::to_string(in.width) + "x" +
                                std::to_string(in.height));
    }
  }
  for (const auto& issue : listing_.issues) std::cerr << name_ << ": " << issue.message << "\n";
}

bool ReplaySource::robotObeys() const {
  return !(listing_.info && listing_.info->mode == "open_loop");
}

SourceStatus ReplaySource::next(double deadline, perception::DepthFrame& frame,
                                std::vector<perception::RobotState>& joints) {
  while (next_frame_ < listing_.frames.size()) {
    const dataset::FrameRef& ref = listing_.frames[next_frame_];
    if (!started_) {
      started_ = true;
      offset_ = paced_ ? clock_.now() - ref.timestamp : 0.0;
    }
    const double due = ref.timestamp + offset_;
    if (paced_ && due > deadline) {
      sleepUntil(clock_, deadline);
      return SourceStatus::kTimeout;
    }
    if (paced_) sleepUntil(clock_, due);
    ++next_frame_;
    for (; next_joint_ < listing_.joints.size() &&
           listing_.joints[next_joint_].timestamp <= ref.timestamp;
         ++next_joint_) {
      perception::RobotState j = listing_.joints[next_joint_];
      j.timestamp += offset_;
      joints.push_back(j);
    }
    if (!listing_.has_joints) {
      joints.push_back({due, run::kUprightJoints, 0.0, "", true});
    }
    try {
      if (cameras_.size() > 1) {
        dataset::FrameRef only = ref;
        only.more.resize(cameras_.size() - 1);
        more_ = dataset::readFrameSet(only, cameras_);
        frame = std::move(more_.front());
        more_.erase(more_.begin());
      } else {
        frame = dataset::readFrame(ref, cameras_[0].width, cameras_[0].height);
      }
    } catch (const dataset::InputError& e) {
      detail_ = std::string("skipped a frame: ") + e.what();
      std::cerr << name_ << ": " << detail_ << "\n";
      continue;
    }
    // Each camera keeps its recorded offset from the set's time.
    for (perception::DepthFrame& m : more_) m.timestamp += due - ref.timestamp;
    frame.timestamp = due;
    last_message_ = due;
    rate_.add(clock_.now());
    return SourceStatus::kFrame;
  }
  return SourceStatus::kEnd;
}

LinkHealth ReplaySource::health() const {
  LinkHealth h;
  h.name = name_;
  h.connected = next_frame_ < listing_.frames.size();
  h.detail = detail_;
  h.rate_hz = rate_.rate(clock_.now());
  h.last_message = last_message_;
  return h;
}

}  // namespace cellguard::live
