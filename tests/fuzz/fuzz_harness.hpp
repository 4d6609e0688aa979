#pragma once

// The entry point of one fuzz harness, compiled two ways (tests/fuzz/CMakeLists.txt):
// - in the fuzz build (CELLGUARD_FUZZ, clang), CELLGUARD_FUZZ_TARGET(name) is libFuzzer's
//   LLVMFuzzerTestOneInput, one harness per executable;
// - in the normal build it is a function registered under `name`, so that the replay test
//   (fuzz_replay_test.cpp) can feed every corpus and regression input through every harness in
//   one gcc-built process.
// A harness calls a reader the way the product does and catches only the reader's documented
// error type. Anything else (a crash, a sanitizer report, another exception) is a finding.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cellguard::fuzz {

using HarnessFn = int (*)(const std::uint8_t* data, std::size_t size);

struct Harness {
  std::string name;
  HarnessFn fn;
};

/// Adds a harness to the replay registry; returns true (for a static initialiser).
bool registerHarness(const char* name, HarnessFn fn);
/// Every registered harness, sorted by name.
std::vector<Harness> harnesses();

/// Writes the input to `name` in this process's scratch folder (under TMPDIR, removed at exit)
/// and returns its path: for the readers that take a file.
std::filesystem::path scratchFile(const std::string& name, const std::uint8_t* data,
                                  std::size_t size);
/// A folder of its own under the scratch folder, created if needed.
std::filesystem::path scratchDir(const std::string& name);
/// Writes text to a file (the fixed companions of a fuzzed file, e.g. a dataset.yaml).
void writeText(const std::filesystem::path& path, const std::string& text);

/// The input as text.
inline std::string asText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace cellguard::fuzz

#ifdef CELLGUARD_FUZZ_LIBFUZZER
#define CELLGUARD_FUZZ_TARGET(name) \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#else
#define CELLGUARD_FUZZ_TARGET(name)                                            \
  static int cellguardFuzz_##name(const std::uint8_t* data, std::size_t size); \
  static const bool cellguard_fuzz_registered_##name =                         \
      ::cellguard::fuzz::registerHarness(#name, &cellguardFuzz_##name);        \
  static int cellguardFuzz_##name(const std::uint8_t* data, std::size_t size)
#endif
