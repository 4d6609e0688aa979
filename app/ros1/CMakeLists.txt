# ROS 1 (roscpp from Debian): the ros1 depth/joints source and the ros1 decision publisher
# (docs/integration-modbus-ros-openni2.md). Optional: without roscpp and the message packages
# (Debian: libroscpp-dev libsensor-msgs-dev libstd-msgs-dev libnav-msgs-dev) the folder is
# skipped and CELLGUARD_HAVE_ROS1 stays off.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ROSCPP QUIET IMPORTED_TARGET roscpp sensor_msgs std_msgs nav_msgs)
endif()
if(NOT ROSCPP_FOUND)
  message(STATUS "roscpp or its messages not found (apt-get install libroscpp-dev "
                 "libsensor-msgs-dev libstd-msgs-dev libnav-msgs-dev): no ROS 1 support")
  set(CELLGUARD_HAVE_ROS1 OFF CACHE INTERNAL "cellguard_ros1 is built")
  return()
endif()

find_package(Threads REQUIRED)
add_library(cellguard_ros1 ros1_convert.cpp ros1_node.cpp ros1_source.cpp ros1_link.cpp)
target_include_directories(cellguard_ros1 PUBLIC ${PROJECT_SOURCE_DIR})
# ros1_convert.hpp exposes the message types, so the ROS headers are public.
target_link_libraries(cellguard_ros1 PUBLIC cellguard_perception PkgConfig::ROSCPP
                      PRIVATE cellguard_ros_common Threads::Threads cellguard_warnings)
# The executable adds CELLGUARD_HAVE_ROS1 when this is ON (or: if(TARGET cellguard_ros1)).
set(CELLGUARD_HAVE_ROS1 ON CACHE INTERNAL "cellguard_ros1 is built")
message(STATUS "roscpp ${ROSCPP_roscpp_VERSION}: ROS 1 source and link built")
