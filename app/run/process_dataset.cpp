#include "app/run/process_dataset.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "app/dataset/live_inputs.hpp"
#include "config/cell_config.hpp"
#include "config/separation_check.hpp"

namespace cellguard::run {
namespace fs = std::filesystem;
using dataset::InputError;

namespace {

struct Loaded {
  dataset::DatasetListing listing;
  config::CellConfig cell;
  /// A live recording's ticks and commands (live_inputs.csv); absent for other datasets.
  std::optional<std::vector<dataset::LiveInput>> live_inputs;
};

void loadLiveInputs(Loaded& l) {
  const fs::path file = l.listing.dir / "live_inputs.csv";
  if (fs::exists(file)) l.live_inputs = dataset::readLiveInputs(file);
}

Loaded load(const fs::path& dir, ProcessOptions& o) {
  Loaded l;
  if (o.config) {
    l.cell = config::loadCellConfig(*o.config, o.sets);
    config::requireSizedZone(l.cell, o.allow_undersized);
    o.list.rate_hz = l.cell.cameras.at(0).rate_hz;
    l.listing = dataset::listDataset(dir, o.list);
    loadLiveInputs(l);
    return l;
  }
  l.listing = dataset::listDataset(dir, o.list);
  if (!l.listing.info) {
    throw InputError(dir.string() +
                     ": a folder without dataset.yaml needs --config CELL.yaml "
                     "(the camera's intrinsics and pose)");
  }
  l.cell = config::loadCellConfig(l.listing.cell_file, o.sets);
  config::requireSizedZone(l.cell, o.allow_undersized);
  loadLiveInputs(l);
  return l;
}

void checkCamera(const Loaded& l) {
  if (!l.listing.info) return;
  const fs::path yaml = l.listing.dir / "dataset.yaml";
  const auto& recorded = l.listing.info->cameras;
  if (l.cell.cameras.size() > recorded.size()) {
    throw InputError(yaml.string() + ": " + std::to_string(recorded.size()) +
                     " camera(s) recorded, the cell has " + std::to_string(l.cell.cameras.size()) +
                     "; give a cell of these cameras");
  }
  for (size_t k = 0; k < l.cell.cameras.size(); ++k) {
    const auto& in = l.cell.cameras[k].intrinsics;
    const config::DatasetCamera& c = recorded[k];
    if (c.width != in.width || c.height != in.height) {
      throw InputError(yaml.string() + ": camera " + c.name + " is " + std::to_string(c.width) +
                       "x" + std::to_string(c.height) + ", the cell's camera " +
                       std::to_string(in.width) + "x" + std::to_string(in.height));
    }
  }
}

/// The frame loop state: where we are in the joint stream and the pending issues. A live
/// recording replays the recorded ticks and commands after the frame they followed; other
/// datasets get a watchdog tick for every frame period missing between two frames.
class Replay {
 public:
  Replay(const Loaded& l, const ProcessOptions& o, Runner& runner)
      : l_(l), o_(o), runner_(runner), period_(1.0 / l.cell.cameras[0].rate_hz) {
    if (!o.robot_joints && !l.listing.has_joints) static_q_ = kUprightJoints;
    if (o.robot_joints) static_q_ = *o.robot_joints;
  }

  void run() {
    const auto& issues = l_.listing.issues;
    if (!o_.keep_going && !issues.empty()) throw InputError(issues.front().message);
    liveInputs(-1);
    for (const dataset::FrameRef& ref : l_.listing.frames) {
      while (issue_ < issues.size() && issues[issue_].time <= ref.timestamp) {
        runner_.fault(issues[issue_].frame, issues[issue_].time, issues[issue_].message);
        ++issue_;
      }
      frame(ref);
      liveInputs(static_cast<std::int64_t>(ref.index));
    }
    for (; issue_ < issues.size(); ++issue_) {
      runner_.fault(issues[issue_].frame, issues[issue_].time, issues[issue_].message);
    }
    liveInputs(std::numeric_limits<std::int64_t>::max());
  }

 private:
  void feedJoints(double t) {
    const auto& joints = l_.listing.joints;
    while (joint_ < joints.size() && joints[joint_].timestamp <= t) {
      runner_.addJoint(joints[joint_]);
      latest_ = joints[joint_++];
    }
  }

