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

/// Reads an image with OpenCV (`flags` as cv::imread's). Throws CalibrationError naming the file
/// when it does not announce a format OpenCV may be given (config::imageFormat; `depth`: PNG or
/// TIFF only), or OpenCV cannot read it (it throws on some damaged files, e.g. a TIFF whose
/// header claims more pixels than it decodes).
inline cv::Mat readImage(const std::filesystem::path& path, int flags = cv::IMREAD_GRAYSCALE,
                         bool depth = false) {
  const std::string format = config::imageFormat(path);
  if (depth ? format != "png" && format != "tiff" : format.empty()) {
    throw CalibrationError(
        path.string() +
        (depth ? ": not a PNG or TIFF image" : ": not a PNG, JPEG, TIFF, BMP or PNM image") +
        " (by its first bytes)");
  }
  cv::Mat img;
  try {
    img = cv::imread(path.string(), flags);
  } catch (const cv::Exception& e) {
    throw CalibrationError(path.string() + ": cannot read the image (OpenCV: " + e.what() + ")");
  }
  if (img.empty()) throw CalibrationError(path.string() + ": cannot read the image");
  return img;
}

}  // namespace cellguard::calib::detail
