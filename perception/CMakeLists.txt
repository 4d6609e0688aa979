# The per-frame safety monitor. It needs no PCL: the PCL reference path (the Deprojector's
# organized cloud and the Rasteriser's cloud entry point) is cellguard_test_pcl in tests/support,
# for the tests and the benchmark. OctoMap stays private: no public header includes it. The config
# structs it takes (*_config.hpp) are the header-only cellguard_config_types (top CMakeLists.txt).
find_package(octomap REQUIRED)

add_library(cellguard_perception
  background_model.cpp
  buttons.cpp
  camera_fusion.cpp
  camera_stage.cpp
  change_detection.cpp
  decision.cpp
  fail_safe.cpp
  grid_clusterer.cpp
  height_raster.cpp
  height_raster_setup.cpp
  joint_history.cpp
  mixed_pixels.cpp
  octomap_file.cpp
  model_stage.cpp
  monitor.cpp
  monitor_decide.cpp
  region_stage.cpp
  region_stillness.cpp
  robot_stage.cpp
  row_locate.cpp
  safety_state.cpp
  scene_checks.cpp
  scene_stage.cpp
  self_filter.cpp
  separation.cpp
  unseen_flood.cpp
)
target_include_directories(cellguard_perception PUBLIC ${PROJECT_SOURCE_DIR})
# row_locate.cpp passes GCC vectors by value between inlined helpers of its own; GCC's note that
# AVX changes how 32-byte vectors are passed between functions concerns calls across files.
set_source_files_properties(row_locate.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_link_libraries(cellguard_perception
  PUBLIC cellguard_config_types cellguard_geometry
  PRIVATE octomap octomath cellguard_warnings)
