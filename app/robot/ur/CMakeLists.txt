# The Universal Robots link over RTDE and its dashboard client (docs/integration.md).
find_package(Threads REQUIRED)
add_library(cellguard_ur
  rtde_wire.cpp
  rtde_packages.cpp
  tcp_socket.cpp
  rtde_client.cpp
  dashboard_client.cpp
  ur_modes.cpp
  ur_link.cpp
)
target_include_directories(cellguard_ur PUBLIC ${PROJECT_SOURCE_DIR})
# live_io.hpp needs perception's RobotState and SafetyState; live_config.hpp is a plain struct.
target_link_libraries(cellguard_ur PUBLIC cellguard_perception cellguard_config_types
                      Threads::Threads PRIVATE cellguard_warnings)
