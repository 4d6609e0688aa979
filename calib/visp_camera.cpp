#include "calib/visp_camera.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "calib/calib_error.hpp"

namespace cellguard::calib {
namespace {

// Text between <tag> and </tag> in `xml`, searched from the start; empty optional as "".
bool element(const std::string& xml, const std::string& tag, std::string& out) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const size_t a = xml.find(open);
  if (a == std::string::npos) return false;
  const size_t b = xml.find(close, a);
  if (b == std::string::npos) return false;
  out = xml.substr(a + open.size(), b - a - open.size());
  return true;
}

double number(const std::string& xml, const std::string& tag, const std::string& file) {
  std::string text;
  if (!element(xml, tag, text)) throw CalibrationError(file + ": no <" + tag + ">");
  std::istringstream in(text);
  double v = 0;
  std::string rest;
  if (!(in >> v) || (in >> rest))
    throw CalibrationError(file + ": <" + tag + "> is not a number: '" + text + "'");
  return v;
}

// `xml` without its comments (<!-- ... -->; an unterminated one stays). A plain search rather than
// std::regex, whose matcher recurses once per character and overflows the stack on long comments.
std::string withoutComments(const std::string& xml) {
  std::string out;
  size_t at = 0;
  for (size_t a = xml.find("<!--"); a != std::string::npos; a = xml.find("<!--", at)) {
    const size_t b = xml.find("-->", a + 4);
    if (b == std::string::npos) break;
    out.append(xml, at, a - at);
    at = b + 3;
  }
  return out.append(xml, at, std::string::npos);
}

// An image size: a whole number of pixels that fits an int (checked before the conversion).
int pixels(const std::string& xml, const std::string& tag, const std::string& file) {
  const double v = number(xml, tag, file);
  if (!(v >= 1 && v <= 1e6) || v != static_cast<double>(static_cast<int>(v))) {
    throw CalibrationError(file + ": <" + tag + "> must be a whole number of pixels in 1..1000000");
  }
  return static_cast<int>(v);
}

// The <camera> blocks, comments removed.
std::vector<std::string> cameras(const std::string& xml) {
  const std::string clean = withoutComments(xml);
  std::vector<std::string> out;
  for (size_t a = clean.find("<camera>"); a != std::string::npos;
       a = clean.find("<camera>", a + 1)) {
    const size_t b = clean.find("</camera>", a);
    if (b == std::string::npos) break;
    out.push_back(clean.substr(a, b - a));
  }
  return out;
}

// The model block of the preferred projection type.
std::string model(const std::string& camera, const std::string& file) {
  std::string fallback;
  for (size_t a = camera.find("<model>"); a != std::string::npos;
       a = camera.find("<model>", a + 1)) {
    const std::string m = camera.substr(a, camera.find("</model>", a) - a);
    std::string type;
    element(m, "type", type);
    if (type == "perspectiveProjWithDistortion") return m;
    if (type == "perspectiveProjWithoutDistortion") fallback = m;
  }
  if (fallback.empty()) throw CalibrationError(file + ": no perspective projection <model>");
  return fallback;
}

}  // namespace

geometry::Intrinsics loadVispCameraXml(const std::filesystem::path& path,
                                       const std::string& camera_name) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw CalibrationError(file + ": cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string chosen;
  for (const auto& c : cameras(ss.str())) {
    std::string name;
    element(c, "name", name);
    if (camera_name.empty() || name == camera_name) {
      chosen = c;
      break;
    }
  }
  if (chosen.empty())
    throw CalibrationError(file + ": no <camera>" +
                           (camera_name.empty() ? "" : " named " + camera_name));
  const std::string m = model(chosen, file);
  geometry::Intrinsics k;
  k.width = pixels(chosen, "image_width", file);
  k.height = pixels(chosen, "image_height", file);
  k.fx = number(m, "px", file);
  k.fy = number(m, "py", file);
  k.cx = number(m, "u0", file);
  k.cy = number(m, "v0", file);
  std::string kud;
  k.distortion = {element(m, "kud", kud) ? number(m, "kud", file) : 0.0, 0, 0, 0, 0};
  return k;
}

std::filesystem::path findVispCameraXml(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.size() >= 10 && n.compare(n.size() - 10, 10, "camera.xml") == 0)
        found.push_back(e.path());
    }
  if (found.size() != 1)
    throw CalibrationError(dir.string() + ": expected one *camera.xml (ViSP intrinsics), found " +
                           std::to_string(found.size()) + "; give --camera FILE");
  return found.front();
}

}  // namespace cellguard::calib
