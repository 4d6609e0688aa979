find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM APP_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/coverage_command_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cameras_command_test.cpp)
# Slow: the scenario tests, each of which simulates a whole scenario.
cellguard_add_test(cellguard_app_tests LABEL fast EXCEPT ScenariosTest.* CalibrationScene.* SOURCES ${APP_TEST_SOURCES} LIBS cellguard_sim
                   cellguard_config cellguard_calib opencv_core opencv_imgcodecs)
target_include_directories(cellguard_app_tests PRIVATE ${OpenCV_INCLUDE_DIRS})

# Slow: runs the cellguard executable (`cellguard config CELL --coverage OUT.png`).
cellguard_add_test(cellguard_coverage_command_tests LABEL slow SOURCES coverage_command_test.cpp
                   LIBS opencv_core opencv_imgcodecs)
target_include_directories(cellguard_coverage_command_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(cellguard_coverage_command_tests cellguard)
target_compile_definitions(cellguard_coverage_command_tests PRIVATE
                           CELLGUARD_EXE="$<TARGET_FILE:cellguard>")

# Runs the cellguard executable: `cellguard simulate` (3 s of the two-camera cell) and
# `cellguard calibrate cameras` on it.
cellguard_add_test(cellguard_cameras_command_tests LABEL slow SOURCES cameras_command_test.cpp
                   LIBS cellguard_config)
add_dependencies(cellguard_cameras_command_tests cellguard)
target_compile_definitions(cellguard_cameras_command_tests PRIVATE
                           CELLGUARD_EXE="$<TARGET_FILE:cellguard>")

# Google Benchmark of the simulator's per-frame cost; not a ctest test, and not in the sanitizer
# build. Run: build-sim/tests/app/cellguard_sim_bench
if(CELLGUARD_SANITIZE)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(cellguard_sim_bench sim_bench.cpp)
target_include_directories(cellguard_sim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_sim_bench PRIVATE cellguard_sim cellguard_config benchmark::benchmark
                      cellguard_warnings)
target_compile_definitions(cellguard_sim_bench PRIVATE CELLGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CELLGUARD_DATA_DIR="${CELLGUARD_DATA_DIR}")
