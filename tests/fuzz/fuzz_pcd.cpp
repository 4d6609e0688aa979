// Fuzzes readFrame() on a frame.pcd file (app/dataset/dataset_reader.cpp).
#include "tests/fuzz/fuzz_frame_common.hpp"

CELLGUARD_FUZZ_TARGET(pcd) { return cellguard::fuzz::readFrameFile("frame.pcd", data, size); }
