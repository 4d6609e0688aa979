find_package(PCL 1.13 REQUIRED COMPONENTS common io)
file(GLOB RUN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# Slow: the tests that simulate a dataset first (bad input, process, scenario runs) or process the
# real recordings, and the overlay video tests (they run FFmpeg's encoder threads, which the
# sanitizer build of the fast tests has not been checked against); the evaluation, histogram,
# truth CSV and report tests are fast.
cellguard_add_test(cellguard_run_tests LABEL fast
                   EXCEPT BadInputTest.* ProcessTest.* ScenarioRunTest.* RealDataTest.* OverlayVideoTest.*
                          MultiCameraScenario.*
                   SOURCES ${RUN_TEST_SOURCES} run_support.cpp
                   LIBS cellguard_run cellguard_run_sim cellguard_sim cellguard_config opencv_core opencv_imgcodecs opencv_videoio
                   pcl_io pcl_common)
