# The user study's report: study.json, the Markdown table, study.html and the PNG plots from a
# StudyResult (study_result.hpp).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(cellguard_study_report
  study_result.cpp
  study_stats.cpp
  study_summary.cpp
  study_format.cpp
  study_table.cpp
  study_json.cpp
  study_canvas.cpp
  study_chart_parts.cpp
  study_plots.cpp
  study_sweep_plot.cpp
  study_html.cpp
  study_report.cpp
)
target_include_directories(cellguard_study_report PUBLIC ${PROJECT_SOURCE_DIR})
# opencv_core is public: study_canvas.hpp holds a cv::Mat.
target_link_libraries(cellguard_study_report
  PUBLIC nlohmann_json::nlohmann_json opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs cellguard_warnings)
