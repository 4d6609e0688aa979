# A live depth camera through OpenNI2 (docs/integration-modbus-ros-openni2.md). Optional:
# without libopenni2-dev the folder is skipped and CELLGUARD_HAVE_OPENNI2 stays off.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBOPENNI2 QUIET IMPORTED_TARGET libopenni2)
endif()
if(NOT LIBOPENNI2_FOUND)
  message(STATUS "OpenNI2 not found (apt-get install libopenni2-dev): no openni2 source")
  set(CELLGUARD_HAVE_OPENNI2 OFF CACHE INTERNAL "cellguard_openni2 is built")
  return()
endif()

find_package(Threads REQUIRED)
add_library(cellguard_openni2 openni2_device.cpp openni2_source.cpp)
target_include_directories(cellguard_openni2 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_openni2 PUBLIC cellguard_config_types
                      PRIVATE PkgConfig::LIBOPENNI2 Threads::Threads cellguard_warnings)
# The executable adds CELLGUARD_HAVE_OPENNI2 when this is ON (or: if(TARGET cellguard_openni2)).
set(CELLGUARD_HAVE_OPENNI2 ON CACHE INTERNAL "cellguard_openni2 is built")
message(STATUS "OpenNI2 ${LIBOPENNI2_VERSION}: openni2 source built")
