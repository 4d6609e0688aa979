// Fuzzes readFrame() on a frame.png file (app/dataset/dataset_reader.cpp).
#include "tests/fuzz/fuzz_frame_common.hpp"

CELLGUARD_FUZZ_TARGET(depth_png) { return cellguard::fuzz::readFrameFile("frame.png", data, size); }
