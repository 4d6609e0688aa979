// The projector window for real: GLFW + OpenGL full screen on an Xvfb display, the screen read
// back with xwd and compared with the image the renderer made. Skips only when no X server can
// be started here (no Xvfb).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <thread>

#include "app/ui/projector/projector_calibration.hpp"
#include "app/ui/projector/projector_renderer.hpp"
#include "app/ui/projector/projector_sink.hpp"
#include "app/ui/projector/window_output.hpp"
#include "tests/support/data.hpp"
#include "tests/ui/projector/projector_fixture.hpp"

extern char** environ;

namespace cellguard::ui::projector {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string which(const std::string& program) {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"}) {
    const fs::path p = fs::path(dir) / program;
    if (fs::exists(p)) return p.string();
  }
  return "";
}

// An Xvfb server on a free display number, stopped (by its pid) when this goes away.
class Xvfb {
 public:
  Xvfb(int width, int height) {
    const std::string exe = which("Xvfb");
    if (exe.empty()) {
      problem_ = "Xvfb is not installed (Debian package xvfb)";
      return;
    }
    for (int n = 91; n < 120 && pid_ <= 0; ++n) {
      if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n)) ||
          fs::exists("/tmp/.X" + std::to_string(n) + "-lock"))
        continue;
      display_ = ":" + std::to_string(n);
      const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
      std::vector<std::string> args = {exe, display_, "-screen", "0", screen, "-nolisten", "tcp"};
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      pid_t pid = 0;
      if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) break;
      // Ready when its socket exists; a server that exits (display taken) tries the next number.
      const auto deadline = std::chrono::steady_clock::now() + 10s;
      while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) break;
        // The socket may be another server's that took the number first (another test run at
        // the same time): ours is the one that is still running a moment after it appeared.
        if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n))) {
          std::this_thread::sleep_for(200ms);
          if (waitpid(pid, &status, WNOHANG) == pid) break;
          pid_ = pid;
          break;
        }
        std::this_thread::sleep_for(50ms);
      }
      if (pid_ <= 0 && waitpid(pid, nullptr, WNOHANG) == 0) {
        kill(pid, SIGTERM);
        waitpid(pid, nullptr, 0);
      }
    }
    if (pid_ <= 0) problem_ = "Xvfb did not start on any display :91-:119";
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool running() const { return pid_ > 0; }
  const std::string& problem() const { return problem_; }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
  std::string problem_;
};

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

int shiftOf(std::uint32_t mask) {
  int s = 0;
  while (mask && !(mask & 1)) mask >>= 1, ++s;
  return s;
}

// A TrueColor XWD dump (xwd -root) as a BGR image; empty when it is not one.
cv::Mat readXwd(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (data.size() < 100) return {};
  auto field = [&](int i) { return be32(&data[size_t(i) * 4]); };
  const std::uint32_t header = field(0), width = field(4), height = field(5);
  const std::uint32_t byte_order = field(7), bpp = field(11), bpl = field(12);
  const std::uint32_t rmask = field(14), gmask = field(15), bmask = field(16), ncolors = field(19);
  const size_t start = header + size_t(ncolors) * 12;
  if (bpp != 32 || data.size() < start + size_t(bpl) * height) return {};
  cv::Mat img(int(height), int(width), CV_8UC3);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const unsigned char* p = &data[start + size_t(y) * bpl + size_t(x) * 4];
      const std::uint32_t v = byte_order == 0
                                  ? (std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 |
                                     std::uint32_t(p[1]) << 8 | p[0])
                                  : be32(p);
      img.at<cv::Vec3b>(int(y), int(x)) = cv::Vec3b(std::uint8_t((v & bmask) >> shiftOf(bmask)),
                                                    std::uint8_t((v & gmask) >> shiftOf(gmask)),
                                                    std::uint8_t((v & rmask) >> shiftOf(rmask)));
    }
  return img;
}

