#include "geometry/identity.hpp"

#include <cstdint>
#include <cstdio>

namespace cellguard::geometry {
namespace {

std::string fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string fixed(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  // "-0.0000" and "0.0000" are the same value.
  const std::string s = buf;
  return s.find_first_not_of("-0.") == std::string::npos ? s.substr(s[0] == '-' ? 1 : 0) : s;
}

std::string part(const std::string& identity, const std::string& key) {
  const auto at = identity.find(key + "=");
  if (at == std::string::npos) return {};
  const auto end = identity.find(' ', at);
  return identity.substr(at + key.size() + 1,
                         end == std::string::npos ? end : end - at - key.size() - 1);
}

}  // namespace

std::string workspaceFingerprint(const GridConfig& g, double table_height, double max_height) {
  std::string t = "grid";
  for (double v : {g.origin_x, g.origin_y, g.cell_size}) t += " " + fixed(v, "%.4f");
  t += " " + std::to_string(g.width) + " " + std::to_string(g.height);
  t += " table " + fixed(table_height, "%.4f") + " " + fixed(max_height, "%.4f");
  return fnv1a(t);
}

std::string cameraFingerprint(const CameraConfig& c) {
  const Intrinsics& k = c.intrinsics;
  std::string t =
      "camera " + c.name + " " + std::to_string(k.width) + "x" + std::to_string(k.height);
  for (double v : {k.fx, k.fy, k.cx, k.cy}) t += " " + fixed(v, "%.3f");
  for (double v : k.distortion) t += " " + fixed(v, "%.6f");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t += " " + fixed(c.T_robot_camera.linear()(i, j), "%.6f");
  for (int i = 0; i < 3; ++i) t += " " + fixed(c.T_robot_camera.translation()(i), "%.4f");
  return fnv1a(t);
}

std::string cameraFingerprint(const std::vector<CameraConfig>& cameras) {
  if (cameras.size() == 1) return cameraFingerprint(cameras.front());
  std::string t = "cameras";
  for (const CameraConfig& c : cameras) t += " " + cameraFingerprint(c);
  return fnv1a(t);
}

std::string backgroundIdentity(const GridConfig& grid, double table_height, double max_height,
                               const std::vector<CameraConfig>& cameras) {
  return "workspace=" + workspaceFingerprint(grid, table_height, max_height) +
         " camera=" + cameraFingerprint(cameras);
}

std::string backgroundIdentity(const GridConfig& grid, double table_height, double max_height,
                               const CameraConfig& camera) {
  return "workspace=" + workspaceFingerprint(grid, table_height, max_height) +
         " camera=" + cameraFingerprint(camera);
}

std::string identityDifference(const std::string& saved, const std::string& expected) {
  const bool workspace = part(saved, "workspace") != part(expected, "workspace");
  const bool camera = part(saved, "camera") != part(expected, "camera");
  if (workspace && camera) return "the workspace grid or table and the camera";
  if (workspace) return "the workspace grid or table";
  if (camera) return "the camera's calibration or name";
  return {};
}

}  // namespace cellguard::geometry
