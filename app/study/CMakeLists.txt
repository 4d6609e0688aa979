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
)
target_include_directories(cellguard_study_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_study_report
  PUBLIC nlohmann_json::nlohmann_json opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs cellguard_warnings)
