# Camera, hand-eye and projector calibration (docs/calibration.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs aruco)
add_library(cellguard_calib
  board.cpp
  intrinsics.cpp
  coverage.cpp
  board_pose.cpp
  hand_eye.cpp
  hand_eye_refine.cpp
  projector.cpp
  table_check.cpp
  touch_points.cpp
  apriltag.cpp
  least_squares.cpp
  charuco.cpp
  visp_camera.cpp
  robot_check.cpp
  camera_agreement.cpp
  steps_intrinsics.cpp
  steps_extrinsics.cpp
  steps_projector.cpp
  steps_check.cpp
  wizard.cpp
)
target_include_directories(cellguard_calib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_calib
  PUBLIC cellguard_geometry cellguard_config Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc opencv_calib3d opencv_imgcodecs opencv_aruco cellguard_warnings)
