#pragma once

#include <filesystem>
#include <string>

namespace cellguard::config {

/// The image format a file's first bytes announce: "png", "tiff", "jpeg", "bmp" or "pnm"
/// (PBM/PGM/PPM), or "" for anything else, an empty file or one that cannot be opened.
///
/// OpenCV's imread picks its decoder by these bytes, whatever the file's name, and some of its
/// decoders end the process on a file they misread (GDCM's DICOM reader asserts on a file that
/// starts almost as a PNG does). cellguard hands OpenCV only files that announce one of these
/// formats: depth images must be PNG or TIFF, calibration images any of the five. Never throws.
std::string imageFormat(const std::filesystem::path& file);

}  // namespace cellguard::config
