# ROS 2 tests over Cyclone DDS on a loopback-only configuration (loopback_dds.hpp): the message
# layout against ROS 2's definitions, and `cellguard monitor --source ros2:... --robot ros2`
# against cellguard_ros2_peer, a plain DDS program built from the same IDL that plays a recorded
# dataset and records what the link publishes.
if(TARGET cellguard_ros2)
  add_executable(cellguard_ros2_peer ros2_peer.cpp)
  target_include_directories(cellguard_ros2_peer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(cellguard_ros2_peer PRIVATE cellguard_ros2_msgs cellguard_dataset
                        cellguard_config cellguard_warnings)
  # Slow: the test that simulates a dataset and runs the executable against the peer.
  cellguard_add_test(cellguard_ros2_tests LABEL fast EXCEPT Ros2Monitor.*
    SOURCES ros2_types_test.cpp ros2_monitor_test.cpp
    LIBS cellguard_ros2 Threads::Threads)
  add_dependencies(cellguard_ros2_tests cellguard cellguard_ros2_peer)
  target_compile_definitions(cellguard_ros2_tests PRIVATE
    CELLGUARD_EXE="$<TARGET_FILE:cellguard>"
    CELLGUARD_ROS2_PEER="$<TARGET_FILE:cellguard_ros2_peer>")
endif()
