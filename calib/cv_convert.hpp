#pragma once

// Private to calib/: conversions between the Eigen types of the public interface and OpenCV.

#include <Eigen/Geometry>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "calib/calib_error.hpp"
#include "calib/steps_io.hpp"
#include "geometry/camera.hpp"

namespace cellguard::calib::detail {

/// Reads one view of a calibration set as grey; every view must have the size of the first,
/// which `size` holds (area 0 before the first view). Throws CalibrationError naming the file.
inline cv::Mat readSameSizeGrey(const std::filesystem::path& path, cv::Size& size) {
  const cv::Mat img = readImage(path);
  if (size.area() == 0) size = img.size();
  if (img.size() != size)
    throw CalibrationError(path.string() + ": image is " + std::to_string(img.cols) + "x" +
                           std::to_string(img.rows) + ", the first image is " +
                           std::to_string(size.width) + "x" + std::to_string(size.height));
  return img;
}

inline std::vector<cv::Point2f> toCv(const std::vector<Eigen::Vector2d>& v) {
  std::vector<cv::Point2f> out;
  for (const auto& p : v) out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  return out;
}

inline std::vector<cv::Point3f> toCv(const std::vector<Eigen::Vector3d>& v) {
  std::vector<cv::Point3f> out;
  for (const auto& p : v)
    out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                     static_cast<float>(p.z()));
  return out;
}

inline cv::Mat cameraMatrix(const geometry::Intrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

inline cv::Mat distortion(const geometry::Intrinsics& k) {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = k.distortion[static_cast<size_t>(i)];
  return d;
}

inline geometry::Intrinsics fromCv(const cv::Mat& K, const cv::Mat& dist, cv::Size size) {
  geometry::Intrinsics k;
  k.width = size.width;
  k.height = size.height;
  k.fx = K.at<double>(0, 0);
  k.fy = K.at<double>(1, 1);
  k.cx = K.at<double>(0, 2);
  k.cy = K.at<double>(1, 2);
  for (int i = 0; i < 5 && i < static_cast<int>(dist.total()); ++i)
    k.distortion[static_cast<size_t>(i)] = dist.at<double>(i);
  return k;
}

/// rvec/tvec (OpenCV's target-to-camera convention) to the transform they describe.
inline Eigen::Isometry3d toIsometry(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r.at<double>(i, j);
    t.translation()(i) = tvec.at<double>(i);
  }
  return t;
}

inline void toRvecTvec(const Eigen::Isometry3d& t, cv::Mat& rvec, cv::Mat& tvec) {
  cv::Mat r(3, 3, CV_64F);
  tvec = cv::Mat(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = t.linear()(i, j);
    tvec.at<double>(i) = t.translation()(i);
  }
  cv::Rodrigues(r, rvec);
}

}  // namespace cellguard::calib::detail
