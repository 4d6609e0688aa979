#pragma once

// A minimal drawing surface for the study's charts, so that each chart is drawn once and comes
// out both as a PNG (OpenCV) and as inline SVG (the HTML page). Coordinates are pixels of a
// kWidth × kHeight picture, x to the right, y down.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cellguard::study {

/// An sRGB colour.
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// Where a text's x is: its start, middle or end.
enum class Anchor { kStart, kMiddle, kEnd };

/// How a line is drawn.
struct Stroke {
  Colour colour;
  double width = 1.0;   ///< [px]
  bool dashed = false;  ///< 6 px on, 4 px off
};

/// The drawing operations the charts use. Not thread-safe (one chart per canvas).
class Canvas {
 public:
  static constexpr int kWidth = 1200;
  static constexpr int kHeight = 700;

  virtual ~Canvas() = default;
  /// A filled rectangle from (x, y) of size w × h; opacity in [0, 1] blends it over what is there.
  virtual void rect(double x, double y, double w, double h, Colour fill, double opacity = 1.0) = 0;
  virtual void line(double x1, double y1, double x2, double y2, const Stroke& stroke) = 0;
  /// One line of text whose baseline is at y; size is the font size [px]. The text is UTF-8;
  /// the PNG spells the few non-ASCII signs the charts use in ASCII (Δ → d, ± → +/-, ...).
  virtual void text(double x, double y, const std::string& text, double size, Colour colour,
                    Anchor anchor = Anchor::kStart, bool bold = false) = 0;
  /// A filled marker centred at (x, y): a disc, or a square when `square`.
  virtual void marker(double x, double y, double radius, Colour colour, bool square) = 0;
  /// The width [px] text() gives `text` at `size` (an estimate for SVG, whose font the viewer
  /// picks).
  virtual double textWidth(const std::string& text, double size) const = 0;
};

/// Draws into an 8-bit BGR image with a white background.
class PngCanvas : public Canvas {
 public:
  PngCanvas();
  void rect(double x, double y, double w, double h, Colour fill, double opacity) override;
  void line(double x1, double y1, double x2, double y2, const Stroke& stroke) override;
  void text(double x, double y, const std::string& text, double size, Colour colour, Anchor anchor,
            bool bold) override;
  void marker(double x, double y, double radius, Colour colour, bool square) override;
  double textWidth(const std::string& text, double size) const override;
  /// The picture as PNG bytes; throws std::runtime_error if OpenCV cannot encode it.
  std::vector<unsigned char> png() const;
  const cv::Mat& image() const { return image_; }

 private:
  cv::Mat image_;
};

/// Collects SVG elements; svg() wraps them in an <svg> that scales to its container.
class SvgCanvas : public Canvas {
 public:
  void rect(double x, double y, double w, double h, Colour fill, double opacity) override;
  void line(double x1, double y1, double x2, double y2, const Stroke& stroke) override;
  void text(double x, double y, const std::string& text, double size, Colour colour, Anchor anchor,
            bool bold) override;
  void marker(double x, double y, double radius, Colour colour, bool square) override;
  double textWidth(const std::string& text, double size) const override;
  /// The <svg> element, with `title` as its accessible name.
  std::string svg(const std::string& title) const;

 private:
  std::string body_;
};

/// `text` with &, <, >, " and ' escaped for HTML and SVG.
std::string escapeXml(const std::string& text);

}  // namespace cellguard::study
