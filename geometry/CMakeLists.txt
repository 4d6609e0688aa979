add_library(cellguard_geometry
  camera.cpp
  grid.cpp
  mask.cpp
  convex_hull.cpp
  kinematics.cpp
  robot_body.cpp
  robot_hull.cpp
  ur_link_frames.cpp
  ur_stopping.cpp
  reach.cpp
  zones.cpp
  identity.cpp
  coverage.cpp
)
target_include_directories(cellguard_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_geometry PUBLIC cellguard_config_types Eigen3::Eigen
                      PRIVATE fcl cellguard_warnings)
