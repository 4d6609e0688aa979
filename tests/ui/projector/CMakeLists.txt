find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
file(GLOB PROJECTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
cellguard_add_test(cellguard_ui_projector_tests LABEL fast SOURCES ${PROJECTOR_TEST_SOURCES}
                   LIBS cellguard_ui_projector cellguard_config opencv_core opencv_imgproc
                        opencv_imgcodecs)
