#include "calib/intrinsics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "calib/calib_error.hpp"
#include "calib/cv_convert.hpp"

namespace cellguard::calib {
namespace {

using detail::toCv;

struct CvCalibration {
  cv::Mat K, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<double> per_view;
  double rms = 0;
};

CvCalibration runCalibration(const std::vector<const ViewCorners*>& used, cv::Size size,
                             const IntrinsicsOptions& o) {
  const std::vector<cv::Point3f> obj = toCv(boardPoints(o.board));
  std::vector<std::vector<cv::Point3f>> objects(used.size(), obj);
  std::vector<std::vector<cv::Point2f>> points;
  points.reserve(used.size());
  for (const ViewCorners* v : used) points.push_back(toCv(v->corners));
  int flags = 0;
  if (o.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (o.zero_tangent) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (o.fix_k3) flags |= cv::CALIB_FIX_K3;
  CvCalibration c;
  c.K = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat std_in, std_ex, per_view;
  c.rms = cv::calibrateCamera(objects, points, size, c.K, c.dist, c.rvecs, c.tvecs, std_in, std_ex,
                              per_view, flags);
  c.per_view.assign(per_view.begin<double>(), per_view.end<double>());
  return c;
}

double tiltDeg(const Eigen::Isometry3d& T_camera_board) {
  return std::acos(std::min(1.0, std::abs(T_camera_board.linear()(2, 2)))) * 180.0 / M_PI;
}

std::string listRejections(const std::vector<ViewCorners>& views) {
  std::string s;
  for (const auto& v : views)
    if (!v.rejection.empty()) s += "\n  " + v.name + ": " + v.rejection;
  return s;
}

// The views still usable, and their indices in the input.
struct UsedViews {
  std::vector<const ViewCorners*> views;
  std::vector<size_t> index;
};

UsedViews usableViews(const std::vector<ViewCorners>& work, const IntrinsicsOptions& options) {
  UsedViews u;
  for (size_t i = 0; i < work.size(); ++i)
    if (work[i].rejection.empty()) {
      u.views.push_back(&work[i]);
      u.index.push_back(i);
    }
  if (static_cast<int>(u.views.size()) < options.min_views)
    throw CalibrationError("only " + std::to_string(u.views.size()) + " usable view(s) of " +
                           std::to_string(work.size()) + ", need " +
                           std::to_string(options.min_views) + ":" + listRejections(work));
  return u;
}

// Fills the used views' reports; on the first pass rejects views that are too oblique and
// returns whether any was.
bool reportViews(const CvCalibration& c, const UsedViews& u, bool first_pass,
                 const IntrinsicsOptions& options, std::vector<ViewCorners>& work,
                 std::vector<ViewReport>& reports) {
  bool rejected = false;
  for (size_t k = 0; k < u.views.size(); ++k) {
    ViewReport& r = reports[u.index[k]];
    r.used = true;
    r.rms_px = c.per_view[k];
    r.T_camera_board = detail::toIsometry(c.rvecs[k], c.tvecs[k]);
    r.tilt_deg = tiltDeg(r.T_camera_board);
    if (first_pass && r.tilt_deg > options.max_tilt_deg) {
      work[u.index[k]].rejection = "too oblique (board tilted " +
                                   std::to_string(static_cast<int>(r.tilt_deg)) + " deg > " +
                                   std::to_string(static_cast<int>(options.max_tilt_deg)) + ")";
      rejected = true;
    }
  }
  return rejected;
}

IntrinsicsResult assemble(const CvCalibration& c, std::vector<ViewReport> reports,
                          const std::vector<ViewCorners>& work, const UsedViews& u, cv::Size size,
                          const IntrinsicsOptions& options) {
  IntrinsicsResult result;
  result.intrinsics = detail::fromCv(c.K, c.dist, size);
  result.rms_px = c.rms;
  std::vector<std::vector<Eigen::Vector2d>> all;
  for (size_t i = 0; i < work.size(); ++i) {
    reports[i].name = work[i].name;
    reports[i].rejection = work[i].rejection;
    reports[i].used = work[i].rejection.empty();
    if (reports[i].used) all.push_back(work[i].corners);
  }
  std::vector<size_t> order(u.index);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return reports[a].rms_px > reports[b].rms_px; });
  for (size_t k = 0; k < order.size() && static_cast<int>(k) < options.worst_count; ++k)
    result.worst_views.push_back(reports[order[k]].name);
  result.views = std::move(reports);
  result.coverage = computeCoverage(all, size.width, size.height);
  return result;
}

}  // namespace

IntrinsicsResult calibrateFromCorners(const std::vector<ViewCorners>& views, int width, int height,
                                      const IntrinsicsOptions& options) {
  std::vector<ViewCorners> work = views;
  for (auto& v : work)
    if (v.rejection.empty() && v.corners.size() != boardPoints(options.board).size())
      v.rejection = "wrong number of corners";
  const cv::Size size(width, height);
  for (int pass = 0;; ++pass) {
    const UsedViews u = usableViews(work, options);
    const CvCalibration c = runCalibration(u.views, size, options);
    std::vector<ViewReport> reports(work.size());
    const bool rejected = reportViews(c, u, pass == 0, options, work, reports);
    // A rejection changes the used set, so the second pass calibrates without those views.
    if (!rejected) return assemble(c, std::move(reports), work, u, size, options);
  }
}

IntrinsicsResult calibrateIntrinsics(const std::vector<std::filesystem::path>& images,
                                     const IntrinsicsOptions& options) {
  if (images.empty()) throw CalibrationError("no images given");
  std::vector<ViewCorners> views;
  cv::Size size;
  for (const auto& path : images) {
    const cv::Mat img = detail::readSameSizeGrey(path, size);
    const Detection d = detectChessboard(img, options.board, options.detect);
    views.push_back({path.filename().string(), d.corners, d.found ? "" : d.reason});
  }
  bool any =
      std::any_of(views.begin(), views.end(), [](const auto& v) { return v.rejection.empty(); });
  if (!any)
    throw CalibrationError("no " + std::to_string(options.board.cols) + "x" +
                           std::to_string(options.board.rows) + " board found in any of the " +
                           std::to_string(images.size()) + " images:" + listRejections(views));
  return calibrateFromCorners(views, size.width, size.height, options);
}

std::vector<std::filesystem::path> listImages(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw CalibrationError(dir.string() + ": not a folder");
  static const std::set<std::string> exts = {".png", ".jpg",  ".jpeg", ".bmp",
                                             ".tif", ".tiff", ".pgm"};
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (e.is_regular_file() && exts.count(ext)) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw CalibrationError(dir.string() + ": no images (png, jpg, bmp, tif, pgm)");
  return out;
}

}  // namespace cellguard::calib
