#include "app/ui/registration_markers.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace cellguard::ui {
namespace {

// The grid less the margin: [x0, x1] × [y0, y1].
struct Box {
  double x0, x1, y0, y1;
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
};

Box innerBox(const geometry::GridConfig& g, double margin) {
  const double w = g.width * g.cell_size, h = g.height * g.cell_size;
  const double m = std::clamp(margin, 0.0, std::min(w, h) / 2);
  return {g.origin_x + m, g.origin_x + w - m, g.origin_y + m, g.origin_y + h - m};
}

// The table point lit by projector pixel `px`; nullopt when that ray meets the table plane
// behind the projector (or not at all).
std::optional<Eigen::Vector2d> tableOf(const ProjectorImage& p, const Eigen::Matrix3d& inverse,
                                       const Eigen::Vector2d& px) {
  const Eigen::Vector3d t = inverse * px.homogeneous();
  if (std::abs(t.z()) < 1e-12) return std::nullopt;
  const Eigen::Vector2d xy = t.hnormalized();
  if ((p.H_projector_table * xy.homogeneous()).z() <= 0) return std::nullopt;
  return xy;
}

std::vector<Eigen::Vector2d> projectorMarkers(const ProjectorImage& p, const Box& box,
                                              const MarkerOptions& o) {
  if (p.width <= 0 || p.height <= 0 || !p.H_projector_table.allFinite() ||
      std::abs(p.H_projector_table.determinant()) < 1e-12)
    throw std::invalid_argument(
        "registration markers: the projector's image size or table "
        "homography is unusable");
  const Eigen::Matrix3d inverse = p.H_projector_table.inverse();
  const Eigen::Vector2d size(p.width, p.height);
  const Eigen::Vector2d corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& corner : corners) {
    std::optional<Eigen::Vector2d> found;
    // From the inset towards the image centre until the table point lies inside the grid.
    for (double s = std::clamp(o.inset, 0.0, 0.5); s < 0.5 && !found; s += 0.005) {
      const Eigen::Vector2d uv = corner.array() * (1 - 2 * s) + s;
      const auto xy = tableOf(p, inverse, uv.cwiseProduct(size));
      if (xy && box.contains(*xy)) found = xy;
    }
    if (!found)
      throw std::invalid_argument(
          "registration markers: the projector lights no part of the workspace grid near its "
          "image corner " +
          std::to_string(out.size() + 1) + " (check the projector calibration and the cell)");
    out.push_back(*found);
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> registrationMarkers(const geometry::GridConfig& grid,
                                                 double table_height,
                                                 const ProjectorImage* projector,
                                                 const MarkerOptions& o) {
  const Box box = innerBox(grid, o.grid_margin);
  std::vector<Eigen::Vector2d> xy;
  if (projector) {
    xy = projectorMarkers(*projector, box, o);
  } else {
    const double s = std::abs(o.around_robot);
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(-s, -s), Eigen::Vector2d(s, -s),
                                     Eigen::Vector2d(s, s), Eigen::Vector2d(-s, s)})
      xy.emplace_back(std::clamp(c.x(), box.x0, box.x1), std::clamp(c.y(), box.y0, box.y1));
  }
  for (size_t i = 0; i < xy.size(); ++i)
    for (size_t j = i + 1; j < xy.size(); ++j)
      if ((xy[i] - xy[j]).norm() < o.min_spacing)
        throw std::invalid_argument("registration markers " + std::to_string(i + 1) + " and " +
                                    std::to_string(j + 1) + " would lie closer than " +
                                    std::to_string(o.min_spacing) +
                                    " m to each other: the grid or the projector's image on it "
                                    "is too small to register the AR view");
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector2d& p : xy) out.emplace_back(p.x(), p.y(), table_height);
  return out;
}

}  // namespace cellguard::ui
