#include "app/study/study_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/run/html_escape.hpp"

namespace cellguard::study {

namespace {

cv::Scalar bgr(Colour c) { return cv::Scalar(c.b, c.g, c.r); }

cv::Point px(double x, double y) {
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
}

/// OpenCV's Hershey fonts are ASCII only: the signs the charts use, spelt in ASCII.
std::string ascii(const std::string& s) {
  static const std::pair<const char*, const char*> kSigns[] = {
      {"Δω", "dw"}, {"Δ", "d"}, {"ω", "w"},  {"±", "+/-"}, {"×", "x"},
      {"–", "-"},   {"—", "-"}, {"≤", "<="}, {"≥", ">="},  {"µ", "u"}};
  std::string out;
  for (size_t k = 0; k < s.size();) {
    if (static_cast<unsigned char>(s[k]) < 0x80) {
      out += s[k++];
      continue;
    }
    bool found = false;
    for (const auto& [sign, spelt] : kSigns) {
      const std::string u = sign;
      if (s.compare(k, u.size(), u) == 0) {
        out += spelt;
        k += u.size();
        found = true;
        break;
      }
    }
    if (found) continue;
    out += '?';
    for (++k; k < s.size() && (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80; ++k) {
    }
  }
  return out;
}

std::string hex(Colour c) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

/// A coordinate or size with `digits` decimals.
std::string num(double v, int digits = 1) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string escapeXml(const std::string& text) { return run::fmt::escapeHtml(text); }

PngCanvas::PngCanvas() : image_(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255)) {}

void PngCanvas::rect(double x, double y, double w, double h, Colour fill, double opacity) {
  const cv::Rect r = cv::Rect(px(x, y), px(x + w, y + h)) & cv::Rect(0, 0, kWidth, kHeight);
  if (r.area() <= 0) return;
  cv::Mat roi = image_(r);
  if (opacity >= 1.0) {
    roi.setTo(bgr(fill));
    return;
  }
  const cv::Mat colour(roi.size(), roi.type(), bgr(fill));
  cv::addWeighted(colour, std::clamp(opacity, 0.0, 1.0), roi, 1.0 - std::clamp(opacity, 0.0, 1.0),
                  0.0, roi);
}

void PngCanvas::line(double x1, double y1, double x2, double y2, const Stroke& stroke) {
  const int thickness = std::max(1, static_cast<int>(std::lround(stroke.width)));
  if (!stroke.dashed) {
    cv::line(image_, px(x1, y1), px(x2, y2), bgr(stroke.colour), thickness, cv::LINE_AA);
    return;
  }
  const double length = std::hypot(x2 - x1, y2 - y1);
  if (length <= 0) return;
  const double ux = (x2 - x1) / length, uy = (y2 - y1) / length;
  for (double s = 0; s < length; s += 10.0) {
    const double e = std::min(length, s + 6.0);
    cv::line(image_, px(x1 + ux * s, y1 + uy * s), px(x1 + ux * e, y1 + uy * e), bgr(stroke.colour),
             thickness, cv::LINE_AA);
  }
}

double PngCanvas::textWidth(const std::string& text, double size) const {
  int baseline = 0;
  return cv::getTextSize(ascii(text), cv::FONT_HERSHEY_SIMPLEX, size / 30.0, 1, &baseline).width;
}

void PngCanvas::text(double x, double y, const std::string& text, double size, Colour colour,
                     Anchor anchor, bool bold) {
  // Hershey Simplex at scale 1 has capitals about 21 px high, as a 30 px sans-serif font has.
  const double scale = size / 30.0;
  const int thickness = bold || size >= 20 ? 2 : 1;
  double left = x;
  if (anchor == Anchor::kMiddle) left -= textWidth(text, size) / 2.0;
  if (anchor == Anchor::kEnd) left -= textWidth(text, size);
  cv::putText(image_, ascii(text), px(left, y), cv::FONT_HERSHEY_SIMPLEX, scale, bgr(colour),
              thickness, cv::LINE_AA);
}

void PngCanvas::marker(double x, double y, double radius, Colour colour, bool square) {
  if (square) {
    cv::rectangle(image_, px(x - radius, y - radius), px(x + radius, y + radius), bgr(colour),
                  cv::FILLED, cv::LINE_AA);
  } else {
    cv::circle(image_, px(x, y), static_cast<int>(std::lround(radius)), bgr(colour), cv::FILLED,
               cv::LINE_AA);
  }
}

std::vector<unsigned char> PngCanvas::png() const {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image_, bytes)) throw std::runtime_error("cannot encode a PNG");
  return bytes;
}

void SvgCanvas::rect(double x, double y, double w, double h, Colour fill, double opacity) {
  if (w <= 0 || h <= 0) return;
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" +
           num(h) + "\" fill=\"" + hex(fill) + "\"";
  if (opacity < 1.0) body_ += " fill-opacity=\"" + num(std::clamp(opacity, 0.0, 1.0), 2) + "\"";
  body_ += "/>\n";
}

void SvgCanvas::line(double x1, double y1, double x2, double y2, const Stroke& stroke) {
  body_ += "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
           num(y2) + "\" stroke=\"" + hex(stroke.colour) + "\" stroke-width=\"" +
           num(stroke.width) + "\"";
  if (stroke.dashed) body_ += " stroke-dasharray=\"6 4\"";
  body_ += "/>\n";
}

void SvgCanvas::text(double x, double y, const std::string& text, double size, Colour colour,
                     Anchor anchor, bool bold) {
  static const char* const kAnchors[] = {"start", "middle", "end"};
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) +
           "\" fill=\"" + hex(colour) + "\" text-anchor=\"" + kAnchors[static_cast<int>(anchor)] +
           "\"" + (bold ? " font-weight=\"bold\"" : "") + ">" + escapeXml(text) + "</text>\n";
}

void SvgCanvas::marker(double x, double y, double radius, Colour colour, bool square) {
  if (square) {
    rect(x - radius, y - radius, 2 * radius, 2 * radius, colour, 1.0);
    return;
  }
  body_ += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"" + num(radius) + "\" fill=\"" +
           hex(colour) + "\"/>\n";
}

double SvgCanvas::textWidth(const std::string& text, double size) const {
  // Helvetica's mean advance is about 0.55 em; code points, not bytes.
  double n = 0;
  for (char ch : text) n += (static_cast<unsigned char>(ch) & 0xC0) != 0x80 ? 1 : 0;
  return 0.55 * size * n;
}

std::string SvgCanvas::svg(const std::string& title) const {
  const std::string w = std::to_string(kWidth), h = std::to_string(kHeight);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + w + " " + h +
         "\" role=\"img\" aria-label=\"" + escapeXml(title) +
         "\" font-family=\"Helvetica, Arial, sans-serif\">\n<title>" + escapeXml(title) +
         "</title>\n<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"#ffffff\"/>\n" + body_ +
         "</svg>\n";
}

}  // namespace cellguard::study
