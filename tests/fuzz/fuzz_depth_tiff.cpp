// Fuzzes readFrame() on a frame.tif file (app/dataset/dataset_reader.cpp).
#include "tests/fuzz/fuzz_frame_common.hpp"

CELLGUARD_FUZZ_TARGET(depth_tiff) {
  return cellguard::fuzz::readFrameFile("frame.tif", data, size);
}
