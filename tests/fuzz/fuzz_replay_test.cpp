// Replays every seed (corpus/<harness>/) and every crash the fuzzers found
// (regressions/<harness>/) through its harness, in the normal build: a reader change that brings
// a crash back fails here, under gcc, without clang or libFuzzer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "tests/fuzz/fuzz_harness.hpp"

namespace cellguard::fuzz {
namespace {
namespace fs = std::filesystem;

const fs::path kDir = CELLGUARD_FUZZ_DIR;

std::vector<fs::path> inputs(const std::string& kind, const std::string& harness) {
  std::vector<fs::path> out;
  const fs::path dir = kDir / kind / harness;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzReplay, EverySeedAndRegressionInputPasses) {
  const std::string name = GetParam();
  const auto all = harnesses();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Harness& h) { return h.name == name; });
  ASSERT_NE(it, all.end()) << name << ": no such harness";
  const auto seeds = inputs("corpus", name);
  EXPECT_FALSE(seeds.empty()) << "tests/fuzz/corpus/" << name << "/ has no seed";
  auto files = seeds;
  const auto found = inputs("regressions", name);
  files.insert(files.end(), found.begin(), found.end());
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const auto b = bytes(f);
    EXPECT_EQ(it->fn(b.data(), b.size()), 0);
  }
}

// Every harness has a corpus folder, and every corpus or regression folder has its harness.
TEST(FuzzReplay, EveryFolderHasItsHarness) {
  std::set<std::string> names;
  for (const Harness& h : harnesses()) names.insert(h.name);
#ifdef CELLGUARD_FUZZ_NO_MODBUS
  names.insert("modbus");  // built only with libmodbus
#endif
  for (const char* kind : {"corpus", "regressions"}) {
    if (!fs::is_directory(kDir / kind)) continue;
    for (const auto& e : fs::directory_iterator(kDir / kind)) {
      if (e.is_directory()) {
        EXPECT_TRUE(names.count(e.path().filename().string())) << e.path() << ": no harness";
      }
    }
  }
}

std::vector<std::string> harnessNames() {
  std::vector<std::string> out;
  for (const Harness& h : harnesses()) out.push_back(h.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Harness, FuzzReplay, ::testing::ValuesIn(harnessNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace cellguard::fuzz
