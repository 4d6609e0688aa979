#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cellguard::perception {

/// One depth image as a camera delivers it: uint16 millimetres along the optical axis, row-major,
/// 0 = no measurement.
struct DepthFrame {
  std::uint64_t index = 0;              ///< frame number in its sequence (0-based)
  double timestamp = 0.0;               ///< capture time on the monitor's clock [s]
  int camera = 0;                       ///< index into CellConfig::cameras
  int width = 0;                        ///< [px]
  int height = 0;                       ///< [px]
  std::vector<std::uint16_t> depth_mm;  ///< width * height values [mm]; empty: the camera
                                        ///< delivered nothing for this moment (a frame set's
                                        ///< slot of a camera that dropped its frame)
};

/// The frames of one moment from the cell's cameras, at most one per camera, in any order
/// (DepthFrame::camera says whose). Their timestamps may differ: the monitor fuses those within
/// one frame period of the newest.
using FrameSet = std::vector<DepthFrame>;

}  // namespace cellguard::perception
