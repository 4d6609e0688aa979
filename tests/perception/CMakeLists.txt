find_package(PCL 1.13 REQUIRED COMPONENTS common segmentation kdtree search)
file(GLOB PERCEPTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
cellguard_add_test(cellguard_perception_tests LABEL fast
  SOURCES ${PERCEPTION_TEST_SOURCES} monitor_fixture.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/synthetic_scene.cpp
  LIBS cellguard_perception cellguard_test_pcl cellguard_config pcl_segmentation pcl_kdtree pcl_search)
