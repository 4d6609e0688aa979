cellguard_add_test(cellguard_study_report_tests LABEL fast
                   SOURCES study_stats_test.cpp study_report_test.cpp study_outputs_test.cpp
                   LIBS cellguard_study_report opencv_core opencv_imgcodecs)
