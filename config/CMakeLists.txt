add_library(cellguard_config
  yaml_io.cpp
  camera_file.cpp
  extrinsics_file.cpp
  robot_poses.cpp
  cell_config.cpp
  separation_check.cpp
  scenario.cpp
  dataset_info.cpp
  image_format.cpp
)
target_include_directories(cellguard_config PUBLIC ${PROJECT_SOURCE_DIR})
# The config structs come from cellguard_config_types; geometry's code checks cameras, grids,
# robots and reach. perception is linked PRIVATE for one computation only: separationReport()
# (separation_check.cpp), which loading a cell runs, calls perception::requiredSeparation and
# perception::undersizedMessage (perception/separation.cpp, the ISO 13855 sizing of the danger
# zone that the monitor's speed separation shares). Its public header names only the plain
# perception::SeparationReport.
target_link_libraries(cellguard_config PUBLIC cellguard_config_types cellguard_geometry
                      PRIVATE yaml-cpp cellguard_perception cellguard_warnings)
target_compile_definitions(cellguard_config PUBLIC
  CELLGUARD_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
