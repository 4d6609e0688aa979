# The live monitor's loop, its status and recording, and the stand-in sources (replay, sim).
# The device sources and robot links live in their own optional folders; the factory that
# picks them by name is compiled into the executable (app/CMakeLists.txt).
find_package(Threads REQUIRED)
add_library(cellguard_live
  live_loop.cpp
  live_status.cpp
  recorder.cpp
  replay_source.cpp
  sim_source.cpp
)
target_include_directories(cellguard_live PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_live PUBLIC cellguard_run cellguard_sim cellguard_dataset
                      nlohmann_json::nlohmann_json Threads::Threads PRIVATE cellguard_warnings)
