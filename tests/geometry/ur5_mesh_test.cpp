// geometry::urLinkFrames and urMeshPlacements (the ROS link chain and UR's mesh placements), and
// the capsule body against UR's own collision meshes (../shared/data/ur5_description): the hulls
// the monitor uses must contain the real robot.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/robot_body.hpp"
#include "geometry/ur_link_frames.hpp"
#include "tests/support/data.hpp"
#include "tests/support/random_joints.hpp"

namespace cellguard::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::randomJoints;

std::vector<Eigen::Vector3d> readBinaryStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[80];
  std::uint32_t count = 0;
  in.read(header, sizeof header);
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  std::vector<std::tuple<float, float, float>> vertices;
  for (std::uint32_t i = 0; i < count && in; ++i) {
    float values[12];
    std::uint16_t attribute = 0;
    in.read(reinterpret_cast<char*>(values), sizeof values);
    in.read(reinterpret_cast<char*>(&attribute), sizeof attribute);
    for (int v = 0; v < 3; ++v) {
      vertices.emplace_back(values[3 + 3 * v], values[4 + 3 * v], values[5 + 3 * v]);
    }
  }
  if (!in) throw std::runtime_error("truncated STL: " + path);
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<Eigen::Vector3d> out;
  out.reserve(vertices.size());
  for (const auto& [x, y, z] : vertices) out.emplace_back(x, y, z);
  return out;
}

Eigen::Vector3d vec(const YAML::Node& n, const char* a, const char* b, const char* c) {
  return Eigen::Vector3d(n[a].as<double>(), n[b].as<double>(), n[c].as<double>());
}

// The link frames as ROS builds them from default_kinematics.yaml: every joint is
// T(xyz, rpy) * Rz(q_i) from base_link_inertia (UR's DH base frame, the identity here).
std::array<Eigen::Isometry3d, 7> yamlLinkFrames(const YAML::Node& kinematics,
                                                const JointVector& q) {
  const char* joints[6] = {"shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3"};
  std::array<Eigen::Isometry3d, 7> frames;
  frames[0] = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < 6; ++i) {
    const YAML::Node j = kinematics[joints[i]];
    frames[i + 1] = frames[i] * urdfOrigin(vec(j, "x", "y", "z"), vec(j, "roll", "pitch", "yaw")) *
                    Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ());
  }
  return frames;
}

// The mesh's pose in the robot frame at q.
Eigen::Isometry3d meshPose(const UrMeshPlacement& p, const JointVector& q) {
  const UrKinematics dh(dimensionsOf(UrModel::kUR5).dh);
  return urLinkFrames(dh.dh(), q)[static_cast<size_t>(p.link)] * p.T_link_mesh;
}

// Without any data: the ROS chain is the DH chain with fixed rotations, so the link origins are
// DH origins, joint by joint, and the last link is the flange.
TEST(UrLinkFramesTest, OriginsAreTheDhOriginsForEveryModel) {
  std::mt19937 rng(3);
  const size_t dh_index[7] = {0, 1, 1, 2, 4, 5, 6};
  for (const auto& name : urModelNames()) {
    const UrKinematics dh(dimensionsOf(*parseUrModel(name)).dh);
    for (int trial = 0; trial < 20; ++trial) {
      const JointVector q = randomJoints(rng);
      const auto ros = urLinkFrames(dh.dh(), q);
      const auto f = dh.linkFrames(q);
      for (size_t i = 0; i < 7; ++i)
        EXPECT_LT((ros[i].translation() - f[dh_index[i]].translation()).norm(), 1e-12)
            << name << " link " << i;
      EXPECT_TRUE(ros[6].isApprox(f[6], 1e-12)) << name;
    }
  }
}

TEST(UrLinkFramesTest, MeshPlacementsOnlyForTheUr5) {
  const auto p = urMeshPlacements(UrModel::kUR5);
  ASSERT_EQ(p.size(), kUrLinkCount);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(static_cast<size_t>(p[i].link), i);
  EXPECT_EQ(p[0].file, "base.stl");
  EXPECT_EQ(p[6].file, "wrist3.stl");
  try {
    urMeshPlacements(UrModel::kUR10e);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ur10e"), std::string::npos) << e.what();
  }
}

// A URDF rpy is fixed-axis x, then y, then z.
TEST(UrLinkFramesTest, UrdfOriginIsFixedAxisRollPitchYaw) {
  const Eigen::Isometry3d t =
      urdfOrigin(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(kPi / 2, 0, kPi / 2));
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  // Roll turns y to z; yaw then turns x to y.
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

class Ur5MeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string dir = "ur5_description/meshes/collision/";
    for (const auto& p : urMeshPlacements(UrModel::kUR5)) CELLGUARD_REQUIRE_DATA(dir + p.file);
    for (const char* f : {"default_kinematics", "physical_parameters", "visual_parameters"})
      CELLGUARD_REQUIRE_DATA(std::string("ur5_description/config/") + f + ".yaml");
    for (const auto& p : urMeshPlacements(UrModel::kUR5))
      meshes_.push_back(readBinaryStl(test::dataPath(dir + p.file).string()));
  }
  static YAML::Node config(const std::string& name) {
    return YAML::LoadFile(test::dataPath("ur5_description/config/" + name + ".yaml").string());
  }

  std::vector<std::vector<Eigen::Vector3d>> meshes_;
};

