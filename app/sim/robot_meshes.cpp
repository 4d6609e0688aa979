#include "app/sim/robot_meshes.hpp"

#include <stdexcept>
#include <string>

#include "app/sim/stl.hpp"

namespace cellguard::sim {
namespace {

namespace fs = std::filesystem;

bool holdsAny(const fs::path& dir, const std::vector<geometry::UrMeshPlacement>& placements) {
  for (const auto& p : placements)
    if (fs::exists(dir / p.file)) return true;
  return false;
}

std::string fileList(const std::vector<geometry::UrMeshPlacement>& placements) {
  std::string out;
  for (const auto& p : placements) out += (out.empty() ? "" : ", ") + p.file;
  return out;
}

}  // namespace

RobotMeshes::RobotMeshes(const fs::path& dir, geometry::UrModel model, const geometry::DhTable& dh)
    : folder_(dir), dh_(dh), placements_(geometry::urMeshPlacements(model)) {
  if (!fs::is_directory(dir))
    throw std::runtime_error(dir.string() + ": robot mesh folder not found");
  if (!holdsAny(dir, placements_) && holdsAny(dir / "collision", placements_))
    folder_ = dir / "collision";
  for (const auto& p : placements_) {
    const fs::path file = folder_ / p.file;
    if (!fs::exists(file)) {
      throw std::runtime_error(folder_.string() + ": robot mesh " + p.file + " missing (the " +
                               geometry::toString(model) + " needs " + fileList(placements_) + ")");
    }
    meshes_.push_back(loadBinaryStl(file));
  }
}

void RobotMeshes::draw(Scene& scene, std::uint16_t id, const geometry::JointVector& q) const {
  const auto links = geometry::urLinkFrames(dh_, q);
  for (size_t i = 0; i < placements_.size(); ++i) {
    const auto& p = placements_[i];
    scene.addMesh(id, meshes_[i], links[static_cast<size_t>(p.link)] * p.T_link_mesh);
  }
}

size_t RobotMeshes::triangleCount() const {
  size_t n = 0;
  for (const auto& m : meshes_) n += m.vertices.size() / 3;
  return n;
}

}  // namespace cellguard::sim
