file(GLOB GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
cellguard_add_test(cellguard_geometry_tests LABEL fast SOURCES ${GEOMETRY_TEST_SOURCES} LIBS cellguard_geometry)

# The camera tests cross-check projection against OpenCV when it is installed.
find_package(OpenCV QUIET COMPONENTS core calib3d)
if(OpenCV_FOUND)
  target_link_libraries(cellguard_geometry_tests PRIVATE opencv_core opencv_calib3d)
  target_compile_definitions(cellguard_geometry_tests PRIVATE CELLGUARD_HAVE_OPENCV=1)
endif()

# The kinematics and robot body tests read ur_description YAML files from the data folder.
target_link_libraries(cellguard_geometry_tests PRIVATE yaml-cpp)
