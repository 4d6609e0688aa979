#include <GLFW/glfw3.h>

#include <cstdlib>
#include <stdexcept>

#include "app/ui/projector/window_output.hpp"

#ifndef GL_BGR
#define GL_BGR 0x80E0
#endif

namespace cellguard::ui::projector {
namespace {

std::string glfwProblem() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown GLFW error";
}

GLFWmonitor* findMonitor(const std::string& spec) {
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  std::string names;
  for (int i = 0; i < count; ++i) {
    const char* name = glfwGetMonitorName(monitors[i]);
    if (spec == std::to_string(i) || (name && spec == name)) return monitors[i];
    names += (i ? ", " : "") + std::to_string(i) + " " + (name ? name : "?");
  }
  throw std::runtime_error("no monitor '" + spec +
                           "' on this display; there are: " + (names.empty() ? "none" : names));
}

class WindowOutput : public ProjectorOutput {
 public:
  WindowOutput(std::string monitor, int width, int height)
      : monitor_(std::move(monitor)), width_(width), height_(height) {}
  ~WindowOutput() override { close(); }

  void open() override {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
      throw std::runtime_error("no display: DISPLAY is not set");
    if (!glfwInit()) throw std::runtime_error("cannot start GLFW: " + glfwProblem());
    initialised_ = true;
    glfwWindowHint(GLFW_AUTO_ICONIFY, GLFW_FALSE);  // stay up when another window has focus
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    GLFWmonitor* monitor = nullptr;
    int w = width_, h = height_;
    if (monitor_ != "window") {
      monitor = findMonitor(monitor_);
      const GLFWvidmode* mode = glfwGetVideoMode(monitor);
      w = mode->width;
      h = mode->height;
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
    }
    window_ = glfwCreateWindow(w, h, "cellguard projector", monitor, nullptr);
    if (!window_) throw std::runtime_error("cannot open the projector window: " + glfwProblem());
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);  // the sink's clock paces the frames; vsync may not exist
    glfwSetInputMode(window_, GLFW_CURSOR, GLFW_CURSOR_HIDDEN);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glClearColor(0, 0, 0, 1);
  }

  bool show(const cv::Mat& image, const UiFrame&, std::string& detail) override {
    if (!window_) return false;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, int(image.step / image.elemSize()));
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.cols, image.rows, 0, GL_BGR, GL_UNSIGNED_BYTE,
                 image.data);
    present();
    if (glGetError() != GL_NO_ERROR) {
      detail = "OpenGL error while drawing the projector image";
      return false;
    }
    return true;
  }

  void idle() override {
    // Redraw the last image: some compositors lose a full-screen window's content.
    if (window_) present();
  }

  bool closed() const override { return window_ && glfwWindowShouldClose(window_); }

  void close() override {
    if (window_) {
      glDeleteTextures(1, &texture_);
      glfwDestroyWindow(window_);
      window_ = nullptr;
    }
    if (initialised_) glfwTerminate();
    initialised_ = false;
  }

 private:
  void present() {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture_);
    // The image's first row at the top of the screen.
    glBegin(GL_QUADS);
    glTexCoord2f(0, 1), glVertex2f(-1, -1);
    glTexCoord2f(1, 1), glVertex2f(1, -1);
    glTexCoord2f(1, 0), glVertex2f(1, 1);
    glTexCoord2f(0, 0), glVertex2f(-1, 1);
    glEnd();
    glfwSwapBuffers(window_);
    glfwPollEvents();
  }

  std::string monitor_;
  int width_, height_;
  bool initialised_ = false;
  GLFWwindow* window_ = nullptr;
  GLuint texture_ = 0;
};

}  // namespace

bool haveWindowOutput() { return true; }

std::unique_ptr<ProjectorOutput> makeWindowOutput(const std::string& monitor, int width,
                                                  int height) {
  return std::make_unique<WindowOutput>(monitor, width, height);
}

}  // namespace cellguard::ui::projector
