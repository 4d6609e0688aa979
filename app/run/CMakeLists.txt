# Offline processing, evaluation against truth, the report and overlays (docs/processing.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)

# The report's web files (app/report/), embedded at build time so that report.html opens from disk.
set(report_dir ${PROJECT_SOURCE_DIR}/app/report)
set(report_assets
  ${report_dir}/vendor/uplot/uPlot.iife.min.js
  ${report_dir}/vendor/uplot/uPlot.min.css
  ${report_dir}/web/charts.js
  ${report_dir}/web/report.js
  ${report_dir}/web/report.css)
set(report_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cpp)
list(JOIN report_assets "|" report_assets_arg)  # a ';' would split the command's argument
add_custom_command(OUTPUT ${report_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${report_assets_cpp}" "-DFILES=${report_assets_arg}"
          -P ${report_dir}/embed.cmake
  DEPENDS ${report_assets} ${report_dir}/embed.cmake
  COMMENT "Embedding the report's web files" VERBATIM)

add_library(cellguard_run
  ${report_assets_cpp}
  cluster_log.cpp
  evaluation.cpp
  evaluation_index.cpp
  evaluation_table.cpp
  histogram.cpp
  event_log.cpp
  frame_log.cpp
  overlay.cpp
  process_dataset.cpp
  report_format.cpp
  report_data.cpp
  report_html.cpp
  report_verdict.cpp
  runner.cpp
  summary.cpp
)
target_include_directories(cellguard_run PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(cellguard_run
  PUBLIC cellguard_dataset cellguard_config cellguard_perception cellguard_ui
         nlohmann_json::nlohmann_json
         opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs opencv_videoio pcl_io pcl_common cellguard_warnings)

# Scenario runs: the simulator in the loop with a Runner (demo, evaluate).
add_library(cellguard_run_sim scenario_run.cpp)
target_link_libraries(cellguard_run_sim PUBLIC cellguard_run cellguard_sim PRIVATE cellguard_warnings)
