#include "config/image_format.hpp"

#include <cstring>
#include <fstream>

namespace cellguard::config {

std::string imageFormat(const std::filesystem::path& file) {
  unsigned char head[8] = {};
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize got = in.gcount();
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char kTiffLe[4] = {'I', 'I', 42, 0}, kTiffBe[4] = {'M', 'M', 0, 42};
  static const unsigned char kJpeg[3] = {0xff, 0xd8, 0xff};
  if (got >= 8 && std::memcmp(head, kPng, 8) == 0) return "png";
  if (got >= 4 && (std::memcmp(head, kTiffLe, 4) == 0 || std::memcmp(head, kTiffBe, 4) == 0))
    return "tiff";
  if (got >= 3 && std::memcmp(head, kJpeg, 3) == 0) return "jpeg";
  if (got >= 2 && head[0] == 'B' && head[1] == 'M') return "bmp";
  // P1-P6 then white space, as OpenCV's PxM decoder reads them (not PAM's P7 or PFM's Pf/PF).
  if (got >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' &&
      (head[2] == ' ' || head[2] == '\n' || head[2] == '\r' || head[2] == '\t'))
    return "pnm";
  return "";
}

}  // namespace cellguard::config
