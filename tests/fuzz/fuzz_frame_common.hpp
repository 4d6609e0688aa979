#pragma once

// The frame readers' harnesses (PCD, PNG, TIFF) share this: the reader is called as
// `cellguard process` calls it, for a camera of kWidth × kHeight, and InputError is its
// documented answer to a bad file.

#include <cstdlib>
#include <string>

#include "app/dataset/dataset_reader.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

namespace cellguard::fuzz {

constexpr int kFrameWidth = 4;   ///< the seeds' size [px]
constexpr int kFrameHeight = 3;  ///< [px]

inline int readFrameFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const dataset::FrameRef ref{17, 0.5, scratchFile(name, data, size)};
  try {
    const perception::DepthFrame f = dataset::readFrame(ref, kFrameWidth, kFrameHeight);
    // A frame that reads must be whole: one depth per pixel of the camera.
    if (f.depth_mm.size() != static_cast<std::size_t>(kFrameWidth) * kFrameHeight) std::abort();
  } catch (const dataset::InputError& e) {
    // The contract: the message names the file and the frame.
    if (std::string(e.what()).find(ref.file.string()) == std::string::npos) std::abort();
  }
  return 0;
}

}  // namespace cellguard::fuzz