  /// The recorded inputs that followed frame `after` (-1: before the first frame).
  void liveInputs(std::int64_t after) {
    if (!l_.live_inputs) return;
    const auto& inputs = *l_.live_inputs;
    for (; input_ < inputs.size() && inputs[input_].after_frame <= after; ++input_) {
      const dataset::LiveInput& in = inputs[input_];
      if (in.kind == dataset::LiveInput::Kind::kTick) {
        runner_.tick(in.time);
      } else if (in.kind == dataset::LiveInput::Kind::kFault) {
        runner_.fault(in.after_frame < 0 ? 0 : static_cast<std::uint64_t>(in.after_frame), in.time,
                      in.command.source);
      } else {
        runner_.command(in.command, in.time);
      }
    }
  }

  void watchdog(double t) {
    if (!has_prev_ || l_.live_inputs) return;
    for (double now = prev_t_ + 1.5 * period_; now < t; now += period_) runner_.tick(now);
  }

  void bad(const dataset::FrameRef& ref, const std::string& message) {
    if (!o_.keep_going) throw InputError(message);
    runner_.skip(ref.index, ref.timestamp, message);
  }

  void frame(const dataset::FrameRef& ref) {
    watchdog(ref.timestamp);
    has_prev_ = true;
    prev_t_ = ref.timestamp;
    if (static_q_) {
      latest_ = {ref.timestamp, *static_q_, 0.0, "", true};
    } else {
      feedJoints(ref.timestamp);
      const auto& joints = l_.listing.joints;
      const double tolerance = std::max(0.1, 3 * period_);
      // A live recording's joints stop when the robot link is lost; the monitor halts on the
      // stale pose then, as it did live.
      const bool ended = joints.empty() || ref.timestamp > joints.back().timestamp + tolerance;
      if (ended && !l_.live_inputs) {
        return bad(ref, (l_.listing.dir / "joints.csv").string() + ": ends at t = " +
                            std::to_string(joints.empty() ? 0.0 : joints.back().timestamp) +
                            " s, before frame " + std::to_string(ref.index) +
                            " at t = " + std::to_string(ref.timestamp) + " s");
      }
    }
    try {
      if (l_.cell.cameras.size() > 1) {
        // Every camera of the cell; a dataset with more cameras than the cell gives the first.
        std::vector<config::DatasetCamera> cameras = l_.listing.info->cameras;
        cameras.resize(l_.cell.cameras.size());
        dataset::FrameRef only = ref;
        only.more.resize(cameras.size() - 1);
        runner_.process(dataset::readFrameSet(only, cameras), latest_);
      } else {
        const auto& in = l_.cell.cameras[0].intrinsics;
        runner_.process(dataset::readFrame(ref, in.width, in.height), latest_);
      }
    } catch (const InputError& e) {
      return bad(ref, e.what());
    }
  }

  const Loaded& l_;
  const ProcessOptions& o_;
  Runner& runner_;
  double period_;
  std::optional<geometry::JointVector> static_q_;
  size_t joint_ = 0;
  size_t issue_ = 0;
  size_t input_ = 0;
  perception::RobotState latest_;
  bool has_prev_ = false;
  double prev_t_ = 0.0;
};

std::vector<TruthSample> truthOf(const dataset::DatasetListing& l) {
  std::vector<TruthSample> out;
  for (const auto& t : l.truth) {
    out.push_back(
        {t.frame, t.timestamp, t.person_in_danger, t.danger_overlap_cells > 0, !t.fault.empty()});
  }
  return out;
}

}  // namespace

RunSummary processDataset(const fs::path& dir, ProcessOptions o) {
  const Loaded l = load(dir, o);
  checkCamera(l);
  std::optional<perception::BackgroundModel> background;
  if (o.background) {
    background = perception::BackgroundModel::load(
        *o.background, geometry::WorkspaceGrid(l.cell.workspace.grid),
        l.cell.workspace.table_height, l.cell.workspace.max_height,
        perception::backgroundIdentity(config::monitorSetup(l.cell)));
  }
  if (o.runner.name.empty())
    o.runner.name = l.listing.info ? l.listing.info->name : dir.filename().string();
  o.runner.source = dir.string();
  // An open-loop recording's robot did not obey any monitor: its joints alone say when it moved.
  o.runner.robot_obeys = !(l.listing.info && l.listing.info->mode == "open_loop");
  Runner runner(l.cell, std::move(background), o.runner);
  Replay(l, o, runner).run();
  return runner.finish(truthOf(l.listing));
}

}  // namespace cellguard::run
