#pragma once

// Private to calib/: helpers of the steps.

#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "calib/calib_error.hpp"
#include "config/image_format.hpp"

namespace cellguard::calib::detail {

__attribute__((format(printf, 1, 2))) inline std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

/// Throws CalibrationError naming the file unless it announces an image format OpenCV may be
/// given (config::imageFormat; `depth`: PNG or TIFF only).
inline void checkImageFormat(const std::filesystem::path& path, bool depth = false) {
  const std::string f = config::imageFormat(path);
  if (depth ? f != "png" && f != "tiff" : f.empty()) {
    throw CalibrationError(
        path.string() +
        (depth ? ": not a PNG or TIFF image" : ": not a PNG, JPEG, TIFF, BMP or PNM image") +
        " (by its first bytes)");
  }
}

inline cv::Mat readImage(const std::filesystem::path& path, int flags = cv::IMREAD_GRAYSCALE) {
  checkImageFormat(path);
  const cv::Mat img = cv::imread(path.string(), flags);
  if (img.empty()) throw CalibrationError(path.string() + ": cannot read the image");
  return img;
}

}  // namespace cellguard::calib::detail
