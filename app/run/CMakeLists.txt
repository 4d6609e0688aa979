# Offline processing, evaluation against truth, the report and overlays (docs/processing.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)

add_library(cellguard_run
  cluster_log.cpp
  evaluation.cpp
  evaluation_table.cpp
  histogram.cpp
  event_log.cpp
  frame_log.cpp
  overlay.cpp
  process_dataset.cpp
  report_html.cpp
  runner.cpp
  summary.cpp
)
target_include_directories(cellguard_run PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(cellguard_run
  PUBLIC cellguard_dataset cellguard_config cellguard_perception nlohmann_json::nlohmann_json
         opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs opencv_videoio pcl_io pcl_common cellguard_warnings)

# Scenario runs: the simulator in the loop with a Runner (demo, evaluate).
add_library(cellguard_run_sim scenario_run.cpp)
target_link_libraries(cellguard_run_sim PUBLIC cellguard_run cellguard_sim PRIVATE cellguard_warnings)
