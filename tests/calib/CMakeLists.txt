file(GLOB CALIB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
cellguard_add_test(cellguard_calib_tests LABEL fast SOURCES ${CALIB_TEST_SOURCES}
                   LIBS cellguard_calib cellguard_config cellguard_sim opencv_core opencv_imgproc
                        opencv_imgcodecs opencv_calib3d)
