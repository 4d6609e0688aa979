// The background stage: learning I_S at start-up from a still, stable scene; checking a loaded
// background against what the camera sees; writing accepted changes.

#include <cmath>
#include <string>

#include "perception/camera_stage.hpp"
#include "perception/monitor_stages.hpp"

namespace cellguard::perception {

ModelStage::ModelStage(const MonitorSetup& setup, const geometry::WorkspaceGrid& grid,
                       std::optional<BackgroundModel> loaded)
    : setup_(setup),
      grid_(grid),
      builder_(grid.size(), setup.monitor.background, setup.table_height),
      model_(std::move(loaded)),
      loaded_unchecked_(model_.has_value()) {}

std::optional<geometry::Mask> ModelStage::learn(const HeightRaster& current, bool robot_moved,
                                                std::uint64_t frame, double t,
                                                const SafetyStateMachine& machine, FrameResult& r) {
  // Learning trusts only a still robot and a scene that holds still: anything else would be
  // learnt as the empty cell. Each reason to start again is announced once.
  auto restart = [&](const std::string& why) {
    builder_.reset();
    if (why != waiting_)
      machine.note(Reason::kLearning, frame, t, "learning waits: " + why, r.events);
    waiting_ = why;
  };
  if (robot_moved) {
    restart("the robot's joints are moving");
    return std::nullopt;
  }
  builder_.add(current.height, current.hidden);
  if (!builder_.complete()) return std::nullopt;
  std::vector<std::uint8_t> unstable =
      builder_.unstable(static_cast<float>(setup_.detection.change_threshold));
  std::vector<std::uint8_t> scratch;
  const int square =
      static_cast<int>(std::lround(setup_.detection.min_change_width / grid_.cellSize()));
  const int moving = keepWideChanges(unstable, grid_.width(), grid_.height(), square, scratch);
  if (moving >= setup_.detection.min_cluster_size) {
    restart(std::to_string(moving) + " cells changed height while learning (something moved)");
    return std::nullopt;
  }
  model_ = BackgroundModel::fromHeights(grid_, setup_.table_height, setup_.max_height,
                                        builder_.heights(), builder_.observed());
  machine.note(Reason::kLearning, frame, t,
               "background learnt from " + std::to_string(builder_.frames()) + " frames", r.events);
  geometry::Mask rest(grid_.width(), grid_.height());
  rest.data() = builder_.robotHidden();
  if (!rest.any()) return std::nullopt;
  return rest.dilated(setup_.zones.robot_margin / grid_.cellSize());
}

bool ModelStage::loadedMismatch(const ChangeClusters& clusters, const RobotStage& robot,
                                std::string& detail) {
  if (!loaded_unchecked_) return false;
  loaded_unchecked_ = false;
  // Changes outside Z_r as large as the detection capability: the file is not this scene (or
  // the camera moved since it was saved). Taking the scene as the background instead could
  // learn a person into it.
  int outside = 0;
  for (const int c : clusters.cells) outside += robot.zones().robot.at(c) ? 0 : 1;
  if (outside < setup_.detection.min_cluster_size) return false;
  detail = std::to_string(outside) +
           " cells differ from the loaded background by more than the change threshold";
  return true;
}

void ModelStage::accept(const std::vector<int>& cells, const std::vector<float>& heights,
                        CameraStage& cameras) {
  if (cells.empty()) return;
  model_->acceptColumns(cells, heights);
  rendered_.clear();
  for (const int c : cells) rendered_.push_back(model_->heights()[static_cast<size_t>(c)]);
  cameras.updateBackground(cells, rendered_);
}

}  // namespace cellguard::perception
