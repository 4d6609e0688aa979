#include "app/run/overlay.hpp"

#include <unistd.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>
#include <system_error>

namespace cellguard::run {

using perception::SafetyState;

namespace {

constexpr int kBanner = 44;

cv::Vec3b blend(cv::Vec3b base, cv::Vec3b tint, double a) {
  cv::Vec3b out;
  for (int k = 0; k < 3; ++k) out[k] = static_cast<uchar>(base[k] * (1 - a) + tint[k] * a);
  return out;
}

cv::Vec3b modelColour(const std::vector<float>* model, int i, double table) {
  if (!model || i >= static_cast<int>(model->size())) return {40, 40, 40};
  const float h = (*model)[static_cast<size_t>(i)];
  if (std::isnan(h)) return {70, 20, 20};
  const int g = static_cast<int>(std::clamp(70.0 + 300.0 * (h - table), 50.0, 230.0));
  return {static_cast<uchar>(g), static_cast<uchar>(g), static_cast<uchar>(g)};
}

cv::Scalar stateColour(SafetyState s) {
  switch (s) {
    case SafetyState::kRun:
      return {60, 170, 60};
    case SafetyState::kWaitConfirm:
      return {0, 150, 240};
    case SafetyState::kFault:
      return {180, 40, 180};
    default:
      return {40, 40, 220};
  }
}

/// Grid cells coloured by layer, one pixel per cell, rows flipped so +y is up.
cv::Mat gridImage(const perception::Monitor& m, const perception::MonitorSetup& s,
                  const perception::FrameResult& r) {
  const int w = s.grid.width, h = s.grid.height;
  const auto n = static_cast<size_t>(w) * h;
  const std::vector<float>* model = m.learning() ? nullptr : &m.background().heights();
  const geometry::Zones& z = m.zones();
  const bool zones = z.robot.size() == static_cast<int>(n);
  const auto& current = m.currentHeights();
  const auto& human = m.humanChanges();
  const perception::ChangeClusters& cl = m.clusters();
  std::vector<std::uint8_t> confirm(n, 0);
  for (const auto& req : r.confirm_requests)
    for (int c : req.cells) confirm[static_cast<size_t>(c)] = 1;
  cv::Mat img(h, w, CV_8UC3);
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const auto u = static_cast<size_t>(i);
    cv::Vec3b c = modelColour(model, i, s.table_height);
    if (zones && z.robot.at(i)) c = blend(c, {255, 90, 30}, 0.45);
    if (zones && z.danger.at(i)) c = blend(c, {40, 40, 255}, 0.35);
    if (u < current.size() && std::isnan(current[u])) c = blend(c, {140, 40, 120}, 0.5);
    if (u < human.size() && human[u]) c = {0, 220, 255};
    const int k = u < cl.label.size() ? cl.label[u] : -1;
    if (k >= 0) {
      const bool danger = k < static_cast<int>(r.clusters.size()) && r.clusters[k].in_danger;
      c = danger ? cv::Vec3b{0, 0, 255} : cv::Vec3b{0, 140, 255};
    }
    if (confirm[u]) c = {255, 255, 0};
    img.at<cv::Vec3b>(h - 1 - i / w, i % w) = c;
  }
  return img;
}

void drawButtons(const perception::Monitor& m, const perception::MonitorSetup& s, int scale,
                 cv::Mat& img) {
  const auto& status = m.buttons();
  for (size_t k = 0; k < s.buttons.size(); ++k) {
    const auto& b = s.buttons[k].button;
    const double gx = (b.x - s.grid.origin_x) / s.grid.cell_size;
    const double gy = (b.y - s.grid.origin_y) / s.grid.cell_size;
    const cv::Point p(static_cast<int>(gx * scale),
                      kBanner + static_cast<int>((s.grid.height - gy) * scale));
    const bool held = k < status.size() && status[k].held;
    const bool touched = k < status.size() && status[k].touched;
    const cv::Scalar col = held      ? cv::Scalar(0, 255, 0)
                           : touched ? cv::Scalar(0, 255, 255)
                                     : cv::Scalar(255, 255, 255);
    cv::circle(img, p, static_cast<int>(b.radius / s.grid.cell_size * scale), col, 2);
    cv::putText(img, s.buttons[k].name, p + cv::Point(-18, 4), cv::FONT_HERSHEY_SIMPLEX, 0.35, col,
                1);
  }
}

void drawBanner(const perception::FrameResult& r, cv::Mat& img) {
  cv::rectangle(img, {0, 0, img.cols, kBanner}, stateColour(r.state), cv::FILLED);
  char line[160];
  std::snprintf(line, sizeof(line), "%s  frame %llu  t=%.2f s", perception::toString(r.state),
                static_cast<unsigned long long>(r.frame), r.timestamp);
  cv::putText(img, line, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {255, 255, 255}, 1);
  std::string detail = r.evaluated ? "" : "not evaluated ";
  for (auto reason : r.halt_reasons) detail += std::string(perception::toString(reason)) + "; ";
  if (std::isfinite(r.min_distance)) {
    std::snprintf(line, sizeof(line), "min dist %.2f m  ", r.min_distance);
    detail = line + detail;
  }
  cv::putText(img, detail, {6, 37}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {255, 255, 255}, 1);
}

}  // namespace

