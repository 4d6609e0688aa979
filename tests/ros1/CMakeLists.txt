# ROS 1 tests against a real roscore (started by the tests on a free loopback port).
if(TARGET cellguard_ros1)
  find_program(ROSCORE_PROGRAM roscore)
  if(NOT ROSCORE_PROGRAM)
    message(STATUS "roscore not found (apt-get install ros-core-dev): ROS 1 tests skipped")
    return()
  endif()
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  # Slow: the tests that start roscore; the message conversion tests are fast.
  cellguard_add_test(cellguard_ros1_tests LABEL slow EXCEPT Ros1Convert.*
    SOURCES ros1_convert_test.cpp ros1_source_test.cpp ros1_link_test.cpp
    LIBS cellguard_ros1 opencv_core opencv_imgcodecs Threads::Threads)
endif()
