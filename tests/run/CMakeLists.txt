find_package(PCL 1.13 REQUIRED COMPONENTS common io)
file(GLOB RUN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
cellguard_add_test(cellguard_run_tests LABEL fast EXCEPT ProcessTest.* ScenarioRunTest.* RealDataTest.* SOURCES ${RUN_TEST_SOURCES} run_support.cpp
                   LIBS cellguard_run cellguard_run_sim cellguard_sim cellguard_config opencv_core opencv_imgcodecs
                   pcl_io pcl_common)
