#include <stdexcept>

#include "app/ui/projector/window_output.hpp"

// Built without GLFW: the window output says so when opened.
namespace cellguard::ui::projector {
namespace {

class NoWindow : public ProjectorOutput {
 public:
  void open() override {
    throw std::runtime_error(
        "this cellguard was built without GLFW (Debian libglfw3-dev): no projector window; "
        "use --projector png:DIR");
  }
  bool show(const cv::Mat&, const UiFrame&, std::string&) override { return false; }
};

}  // namespace

bool haveWindowOutput() { return false; }

std::unique_ptr<ProjectorOutput> makeWindowOutput(const std::string&, int, int) {
  return std::make_unique<NoWindow>();
}

}  // namespace cellguard::ui::projector
