#include <ostream>

#include "calib/coverage.hpp"
#include "calib/steps.hpp"
#include "calib/steps_io.hpp"
#include "calib/visp_camera.hpp"
#include "config/camera_file.hpp"
#include "config/config_error.hpp"

namespace cellguard::calib {
namespace {

namespace fs = std::filesystem;
using detail::format;

void printIntrinsics(const IntrinsicsResult& r, std::ostream& log) {
  const auto& k = r.intrinsics;
  log << format("RMS reprojection error %.4f px\nfx %.3f fy %.3f cx %.3f cy %.3f  (%dx%d)\n",
                r.rms_px, k.fx, k.fy, k.cx, k.cy, k.width, k.height);
  log << format("distortion k1 %.5f k2 %.5f p1 %.6f p2 %.6f k3 %.5f\n", k.distortion[0],
                k.distortion[1], k.distortion[2], k.distortion[3], k.distortion[4]);
  for (const auto& v : r.views) {
    if (v.used)
      log << format("  %-24s %.3f px  tilt %4.1f deg\n", v.name.c_str(), v.rms_px, v.tilt_deg);
    else
      log << format("  %-24s rejected: %s\n", v.name.c_str(), v.rejection.c_str());
  }
  std::string worst, sparse;
  for (const auto& w : r.worst_views) worst += (worst.empty() ? "" : ", ") + w;
  for (const auto& s : r.coverage.sparse_regions) sparse += (sparse.empty() ? "" : ", ") + s;
  log << "worst views: " << worst << "\ncoverage: "
      << (sparse.empty() ? "every 3x3 region of the image has corners"
                         : "still needs views with the board in: " + sparse)
      << "\n";
}

// The corners of the used views, for the coverage image.
std::vector<std::vector<Eigen::Vector2d>> usedCorners(const IntrinsicsStep& s,
                                                      const IntrinsicsResult& r) {
  std::vector<std::vector<Eigen::Vector2d>> corners;
  const auto images = listImages(s.images);
  const bool charuco = isCharucoBoard(s.board.size);
  for (size_t i = 0; i < images.size() && i < r.views.size(); ++i) {
    if (!r.views[i].used) continue;
    const cv::Mat img = detail::readImage(images[i]);
    corners.push_back(charuco ? detectCharuco(img, charucoSpec(s.board)).corners
                              : detectChessboard(img, chessboardSpec(s.board)).corners);
  }
  return corners;
}

}  // namespace

BoardSpec chessboardSpec(const BoardChoice& b) {
  BoardSpec spec;
  if (!parseBoardSize(b.size, spec))
    throw CalibrationError(
        "--board " + b.size + ": expected COLSxROWS (chessboard inner corners, e.g. 9x6)" +
        (isCharucoBoard(b.size) ? "; ChArUco is not supported by this step" : ""));
  if (!(b.square > 0)) throw CalibrationError("--square must be > 0 (metres)");
  spec.square = b.square;
  return spec;
}

CharucoSpec charucoSpec(const BoardChoice& b) {
  CharucoSpec spec;
  if (!parseCharucoBoard(b.size, spec))
    throw CalibrationError("--board " + b.size +
                           ": expected charuco:SXxSY (squares), e.g. "
                           "charuco:5x7");
  if (!(b.square > 0 && b.marker > 0 && b.marker < b.square))
    throw CalibrationError("ChArUco needs 0 < --marker < --square (metres)");
  if (!isCharucoDictionary(b.dictionary))
    throw CalibrationError("--dict " + b.dictionary + ": not an OpenCV predefined dictionary");
  spec.square = b.square;
  spec.marker = b.marker;
  spec.dictionary = b.dictionary;
  return spec;
}

geometry::Intrinsics loadIntrinsics(const fs::path& path) {
  if (path.extension() == ".xml") return loadVispCameraXml(path);
  const config::CameraFile f = config::loadCameraFile(path);
  if (!f.has_image_size)
    throw config::ConfigError(path.string(), "image_width", "the camera file needs the image size");
  return f.intrinsics;
}

fs::path sibling(const fs::path& out, const std::string& suffix) {
  return out.parent_path() / (out.stem().string() + suffix);
}

IntrinsicsResult runIntrinsicsStep(const IntrinsicsStep& s, std::ostream& log) {
  IntrinsicsOptions o;
  o.fix_aspect_ratio = s.fix_aspect;
  o.zero_tangent = s.zero_tangent;
  o.fix_k3 = s.fix_k3;
  o.max_tilt_deg = s.max_tilt;
  o.detect.max_edge_width_px = s.max_edge;
  const auto images = listImages(s.images);
  IntrinsicsResult r;
  if (isCharucoBoard(s.board.size)) {
    r = calibrateCharuco(images, charucoSpec(s.board), o);
  } else {
    o.board = chessboardSpec(s.board);
    r = calibrateIntrinsics(images, o);
  }
  printIntrinsics(r, log);
  const fs::path out = s.out;
  config::saveCameraOpenCv(out, r.intrinsics, s.camera_name);
  config::saveCameraInfoRos(sibling(out, "_ros.yaml"), r.intrinsics, out.stem().string());
  writeCoverageImage(sibling(out, "_coverage.png"), usedCorners(s, r), r.intrinsics.width,
                     r.intrinsics.height);
  log << "wrote " << out.string() << " (OpenCV), " << sibling(out, "_ros.yaml").string()
      << " (ROS camera_info), " << sibling(out, "_coverage.png").string() << "\n";
  return r;
}

}  // namespace cellguard::calib