// geometry::urLinkFrames is the chain ROS builds from UR's own default_kinematics.yaml (whose
// angles are rounded to 1e-9 rad).
TEST_F(Ur5MeshTest, LinkFramesAreTheRosChain) {
  const YAML::Node kinematics = config("default_kinematics")["kinematics"];
  const UrKinematics dh(dimensionsOf(UrModel::kUR5).dh);
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = randomJoints(rng);
    const auto ours = urLinkFrames(dh.dh(), q);
    const auto ros = yamlLinkFrames(kinematics, q);
    for (size_t i = 0; i < 7; ++i) {
      EXPECT_LT((ours[i].translation() - ros[i].translation()).norm(), 1e-8) << i;
      EXPECT_LT((ours[i].linear() - ros[i].linear()).norm(), 1e-8) << i;
    }
  }
}

// The tabulated mesh offsets are ur_description's UR5 parameters.
TEST_F(Ur5MeshTest, MeshPlacementsUseUrDescriptionOffsets) {
  const YAML::Node offsets = config("physical_parameters")["offsets"];
  const YAML::Node visual = config("visual_parameters")["mesh_files"];
  const auto p = urMeshPlacements(UrModel::kUR5);
  EXPECT_DOUBLE_EQ(p[2].T_link_mesh.translation().z(), offsets["shoulder_offset"].as<double>());
  EXPECT_DOUBLE_EQ(p[3].T_link_mesh.translation().z(), offsets["elbow_offset"].as<double>());
  EXPECT_DOUBLE_EQ(p[4].T_link_mesh.translation().z(),
                   visual["wrist_1"]["visual_offset"].as<double>());
  EXPECT_DOUBLE_EQ(p[5].T_link_mesh.translation().z(),
                   visual["wrist_2"]["visual_offset"].as<double>());
  EXPECT_DOUBLE_EQ(p[6].T_link_mesh.translation().z(),
                   visual["wrist_3"]["visual_offset"].as<double>());
  const char* names[7] = {"base",    "shoulder", "upper_arm", "forearm",
                          "wrist_1", "wrist_2",  "wrist_3"};
  for (size_t i = 0; i < 7; ++i) {
    const std::string mesh = visual[names[i]]["collision"]["mesh"].as<std::string>();
    EXPECT_EQ(mesh, "package://ur_description/meshes/ur5/collision/" + p[i].file);
  }
}

struct Coverage {
  size_t inside = 0;
  size_t total = 0;
  double worst = -1.0;  // largest signed distance of a vertex [m]
};

Coverage coverage(const RobotBody& body, const std::vector<Eigen::Vector3d>& vertices,
                  const Eigen::Isometry3d& pose) {
  Coverage c;
  for (const auto& v : vertices) {
    const double d = body.signedDistance(pose * v);
    c.inside += d <= 0.0 ? 1 : 0;
    c.worst = std::max(c.worst, d);
  }
  c.total = vertices.size();
  return c;
}

// The check that the monitor's hull contains the real robot: every moving link's collision mesh
// (shoulder ... wrist 3) lies inside the capsules, for many poses. (The rendered check, pixel by
// pixel from the cell's camera, is tests/app/mesh_coverage_test.cpp.)
TEST_F(Ur5MeshTest, CapsulesContainTheMovingLinks) {
  std::mt19937 rng(5);
  std::vector<JointVector> poses = {{0, 0, 0, 0, 0, 0}, {0, -kPi / 2, 0, -kPi / 2, 0, 0}};
  for (int i = 0; i < 30; ++i) poses.push_back(randomJoints(rng));
  const RobotModel model(RobotConfig{});
  const auto placements = urMeshPlacements(UrModel::kUR5);
  for (const auto& q : poses) {
    const RobotBody body = model.bodyAt(q);
    Coverage all;
    std::string detail;
    for (size_t m = 1; m < meshes_.size(); ++m) {
      const auto& p = placements[m];
      const Coverage c = coverage(body, meshes_[m], meshPose(p, q));
      all.inside += c.inside;
      all.total += c.total;
      detail += " " + p.file + " " + std::to_string(c.inside) + "/" + std::to_string(c.total) +
                " worst " + std::to_string(c.worst) + ";";
    }
    EXPECT_GE(static_cast<double>(all.inside), 0.999 * static_cast<double>(all.total)) << detail;
  }
}

// The base is all inside but for the cable connector, a lug at the back of the base that reaches
// 110 mm from the base axis, 4-14 mm above the table. It never moves (so it is background) and it
// lies well inside Z_r, whose radius around the base is base_radius + ω.
TEST_F(Ur5MeshTest, CapsulesContainTheBaseButItsCableConnector) {
  const RobotModel model(RobotConfig{});
  const RobotBody body = model.bodyAt({0, 0, 0, 0, 0, 0});
  const Eigen::Isometry3d pose = meshPose(urMeshPlacements(UrModel::kUR5)[0], {});
  size_t connector = 0;
  for (const auto& v : meshes_[0]) {
    const Eigen::Vector3d w = pose * v;
    if (body.signedDistance(w) <= 0.0) continue;
    ++connector;
    EXPECT_LT(w.z(), 0.015) << w.transpose();
    EXPECT_LT(w.head<2>().norm(), 0.111) << w.transpose();
    EXPECT_GT(w.y(), 0.07) << w.transpose();
  }
  EXPECT_LE(connector, 10u) << "of " << meshes_[0].size();
}

}  // namespace
}  // namespace cellguard::geometry