cv::Mat renderOverlay(const perception::Monitor& m, const perception::MonitorSetup& s,
                      const perception::FrameResult& r, int scale) {
  cv::Mat grid = gridImage(m, s, r);
  cv::Mat img(grid.rows * scale + kBanner, grid.cols * scale, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::resize(grid, img(cv::Rect(0, kBanner, grid.cols * scale, grid.rows * scale)), {}, scale,
             scale, cv::INTER_NEAREST);
  drawButtons(m, s, scale, img);
  drawBanner(r, img);
  return img;
}

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
    throw std::runtime_error(path.string() + ": cannot write");
  }
}

namespace {

/// Writes a few frames of a tiny video in `format`; true when a non-empty file came out.
bool canWrite(const VideoFormat& format) {
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path(ec) /
      ("cellguard_video_probe_" + std::to_string(static_cast<long>(::getpid())));
  if (ec) return false;
  std::filesystem::remove_all(dir, ec);  // left by an earlier process with the same id
  std::filesystem::create_directories(dir, ec);
  if (ec) return false;
  const std::filesystem::path file = dir / ("probe" + format.extension);
  bool ok = false;
  try {
    cv::VideoWriter w(file.string(), cv::CAP_FFMPEG, format.fourcc, 30.0, cv::Size(64, 48));
    if (w.isOpened()) {
      const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(40, 120, 200));
      for (int k = 0; k < 3; ++k) w.write(frame);
      w.release();
      ok = std::filesystem::file_size(file, ec) > 0 && !ec;
    }
  } catch (const cv::Exception&) {
    ok = false;
  }
  std::filesystem::remove_all(dir, ec);
  return ok;
}

std::optional<VideoFormat> probeFormats() {
  const VideoFormat formats[] = {
      // H.264 first: on the overlays it encodes about twice as fast as VP8 into a file a
      // sixth of the size (Debian 12: OpenCV 4.6, FFmpeg 5.1 with libx264 and libvpx).
      {"MP4 (H.264)", cv::VideoWriter::fourcc('a', 'v', 'c', '1'), ".mp4", "video/mp4"},
      {"WebM (VP8)", cv::VideoWriter::fourcc('V', 'P', '8', '0'), ".webm", "video/webm"},
  };
  for (const VideoFormat& f : formats) {
    if (canWrite(f)) return f;
  }
  return std::nullopt;
}

}  // namespace

std::optional<VideoFormat> browserVideoFormat() {
  static const std::optional<VideoFormat> format = probeFormats();
  return format;
}

struct OverlayVideo::Impl {
  cv::VideoWriter writer;
  cv::Size size;
  long frames = 0;
};

OverlayVideo::OverlayVideo() : impl_(std::make_unique<Impl>()) {}
OverlayVideo::~OverlayVideo() = default;

bool OverlayVideo::open(const std::filesystem::path& path, const VideoFormat& format, cv::Size size,
                        double fps) {
  // H.264 in 4:2:0 needs even sizes; the odd last row or column is cropped off in write().
  impl_->size = cv::Size(size.width & ~1, size.height & ~1);
  impl_->frames = 0;
  try {
    impl_->writer.open(path.string(), cv::CAP_FFMPEG, format.fourcc, fps, impl_->size);
  } catch (const cv::Exception&) {
    return false;
  }
  return impl_->writer.isOpened();
}

bool OverlayVideo::isOpen() const { return impl_->writer.isOpened(); }

void OverlayVideo::close() {
  if (impl_->writer.isOpened()) impl_->writer.release();
}

long OverlayVideo::frames() const { return impl_->frames; }

void OverlayVideo::write(const cv::Mat& image) {
  if (!isOpen()) return;
  ++impl_->frames;
  if (image.size() == impl_->size) {
    impl_->writer.write(image);
    return;
  }
  const cv::Size& s = impl_->size;
  if (image.cols - s.width == 1 || image.rows - s.height == 1) {
    if (image.cols >= s.width && image.rows >= s.height) {
      impl_->writer.write(image(cv::Rect(0, 0, s.width, s.height)));
      return;
    }
  }
  cv::Mat resized;
  cv::resize(image, resized, s);
  impl_->writer.write(resized);
}

}  // namespace cellguard::run
