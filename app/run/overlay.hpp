#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "perception/monitor.hpp"
#include "perception/monitor_config.hpp"

namespace cellguard::run {

/// Draws the workspace grid as an engineer reads it, top-down with +y up: the model I_S
/// (grey by height, dark blue where unknown), Z_r (blue tint) and Z_d (red tint), unseen cells
/// of the current frame (purple), M_h (yellow), change clusters (orange; red when in Z_d),
/// confirm regions (cyan), the virtual buttons (circles; green when held) and a banner with the
/// state, frame, time, reasons and minimum distance. `scale` pixels per grid cell.
cv::Mat renderOverlay(const perception::Monitor& monitor, const perception::MonitorSetup& setup,
                      const perception::FrameResult& result, int scale = 3);

/// Writes the overlay PNG; throws std::runtime_error naming the file on failure.
void writePng(const std::filesystem::path& path, const cv::Mat& image);

/// A video format that browsers play in a <video> element.
struct VideoFormat {
  std::string name;       ///< "WebM (VP8)"
  int fourcc = 0;         ///< cv::VideoWriter::fourcc('V','P','8','0')
  std::string extension;  ///< ".webm"
  std::string mime;       ///< "video/webm"
};

/// The first of MP4 (H.264) and WebM (VP8) that OpenCV's FFmpeg backend can write in this build,
/// found by writing a few tiny frames into a temporary folder the first time it is called (once
/// per process; thread-safe). Empty when neither works (OpenCV built without FFmpeg, or FFmpeg
/// without the encoders): the caller falls back to PNG frames. OpenCV itself prints a line
/// about the VP8 tag on stderr when it opens a WebM writer; it still writes VP8.
std::optional<VideoFormat> browserVideoFormat();

/// A video of overlays in a browser-playable format (browserVideoFormat()).
class OverlayVideo {
 public:
  OverlayVideo();
  ~OverlayVideo();
  /// Opens the file for frames of `size` at `fps` in `format`; false when it cannot.
  bool open(const std::filesystem::path& path, const VideoFormat& format, cv::Size size,
            double fps);
  bool isOpen() const;
  /// Finishes the file (a video is complete only then); the destructor closes too.
  void close();
  /// Adds a frame (resized to the opened size if needed).
  void write(const cv::Mat& image);
  /// Frames written so far: the next frame's time in the video is frames() / fps.
  long frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cellguard::run
