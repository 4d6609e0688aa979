# `cellguard config CELL --coverage OUT.png`: the cameras' coverage map (docs/config.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(cellguard_coverage
  coverage_poses.cpp
  coverage_image.cpp
  coverage_run.cpp
)
target_include_directories(cellguard_coverage PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(cellguard_coverage PUBLIC cellguard_config cellguard_geometry
                      PRIVATE cellguard_sim opencv_core opencv_imgproc opencv_imgcodecs
                              cellguard_warnings)
