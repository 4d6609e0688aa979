# The study's report from hand-made results (fast), and its closed-loop runs (slow: the command's
# test renders and monitors about 150 s of the cell).
cellguard_add_test(cellguard_study_report_tests LABEL fast
                   SOURCES study_stats_test.cpp study_report_test.cpp study_outputs_test.cpp
                   LIBS cellguard_study_report opencv_core opencv_imgcodecs)
cellguard_add_test(cellguard_study_tests LABEL slow
  SOURCES study_run_test.cpp
  LIBS cellguard_study)
target_compile_definitions(cellguard_study_tests PRIVATE CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
add_dependencies(cellguard_study_tests cellguard)
