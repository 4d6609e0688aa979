#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "tests/fuzz/fuzz_harness.hpp"

namespace cellguard::fuzz {
namespace fs = std::filesystem;

namespace {

std::vector<Harness>& registry() {
  static std::vector<Harness> r;
  return r;
}

// One folder per process, so that parallel fuzz jobs and test runs never share files.
class Scratch {
 public:
  Scratch() {
    dir_ = fs::temp_directory_path() / ("cellguard-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

const fs::path& scratchRoot() {
  static Scratch s;
  return s.dir();
}

}  // namespace

bool registerHarness(const char* name, HarnessFn fn) {
  registry().push_back({name, fn});
  return true;
}

std::vector<Harness> harnesses() {
  std::vector<Harness> out = registry();
  std::sort(out.begin(), out.end(),
            [](const Harness& a, const Harness& b) { return a.name < b.name; });
  return out;
}

fs::path scratchDir(const std::string& name) {
  const fs::path dir = scratchRoot() / name;
  fs::create_directories(dir);
  return dir;
}

fs::path scratchFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const fs::path path = scratchRoot() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error(path.string() + ": cannot write the fuzz input");
  return path;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace cellguard::fuzz
