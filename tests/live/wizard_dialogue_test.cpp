// The wizard's terminal dialogue as a person has it, in a real terminal (tmux): the questions
// appear with their defaults, Enter takes a default, a typed answer is used, the capture starts
// when asked, the preview shows the corners found, the projected check waits for Enter, and the
// session then ends on its own. A short
// capture (25 s of the simulated session) keeps it quick; what it calibrates is checked by
// WizardCommand.* on the whole session.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "tests/live/live_support.hpp"
#include "tests/support/data.hpp"

namespace cellguard::test {
namespace {

namespace fs = std::filesystem;
const std::string kExe = CELLGUARD_EXE;

/// A detached tmux session running one command; killed when it goes out of scope.
class Terminal {
 public:
  Terminal(const std::string& command, const fs::path& dir)
      : name_("cellguard_wizard_" + std::to_string(::getpid())), screen_(dir / "screen.txt") {
    std::ofstream(dir / "run.sh") << "#!/bin/sh\n"
                                  << command << "\necho WIZARD-EXIT $?\nsleep 60\n";
    ok_ = runCommand("tmux new-session -d -s " + name_ + " -x 220 -y 60 'sh " +
                     (dir / "run.sh").string() + "'") == 0;
  }
  ~Terminal() { runCommand("tmux kill-session -t " + name_ + " 2>/dev/null"); }
  bool started() const { return ok_; }

  /// The whole pane with its history (tmux drops trailing blanks).
  std::string screen() {
    runCommand("tmux capture-pane -p -S -3000 -t " + name_ + " > " + screen_.string());
    std::ifstream in(screen_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  /// Waits up to `seconds` for `text` on the screen.
  bool waitFor(const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (screen().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return false;
  }
  /// Types `keys` (literally) and presses Enter.
  void type(const std::string& keys) {
    if (!keys.empty()) runCommand("tmux send-keys -t " + name_ + " -l '" + keys + "'");
    runCommand("tmux send-keys -t " + name_ + " Enter");
  }

 private:
  std::string name_;
  fs::path screen_;
  bool ok_ = false;
};

TEST(WizardDialogue, QuestionsDefaultsAndTypedAnswersInARealTerminal) {
  if (runCommand("tmux -V >/dev/null 2>&1") != 0) GTEST_SKIP() << "no tmux (Debian tmux)";
  const fs::path dir = freshDir("wizard_dialogue");
  const fs::path out = dir / "session";
  Terminal t("env -u DISPLAY " + kExe + " calibrate wizard " +
                 sourcePath("config/cells/engine_assembly.yaml").string() +
                 " --source sim:" + sourcePath("datasets/scenarios/calibration.yaml").string() +
                 "@max --capture-seconds 25 --preview png:" + (dir / "preview").string() +
                 " --out " + out.string(),
             dir);
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.waitFor("board (inner corners COLSxROWS) [7x6]:", 30)) << t.screen();
  t.type("");  // Enter: the scenario's board
  ASSERT_TRUE(t.waitFor("square side [m] [0.065000]:", 10)) << t.screen();
  t.type("0.065");
  ASSERT_TRUE(t.waitFor("start capturing", 10)) << t.screen();
  t.type("yes");
  // The projector step shows its check and waits for the person to have looked at it.
  ASSERT_TRUE(t.waitFor("look that it lies where you expect; Enter [ok]:", 200)) << t.screen();
  t.type("");
  ASSERT_TRUE(t.waitFor("WIZARD-EXIT", 60)) << t.screen();
  const std::string screen = t.screen();
  EXPECT_NE(screen.find("captured view 1"), std::string::npos) << screen;
  EXPECT_NE(screen.find("wrote check_projected.png"), std::string::npos) << screen;
  EXPECT_NE(screen.find("Step 5/5"), std::string::npos) << screen;
  // Eight views of the middle of the image are too few for the robot check to pass, which the
  // wizard then says (exit 1); the dialogue ends either way, on its own.
  const bool passed = screen.find("Calibration complete.\nWIZARD-EXIT 0") != std::string::npos;
  const bool failed =
      screen.find("Check failed: redo step 3 (delete extrinsics.yaml).\nWIZARD-EXIT 1") !=
      std::string::npos;
  EXPECT_TRUE(passed || failed) << screen;

  const auto report = nlohmann::json::parse(std::ifstream(out / "report.json"));
  EXPECT_EQ(report["board"]["size"], "7x6");
  EXPECT_DOUBLE_EQ(report["board"]["square_m"].get<double>(), 0.065);
  EXPECT_GE(report["capture"]["views"].get<int>(), 5);
  // The preview: one image a second of source time, with the found corners drawn in green.
  int previews = 0, with_corners = 0;
  for (const auto& e : fs::directory_iterator(dir / "preview")) {
    ++previews;
    const cv::Mat img = cv::imread(e.path().string());
    int green = 0;
    for (auto p = img.begin<cv::Vec3b>(); p != img.end<cv::Vec3b>(); ++p)
      green += (*p)[1] > 200 && (*p)[0] < 60 && (*p)[2] < 60 ? 1 : 0;
    with_corners += green > 500 ? 1 : 0;
  }
  EXPECT_GE(previews, 20);
  EXPECT_GE(with_corners, 3);
}

}  // namespace
}  // namespace cellguard::test
