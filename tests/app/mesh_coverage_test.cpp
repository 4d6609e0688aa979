// The monitor's capsule hulls against the true robot, seen as the monitor sees it: UR's collision
// meshes (../shared/data/ur5_description) and the capsules of geometry::RobotModel::bodyAt(q)
// rendered with the simulator's exact renderer from the reference cell's ceiling camera. Every
// pixel that sees the mesh robot must see the capsule robot too, no farther away (silhouette and
// depth covered), and the point it sees on the mesh must lie inside the capsules: then the
// self-filter, which removes what lies inside the (padded) capsules, removes all of the robot the
// camera sees, and the robot zone Z_r drawn around the capsules covers it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "app/sim/renderer.hpp"
#include "app/sim/robot_meshes.hpp"
#include "app/sim/simulator.hpp"
#include "geometry/robot_body.hpp"
#include "geometry/zones.hpp"
#include "tests/app/sim_support.hpp"
#include "tests/support/random_joints.hpp"
#include "tests/support/scratch_dir.hpp"

namespace cellguard::sim {
namespace {

namespace fs = std::filesystem;

const char* kMeshDir = "ur5_description/meshes";

#define REQUIRE_UR5_MESHES()                                                \
  for (const auto& p : geometry::urMeshPlacements(geometry::UrModel::kUR5)) \
  CELLGUARD_REQUIRE_DATA(std::string(kMeshDir) + "/collision/" + p.file)

// The cable connector at the back of the base (tests/geometry/ur5_mesh_test.cpp): 7 vertices
// outside the base capsule, 4-14 mm above the table, up to 110 mm from the base axis, at +y.
bool onBaseConnector(const Eigen::Vector3d& p) {
  return p.z() < 0.015 && p.head<2>().norm() < 0.111 && p.y() > 0.07;
}

struct PoseCoverage {
  int mesh_pixels = 0;          // pixels whose first surface is the mesh robot
  int covered = 0;              // ... where the capsules cover the mesh (silhouette, depth, body)
  int silhouette_miss = 0;      // ... where the ray misses the capsules
  int depth_miss = 0;           // ... where the capsules are hit behind the mesh + tolerance
  int outside_body = 0;         // ... where the seen mesh point lies outside the capsules
  int connector = 0;            // misses on the base's cable connector (expected, inside Z_r)
  float closest_margin = 1e9f;  // smallest mesh depth - capsule depth among covered pixels [m]
  double deepest = -1e9;        // largest signed distance of a seen mesh point to the hull [m]
};

class MeshCoverageTest : public ::testing::Test {
 protected:
  MeshCoverageTest()
      : cell_(test::referenceCell()),
        camera_(cell_.cameras.front()),
        renderer_(camera_),
        model_(cell_.robot),
        grid_(cell_.workspace.grid) {}

  PoseCoverage measure(const geometry::JointVector& q, const RobotMeshes& meshes, float tolerance,
                       bool arm_only) const {
    Scene mesh_scene, capsule_scene;
    meshes.draw(mesh_scene, mesh_scene.addObject("robot", ObjectKind::kRobot, Material::kMatte), q);
    const auto id = capsule_scene.addObject("robot", ObjectKind::kRobot, Material::kMatte);
    const geometry::RobotBody body = model_.bodyAt(q);
    geometry::RobotBody hull = body;
    if (arm_only) hull.links.pop_back();  // the gripper capsule is last
    for (const auto& capsule : hull.links) capsule_scene.addCapsule(id, capsule);
    const geometry::Zones zones = geometry::computeZones(grid_, body, cell_.zones);
    RenderImage m, c;
    renderer_.render(mesh_scene, m);
    renderer_.render(capsule_scene, c);
    PoseCoverage out;
    for (size_t i = 0; i < m.id.size(); ++i) {
      if (m.id[i] == 0) continue;
      ++out.mesh_pixels;
      const Eigen::Vector3d p = camera_.origin() + static_cast<double>(m.depth[i]) *
                                                       camera_.robotRays()[i].cast<double>();
      const bool seen = c.id[i] != 0;
      const double inside = hull.signedDistance(p);
      if (seen && c.depth[i] <= m.depth[i] + tolerance && inside <= tolerance) {
        ++out.covered;
        out.closest_margin = std::min(out.closest_margin, m.depth[i] - c.depth[i]);
        out.deepest = std::max(out.deepest, inside);
        continue;
      }
      if (onBaseConnector(p)) {
        ++out.connector;
        const auto cell = grid_.cellOf(p.x(), p.y());
        EXPECT_TRUE(cell && zones.robot.at(grid_.index(*cell)))
            << "connector outside Z_r at " << p.transpose();
      } else {
        ++(!seen ? out.silhouette_miss : inside > tolerance ? out.outside_body : out.depth_miss);
      }
    }
    return out;
  }

