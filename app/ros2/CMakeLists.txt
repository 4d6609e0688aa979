# ROS 2 without rclcpp: the ros2 depth/joints source and the ros2 decision publisher speak ROS 2's
# topics and types on plain Eclipse Cyclone DDS (docs/integration.md, "ROS 2"). Optional: without
# Cyclone's C API and its IDL compiler (Debian: cyclonedds-dev cyclonedds-tools) the folder is
# skipped and CELLGUARD_HAVE_ROS2 stays off.
find_package(CycloneDDS QUIET CONFIG)
find_program(CELLGUARD_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CELLGUARD_IDLC)
  message(STATUS "Cyclone DDS or idlc not found (apt-get install cyclonedds-dev "
                 "cyclonedds-tools): no ROS 2 support")
  set(CELLGUARD_HAVE_ROS2 OFF CACHE INTERNAL "cellguard_ros2 is built")
  return()
endif()

# The message types, C code generated from idl/ at build time: idl/pkg/msg/Name.idl gives
# generated/pkg/msg/Name.{h,c} (included as "sensor_msgs/msg/Image.h").
set(ROS2_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/idl)
set(ROS2_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ROS2_MESSAGES builtin_interfaces/msg/Time std_msgs/msg/Header std_msgs/msg/String
    std_msgs/msg/Bool std_msgs/msg/Float32 sensor_msgs/msg/Image sensor_msgs/msg/RegionOfInterest
    sensor_msgs/msg/CameraInfo sensor_msgs/msg/JointState geometry_msgs/msg/Point
    geometry_msgs/msg/Quaternion geometry_msgs/msg/Pose nav_msgs/msg/MapMetaData
    nav_msgs/msg/OccupancyGrid)
set(ROS2_IDL_FILES "")
foreach(message ${ROS2_MESSAGES})
  list(APPEND ROS2_IDL_FILES ${ROS2_IDL_DIR}/${message}.idl)
endforeach()
set(ROS2_GENERATED "")
foreach(message ${ROS2_MESSAGES})
  set(outputs ${ROS2_GEN_DIR}/${message}.c ${ROS2_GEN_DIR}/${message}.h)
  # Every file depends on all IDL files: an included one's change regenerates its includers.
  add_custom_command(OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ROS2_GEN_DIR}
    COMMAND ${CELLGUARD_IDLC} -I ${ROS2_IDL_DIR} -b ${ROS2_IDL_DIR} -o ${ROS2_GEN_DIR}
            ${ROS2_IDL_DIR}/${message}.idl
    DEPENDS ${ROS2_IDL_FILES}
    COMMENT "idlc ${message}.idl"
    VERBATIM)
  list(APPEND ROS2_GENERATED ${outputs})
endforeach()
add_library(cellguard_ros2_msgs STATIC ${ROS2_GENERATED})
target_include_directories(cellguard_ros2_msgs PUBLIC ${ROS2_GEN_DIR})
target_link_libraries(cellguard_ros2_msgs PUBLIC CycloneDDS::ddsc)
set_target_properties(cellguard_ros2_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(Threads REQUIRED)
add_library(cellguard_ros2 ros2_names.cpp ros2_convert.cpp ros2_participant.cpp ros2_source.cpp
            ros2_link.cpp)
target_include_directories(cellguard_ros2 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_ros2 PUBLIC cellguard_perception cellguard_ros2_msgs
                      PRIVATE cellguard_ros_common Threads::Threads cellguard_warnings)
# The executable adds CELLGUARD_HAVE_ROS2 when this is ON (or: if(TARGET cellguard_ros2)).
set(CELLGUARD_HAVE_ROS2 ON CACHE INTERNAL "cellguard_ros2 is built")
message(STATUS "Cyclone DDS ${CycloneDDS_VERSION}: ROS 2 source and link built")
