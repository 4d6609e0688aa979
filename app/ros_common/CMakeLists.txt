# What ROS 1 (app/ros1) and ROS 2 (app/ros2) share: the conversions between their messages'
# contents and cellguard's types, on plain views of the fields (no ROS or DDS headers here).
add_library(cellguard_ros_common ros_convert.cpp)
target_include_directories(cellguard_ros_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_ros_common PUBLIC cellguard_perception cellguard_geometry
                      PRIVATE cellguard_warnings)
set_target_properties(cellguard_ros_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