  config::CellConfig cell_;
  geometry::PinholeCamera camera_;
  Renderer renderer_;
  geometry::RobotModel model_;
  geometry::WorkspaceGrid grid_;
};

// 42 poses (q = 0, the scenarios' rest pose and 40 random ones) at the camera's full 512x424.
// Tolerance 0.1 mm: the renderer intersects in float32, whose depth resolution at 2.5 m is
// 0.24 µm and whose intersection formulas lose at most a few µm there, so 0.1 mm only absorbs
// rounding, never geometry (the margin actually measured is millimetres, printed below).
// The only exception is UR's cable connector on the base (see onBaseConnector): it must lie
// inside Z_r, the robot zone of the same pose, and stay a handful of pixels.
TEST_F(MeshCoverageTest, CapsuleHullsCoverTheMeshRobotFromTheCellCamera) {
  REQUIRE_UR5_MESHES();
  const RobotMeshes meshes(test::dataPath(kMeshDir), geometry::UrModel::kUR5,
                           model_.dimensions().dh);
  std::mt19937 rng(23);
  std::vector<geometry::JointVector> poses = {{0, 0, 0, 0, 0, 0},
                                              {0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0}};
  for (int i = 0; i < 40; ++i) poses.push_back(test::randomJoints(rng));
  const float tolerance = 1e-4f;
  // First the monitor's body as it is (with the gripper capsule), then the arm's capsules alone,
  // so that the gripper cannot hide a wrist that sticks out.
  for (bool arm_only : {false, true}) {
    PoseCoverage all;
    for (size_t k = 0; k < poses.size(); ++k) {
      const PoseCoverage c = measure(poses[k], meshes, tolerance, arm_only);
      EXPECT_GT(c.mesh_pixels, 0) << "pose " << k;
      EXPECT_EQ(c.silhouette_miss, 0) << "pose " << k;
      EXPECT_EQ(c.depth_miss, 0) << "pose " << k;
      EXPECT_EQ(c.outside_body, 0) << "pose " << k;
      EXPECT_LE(c.connector, 12) << "pose " << k;
      all.mesh_pixels += c.mesh_pixels;
      all.covered += c.covered;
      all.silhouette_miss += c.silhouette_miss;
      all.depth_miss += c.depth_miss;
      all.connector += c.connector;
      all.outside_body += c.outside_body;
      all.deepest = std::max(all.deepest, c.deepest);
      all.closest_margin = std::min(all.closest_margin, c.closest_margin);
    }
    std::printf(
        "[ coverage ] %s: %zu poses, %d mesh-robot pixels, %d covered (%.3f %%), %d silhouette, "
        "%d depth and %d outside-body misses, %d on the base's cable connector (in Z_r); "
        "capsules at least %.2f mm in front of the mesh, seen mesh points at least %.2f mm "
        "inside\n",
        arm_only ? "arm capsules only" : "bodyAt(q) with gripper", poses.size(), all.mesh_pixels,
        all.covered, 100.0 * all.covered / all.mesh_pixels, all.silhouette_miss, all.depth_miss,
        all.outside_body, all.connector, 1e3 * all.closest_margin, -1e3 * all.deepest);
    EXPECT_EQ(all.covered + all.connector, all.mesh_pixels);
  }
}

// The same meshes drawn by the simulator itself (SimOptions::robot_meshes): the arm's pixels in
// the exact render come from the meshes, and the capsule run renders the same cell otherwise.
TEST_F(MeshCoverageTest, SimulatorDrawsTheArmFromTheMeshFolder) {
  REQUIRE_UR5_MESHES();
  config::ScenarioConfig s = test::scenario("empty_cell");
  s.duration = 0.1;
  SimOptions with_meshes;
  with_meshes.robot_meshes = test::dataPath(kMeshDir);
  Simulator meshed(s, with_meshes), plain(s);
  const SimFrame a = meshed.step(), b = plain.step();
  ASSERT_EQ(meshed.lastScene().meshes().size(), 7u);
  EXPECT_TRUE(plain.lastScene().meshes().empty());
  EXPECT_EQ(meshed.lastScene().capsules().size(), 1u);  // the gripper
  int robot_pixels = 0, differ = 0;
  const auto& ma = meshed.lastRender();
  const auto& pb = plain.lastRender();
  for (size_t i = 0; i < ma.id.size(); ++i) {
    const std::uint16_t id = ma.id[i];
    robot_pixels += id != 0 && meshed.lastScene().info(id).kind == ObjectKind::kRobot;
    differ += ma.depth[i] != pb.depth[i];
  }
  EXPECT_GT(robot_pixels, 1000);
  EXPECT_GT(differ, 500);  // the meshes are slimmer than the capsules
  EXPECT_EQ(a.truth.danger_overlap_cells, b.truth.danger_overlap_cells);
  EXPECT_EQ(a.depth.depth_mm.size(), b.depth.depth_mm.size());
}

// A binary STL with one triangle.
void writeTinyStl(const fs::path& file) {
  std::ofstream out(file, std::ios::binary);
  const char header[80] = {};
  const std::uint32_t count = 1;
  const float data[12] = {0, 0, 1, 0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
  const std::uint16_t attribute = 0;
  out.write(header, sizeof header);
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  out.write(reinterpret_cast<const char*>(data), sizeof data);
  out.write(reinterpret_cast<const char*>(&attribute), sizeof attribute);
}

// Needs no data: a folder without the meshes, one with a file missing, the wrong arm.
TEST(RobotMeshesTest, ClearErrorsForMissingFolderMeshOrModel) {
  const fs::path dir = test::scratchFile("robot_meshes");
  const geometry::DhTable dh = geometry::dimensionsOf(geometry::UrModel::kUR5).dh;
  auto message = [&](const fs::path& folder, geometry::UrModel model) -> std::string {
    try {
      RobotMeshes m(folder, model, dh);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(dir, geometry::UrModel::kUR5).find("not found"), std::string::npos);
  fs::create_directories(dir / "collision");
  writeTinyStl(dir / "collision" / "base.stl");
  writeTinyStl(dir / "collision" / "shoulder.stl");
  // The meshes are looked for in collision/ when the folder itself has none; the message names
  // the folder and the first missing file.
  const std::string missing = message(dir, geometry::UrModel::kUR5);
  EXPECT_NE(missing.find((dir / "collision").string()), std::string::npos) << missing;
  EXPECT_NE(missing.find("upperarm.stl missing"), std::string::npos) << missing;
  EXPECT_NE(message(dir, geometry::UrModel::kUR10).find("ur10"), std::string::npos);
  for (const char* f : {"upperarm", "forearm", "wrist1", "wrist2", "wrist3"})
    writeTinyStl(dir / "collision" / (std::string(f) + ".stl"));
  const RobotMeshes ok(dir, geometry::UrModel::kUR5, dh);
  EXPECT_EQ(ok.folder(), dir / "collision");
  EXPECT_EQ(ok.triangleCount(), 7u);
  SimOptions options;
  options.robot_meshes = dir / "nowhere";
  EXPECT_THROW(Simulator(test::scenario("empty_cell"), options), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cellguard::sim
