// config/cells/engine_assembly_2cam.yaml is engine_assembly.yaml with a second camera: the two
// files must not drift apart.
#include <gtest/gtest.h>

#include "config/cell_config.hpp"

namespace cellguard::config {
namespace {

TEST(EngineCells, TheTwoCameraCellIsTheEngineCellPlusOneCamera) {
  const CellConfig one = loadCellConfig(shippedConfig("cells/engine_assembly.yaml"));
  const CellConfig two = loadCellConfig(shippedConfig("cells/engine_assembly_2cam.yaml"));
  ASSERT_EQ(one.cameras.size(), 1u);
  ASSERT_EQ(two.cameras.size(), 2u);
  EXPECT_NE(one.name, two.name);

  // Everything but the name and the cameras, compared through the resolved YAML (every field).
  CellConfig same = two;
  same.name = one.name;
  same.source = one.source;
  same.cameras = one.cameras;
  EXPECT_EQ(toYaml(same), toYaml(one));

  // The ceiling camera is the same one; the second is a Kinect V2 like it, at 30 Hz.
  same.cameras = {two.cameras[0]};
  EXPECT_EQ(toYaml(same), toYaml(one));
  const geometry::CameraConfig& a = two.cameras[0];
  const geometry::CameraConfig& b = two.cameras[1];
  EXPECT_NE(a.name, b.name);
  EXPECT_EQ(b.intrinsics.width, 512);
  EXPECT_EQ(b.intrinsics.height, 424);
  EXPECT_EQ(b.intrinsics.fx, a.intrinsics.fx);
  EXPECT_EQ(b.intrinsics.fy, a.intrinsics.fy);
  EXPECT_EQ(b.intrinsics.cx, a.intrinsics.cx);
  EXPECT_EQ(b.intrinsics.cy, a.intrinsics.cy);
  EXPECT_EQ(b.intrinsics.distortion, a.intrinsics.distortion);
  EXPECT_EQ(b.rate_hz, 30.0);
  EXPECT_FALSE(b.T_robot_camera.isApprox(a.T_robot_camera));
}

}  // namespace
}  // namespace cellguard::config