TEST(ProjectorWindow, FullScreenWindowUnderXvfbShowsTheRenderedImage) {
  if (!haveWindowOutput()) GTEST_SKIP() << "built without GLFW: no projector window to test";
  const calib::ProjectorResult cal = testing::syntheticProjector();
  Xvfb x(cal.intrinsics.width, cal.intrinsics.height);
  if (!x.running()) GTEST_SKIP() << "no X server can be started here: " << x.problem();
  const std::string xwd = which("xwd");
  ASSERT_FALSE(xwd.empty())
      << "xwd is missing (Debian package x11-apps; scripts/setup installs it)";
  setenv("DISPLAY", x.display().c_str(), 1);

  RenderOptions render;
  render.status_at = {0.0, 0.8};
  SinkOptions o;
  o.name = "projector:0";
  o.rate_hz = 30;
  ProjectorSink sink(cal, render,
                     makeWindowOutput("0", cal.intrinsics.width, cal.intrinsics.height), o);
  const auto frame = std::make_shared<UiFrame>(testing::knownFrame());
  sink.publish(frame);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (sink.shown() < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_GE(sink.shown(), 1u) << sink.health().detail;
  ASSERT_TRUE(sink.health().connected) << sink.health().detail;
  std::this_thread::sleep_for(300ms);  // a few more presents of the same image

  const fs::path shot =
      fs::temp_directory_path() / ("cellguard_projector_xwd_" + x.display().substr(1));
  const std::string cmd = xwd + " -root -silent -display " + x.display() + " -out " + shot.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const cv::Mat screen = readXwd(shot);
  sink.close();
  ASSERT_FALSE(screen.empty()) << "not a 32-bit TrueColor XWD: " << shot;
  const cv::Mat expected = ProjectorRenderer(cal, render).render(*frame);
  ASSERT_EQ(screen.size(), expected.size());
  cv::Mat diff;
  cv::absdiff(screen, expected, diff);
  int off = 0, lit = 0;
  for (int v = 0; v < diff.rows; ++v)
    for (int u = 0; u < diff.cols; ++u) {
      const cv::Vec3b d = diff.at<cv::Vec3b>(v, u);
      off += std::max({d[0], d[1], d[2]}) > 8;
      lit += expected.at<cv::Vec3b>(v, u) != cv::Vec3b(0, 0, 0);
    }
  EXPECT_GT(lit, 10000);
  EXPECT_LT(off, diff.rows * diff.cols / 1000) << "pixels of the screen that differ from the image";
  std::cout << "window: " << off << " of " << diff.total() << " screen pixels differ\n";
  fs::remove(shot);
}

// `cellguard monitor --projector 0`: the window on the display's first monitor, from the command
// line, shows the danger border while the simulated cell runs.
TEST(ProjectorWindow, MonitorCommandShowsTheUiFullScreen) {
  if (!haveWindowOutput()) GTEST_SKIP() << "built without GLFW: no projector window to test";
  const calib::ProjectorResult cal = testing::engineProjector();
  Xvfb x(cal.intrinsics.width, cal.intrinsics.height);
  if (!x.running()) GTEST_SKIP() << "no X server can be started here: " << x.problem();
  const std::string xwd = which("xwd");
  ASSERT_FALSE(xwd.empty()) << "xwd is missing (Debian package x11-apps)";
  const fs::path dir =
      fs::temp_directory_path() / ("cellguard_projector_window_" + x.display().substr(1));
  fs::remove_all(dir);
  fs::create_directories(dir);
  saveProjectorCalibration(dir / "projector.yaml", cal);
  const fs::path shot = dir / "screen.xwd";
  // A paced run of 8 s; the screen is read until the border shows (the monitor may take a few
  // seconds to start on a loaded machine), then the run ends by itself.
  // exec: the child is cellguard itself, so a kill on the deadline ends it, not only a shell.
  setenv("DISPLAY", x.display().c_str(), 1);
  const std::string cmd =
      std::string("exec ") + CELLGUARD_EXE + " monitor " +
      test::sourcePath("config/cells/engine_assembly.yaml").string() +
      " --source sim:" + test::sourcePath("datasets/scenarios/empty_cell.yaml").string() +
      " --duration 8 --quiet --out " + (dir / "out").string() +
      " --projector 0 --projector-calibration " + (dir / "projector.yaml").string() + " 2>" +
      (dir / "log.txt").string();
  std::string sh = "/bin/sh", dash_c = "-c", line = cmd;
  char* argv[] = {sh.data(), dash_c.data(), line.data(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, argv, environ), 0);
  int red = 0, status = 0;
  bool exited = false;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(red > 5000 ? 50ms : 250ms);
    if (red > 5000) continue;  // seen: wait for the run's end
    const std::string grab =
        xwd + " -root -silent -display " + x.display() + " -out " + shot.string();
    if (std::system(grab.c_str()) != 0) continue;
    const cv::Mat screen = readXwd(shot);
    red = 0;
    for (int v = 0; v < screen.rows; ++v)
      for (int u = 0; u < screen.cols; ++u)
        red += screen.at<cv::Vec3b>(v, u) == cv::Vec3b(0, 0, 255);
  }
  if (!exited) {
    kill(pid, SIGKILL);  // our own child, still unreaped
    waitpid(pid, &status, 0);
  }
  std::ifstream log(dir / "log.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(exited && WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  EXPECT_NE(text.find("projector: 0 at 1920x1080"), std::string::npos) << text;
  EXPECT_EQ(text.find("cannot"), std::string::npos) << text;
  EXPECT_GT(red, 5000) << "the danger border on the screen";
}

TEST(ProjectorWindow, NoSuchMonitorIsReportedInHealth) {
  if (!haveWindowOutput()) GTEST_SKIP() << "built without GLFW: no projector window to test";
  const calib::ProjectorResult cal = testing::syntheticProjector();
  Xvfb x(640, 480);
  if (!x.running()) GTEST_SKIP() << "no X server can be started here: " << x.problem();
  setenv("DISPLAY", x.display().c_str(), 1);
  ProjectorSink sink(cal, {}, makeWindowOutput("HDMI-9", 1280, 800), {});
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (sink.health().connected && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  sink.close();
  EXPECT_FALSE(sink.health().connected);
  EXPECT_NE(sink.health().detail.find("no monitor 'HDMI-9'"), std::string::npos)
      << sink.health().detail;
}

}  // namespace
}  // namespace cellguard::ui::projector
