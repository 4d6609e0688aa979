# The Modbus TCP server a PLC polls (docs/integration-modbus-ros-openni2.md). Optional: without
# libmodbus (Debian: libmodbus-dev) the folder is skipped and CELLGUARD_HAVE_MODBUS stays off.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBMODBUS QUIET IMPORTED_TARGET libmodbus)
endif()
if(NOT LIBMODBUS_FOUND)
  message(STATUS "libmodbus not found (apt-get install libmodbus-dev): no Modbus link")
  set(CELLGUARD_HAVE_MODBUS OFF CACHE INTERNAL "cellguard_modbus is built")
  return()
endif()

find_package(Threads REQUIRED)
add_library(cellguard_modbus modbus_map.cpp modbus_server.cpp modbus_link.cpp)
target_include_directories(cellguard_modbus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_modbus PUBLIC cellguard_config_types
                      PRIVATE PkgConfig::LIBMODBUS Threads::Threads cellguard_warnings)
# The executable adds CELLGUARD_HAVE_MODBUS when this is ON (or: if(TARGET cellguard_modbus)).
set(CELLGUARD_HAVE_MODBUS ON CACHE INTERNAL "cellguard_modbus is built")
message(STATUS "libmodbus ${LIBMODBUS_VERSION}: Modbus link built")
