// `cellguard config CELL --coverage OUT.png` as a user runs it, on both engine-assembly cells.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "tests/support/data.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard {
namespace {

namespace fs = std::filesystem;
using test::sourcePath;

fs::path freshDir(const std::string& name) { return test::scratchDir("coverage_cmd_" + name); }

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run(const std::string& args, const fs::path& dir) {
  const std::string cmd = std::string(CELLGUARD_EXE) + " config " + args + " >" +
                          (dir / "out.txt").string() + " 2>" + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"),
          slurp(dir / "err.txt")};
}

std::string cell(const std::string& name) {
  return sourcePath("config/cells/" + name + ".yaml").string();
}

// The "coverage of the table" line's robot-shadowed shares: per camera, then fused [%].
std::vector<double> tableShadowed(const std::string& out) {
  const std::regex line(
      "coverage of the table \\([0-9]+ cells\\): [^\\n]*robot-shadowed at some "
      "pose: ([^\\n]*) -> ([0-9.]+) % \\(fused\\)");
  std::smatch m;
  if (!std::regex_search(out, m, line)) return {};
  std::vector<double> shares;
  const std::string per_camera = m[1].str();
  const std::regex number("([0-9.]+) % \\(");
  for (auto it = std::sregex_iterator(per_camera.begin(), per_camera.end(), number);
       it != std::sregex_iterator(); ++it) {
    shares.push_back(std::stod((*it)[1].str()));
  }
  shares.push_back(std::stod(m[2].str()));
  return shares;
}

void expectMap(const fs::path& png) {
  const cv::Mat image = cv::imread(png.string());
  ASSERT_FALSE(image.empty()) << png;
  EXPECT_GE(image.cols, 394);  // one pixel per cell of the 394 x 394 grid, and the legend
  EXPECT_GE(image.rows, 394);
}

TEST(CoverageCommand, TheOneCameraCellPrintsItsConfigAndSharesAndWritesTheMap) {
  const fs::path dir = freshDir("one");
  const Result r = run(cell("engine_assembly") + " --coverage " + (dir / "map.png").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("name: engine_assembly"), std::string::npos);  // the resolved config
  EXPECT_NE(r.out.find("coverage: poses: rest"), std::string::npos);
  EXPECT_NE(r.out.find("coverage of the workspace"), std::string::npos);
  EXPECT_NE(r.out.find("coverage of Z_d at rest"), std::string::npos);
  EXPECT_NE(r.out.find("kinect_ceiling sees"), std::string::npos);
  const std::vector<double> shadowed = tableShadowed(r.out);
  ASSERT_EQ(shadowed.size(), 2u) << r.out;
  EXPECT_GT(shadowed[0], 0.0);                 // the arm hides part of the table
  EXPECT_DOUBLE_EQ(shadowed[1], shadowed[0]);  // one camera: fused is that camera
  expectMap(dir / "map.png");
}

TEST(CoverageCommand, TheSecondCameraShrinksTheFusedShadowAlongTheScenario) {
  const fs::path dir = freshDir("two");
  const Result r =
      run(cell("engine_assembly_2cam") + " --coverage " + (dir / "map.png").string() +
              " --scenario " + sourcePath("datasets/scenarios/engine_assembly.yaml").string(),
          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("along its"), std::string::npos);
  EXPECT_NE(r.out.find("kinect_second sees"), std::string::npos);
  const std::vector<double> shadowed = tableShadowed(r.out);
  ASSERT_EQ(shadowed.size(), 3u) << r.out;
  EXPECT_LT(shadowed[2], shadowed[0] / 2.0) << r.out;  // fused well under the ceiling's alone
  expectMap(dir / "map.png");
}

TEST(CoverageCommand, AMissingFolderIsRefusedBeforeComputing) {
  const fs::path dir = freshDir("missing");
  const Result r =
      run(cell("engine_assembly") + " --coverage " + (dir / "no" / "map.png").string(), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("coverage of"), std::string::npos);
  const Result flags = run(cell("engine_assembly") + " --table -1 1 -1 1", dir);
  EXPECT_EQ(flags.code, 1);
  EXPECT_NE(flags.err.find("only apply with --coverage"), std::string::npos) << flags.err;
}

}  // namespace
}  // namespace cellguard
