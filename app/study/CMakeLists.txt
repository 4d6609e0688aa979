# The paper's user study in closed-loop simulation (docs/study.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The report: study.json, the Markdown table, study.html and the PNG plots from a StudyResult
# (study_result.hpp).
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

# The runs: the operator model, the assembly's robot programs, one run per mode and seed, and the
# study on several threads.
add_library(cellguard_study
  operator_model.cpp
  assembly_plan.cpp
  operator_agent.cpp
  study_run.cpp
  study_batch.cpp
)
target_include_directories(cellguard_study PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/../generated)
target_link_libraries(cellguard_study PUBLIC cellguard_study_report cellguard_run cellguard_sim
                      PRIVATE cellguard_warnings)
