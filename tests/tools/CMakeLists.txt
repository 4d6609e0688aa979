# Test tools: fake_ur, a Universal Robots controller stand-in on 127.0.0.1 (RTDE + dashboard).
add_executable(fake_ur
  fake_ur/main.cpp
  fake_ur/options.cpp
  fake_ur/trajectory.cpp
  fake_ur/trajectory_scenario.cpp
  fake_ur/event_log.cpp
  fake_ur/robot_sim.cpp
  fake_ur/rtde_server.cpp
  fake_ur/dashboard_server.cpp
)
target_include_directories(fake_ur PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fake_ur PRIVATE cellguard_ur cellguard_sim nlohmann_json::nlohmann_json
                      cellguard_warnings)
set_target_properties(fake_ur PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/tools)

# Tests that start fake_ur link this: it carries the executable's path as CELLGUARD_FAKE_UR and
# makes sure fake_ur is built first.
add_library(cellguard_fake_ur_path INTERFACE)
target_compile_definitions(cellguard_fake_ur_path INTERFACE
  CELLGUARD_FAKE_UR="$<TARGET_FILE:fake_ur>")
add_dependencies(cellguard_fake_ur_path fake_ur)
