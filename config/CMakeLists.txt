add_library(cellguard_config
  yaml_io.cpp
  camera_file.cpp
  extrinsics_file.cpp
  robot_poses.cpp
  cell_config.cpp
  separation_check.cpp
  scenario.cpp
  dataset_info.cpp
)
target_include_directories(cellguard_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_config PUBLIC cellguard_geometry cellguard_perception
                      PRIVATE yaml-cpp cellguard_warnings)
target_compile_definitions(cellguard_config PUBLIC
  CELLGUARD_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
