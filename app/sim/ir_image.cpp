#include "app/sim/ir_image.hpp"

#include <algorithm>
#include <cmath>

namespace cellguard::sim {

namespace {
constexpr float kDarkSquare = 0.06f;   // black toner in the IR: dark, not black
constexpr float kLightSquare = 0.85f;  // white paper
// Where pixel i's ray (robot-frame direction `ray` from the camera origin) meets the printed
// face, in board coordinates (x, y) [m]; false when it runs parallel to it.
bool onPrint(const Eigen::Isometry3d& board_from_robot, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& ray, Eigen::Vector2d& xy) {
  const Eigen::Vector3d o = board_from_robot * origin;
  const Eigen::Vector3d r = board_from_robot.linear() * ray;
  if (std::abs(r.z()) < 1e-12) return false;
  const double t = -o.z() / r.z();
  xy = (o + t * r).head<2>();
  return true;
}

// The print's reflectance averaged over pixel i's footprint (4 x 4 samples): a camera pixel
// integrates the light over its area, so the squares' edges are grey where they cross a pixel,
// as in a real image (and as OpenCV's sharpness check expects).
float printAlbedo(const PrintedBoard& board, const Eigen::Isometry3d& board_from_robot,
                  const geometry::PinholeCamera& camera, size_t i) {
  const auto& rays = camera.robotRays();
  const int w = camera.width(), h = camera.height();
  const int u = static_cast<int>(i % static_cast<size_t>(w)), v = static_cast<int>(i / w);
  const Eigen::Vector3d& o = camera.origin();
  const auto rayAt = [&](int uu, int vv) {
    uu = std::clamp(uu, 0, w - 1), vv = std::clamp(vv, 0, h - 1);
    return rays[static_cast<size_t>(vv) * w + uu].cast<double>();
  };
  Eigen::Vector2d c, du, dv;
  if (!onPrint(board_from_robot, o, rayAt(u, v), c) ||
      !onPrint(board_from_robot, o, rayAt(u + 1, v), du) ||
      !onPrint(board_from_robot, o, rayAt(u, v + 1), dv)) {
    return board.albedoAt(c.x(), c.y());
  }
  // Board coordinates change by (du - c) per pixel in u and (dv - c) per pixel in v.
  du -= c, dv -= c;
  if (u + 1 >= w) du = -du;
  if (v + 1 >= h) dv = -dv;
  double sum = 0.0;
  for (int sy = 0; sy < 4; ++sy) {
    for (int sx = 0; sx < 4; ++sx) {
      const Eigen::Vector2d q = c + ((sx + 0.5) / 4.0 - 0.5) * du + ((sy + 0.5) / 4.0 - 0.5) * dv;
      sum += board.albedoAt(q.x(), q.y());
    }
  }
  return static_cast<float>(sum / 16.0);
}

}  // namespace

Eigen::Vector3d PrintedBoard::plateSize() const {
  return {(cols + 1) * square + 2 * margin, (rows + 1) * square + 2 * margin, thickness};
}

geometry::OrientedBox PrintedBoard::plate() const {
  geometry::OrientedBox box;
  box.pose = T_robot_board * Eigen::Translation3d(0.0, 0.0, 0.5 * thickness);
  box.half_extents = 0.5 * plateSize();
  return box;
}

std::vector<Eigen::Vector3d> PrintedBoard::corners() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<size_t>(cols * rows));
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const Eigen::Vector3d local((i - 0.5 * (cols - 1)) * square, (j - 0.5 * (rows - 1)) * square,
                                  0.0);
      out.push_back(T_robot_board * local);
    }
  }
  return out;
}

float PrintedBoard::albedoAt(double x, double y) const {
  // Squares: (cols + 1) x (rows + 1), the outer ones beyond the inner corners.
  const double sx = x / square + 0.5 * (cols + 1), sy = y / square + 0.5 * (rows + 1);
  if (sx < 0.0 || sy < 0.0 || sx >= cols + 1 || sy >= rows + 1) return kLightSquare;
  const int ix = static_cast<int>(std::floor(sx)), iy = static_cast<int>(std::floor(sy));
  return (ix + iy) % 2 == 0 ? kDarkSquare : kLightSquare;
}

void renderIr(const RenderImage& render, const geometry::PinholeCamera& camera, const Scene& scene,
              const std::vector<PrintedBoard>& boards, const IrConfig& config, std::mt19937& rng,
              std::vector<std::uint16_t>& out, const ProjectorLight* projector) {
  const size_t n = render.depth.size();
  out.assign(n, 0);
  // Per object id: its albedo, or the board it is printed with.
  std::vector<float> albedo(static_cast<size_t>(scene.objectCount()) + 1, 0.0f);
  std::vector<int> board_of(albedo.size(), -1);
  for (int id = 1; id <= scene.objectCount(); ++id) {
    const Material m = scene.info(static_cast<std::uint16_t>(id)).material;
    albedo[static_cast<size_t>(id)] =
        static_cast<float>(m == Material::kDark ? config.dark_albedo : config.matte_albedo);
  }
  std::vector<Eigen::Isometry3d> board_inverse;
  for (size_t b = 0; b < boards.size(); ++b) {
    if (boards[b].id < board_of.size()) board_of[boards[b].id] = static_cast<int>(b);
    board_inverse.push_back(boards[b].T_robot_board.inverse());
  }
  const auto& rays = camera.robotRays();
  const Eigen::Vector3d& o = camera.origin();
  std::normal_distribution<float> noise(0.0f, static_cast<float>(config.noise_sigma));
  for (size_t i = 0; i < n; ++i) {
    const float z = render.depth[i];
    const std::uint16_t id = render.id[i];
    if (!(z > 0.0f) || id == 0 || id >= albedo.size()) continue;
    const Eigen::Vector3d p = o + static_cast<double>(z) * rays[i].cast<double>();
    float a = albedo[id];
    if (const int b = board_of[id]; b >= 0) {
      const PrintedBoard& board = boards[static_cast<size_t>(b)];
      const Eigen::Vector3d q = board_inverse[static_cast<size_t>(b)] * p;
      // The print is on the top face only; the plate's edges and back are matte.
      if (std::abs(q.z()) < 0.25 * board.thickness) {
        a = printAlbedo(board, board_inverse[static_cast<size_t>(b)], camera, i);
      }
    }
    const double range2 = (p - o).squaredNorm();
    const double lit = projector ? a * projector->light(render, camera, i) : 0.0;
    const double value = config.ambient +
                         config.gain * a * render.cos_incidence[i] / std::max(range2, 0.04) + lit +
                         noise(rng);
    out[i] = static_cast<std::uint16_t>(std::clamp(std::lround(value), 0L, 65535L));
  }
}

}  // namespace cellguard::sim
