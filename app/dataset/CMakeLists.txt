# Dataset folders: the reader `process` uses and the writer the simulator and the live recorder
# share (docs/simulator.md, "Dataset layout"). No simulator dependency.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)

add_library(cellguard_dataset
  csv.cpp
  dataset_reader.cpp
  dataset_writer.cpp
  live_inputs.cpp
  pcd_header.cpp
)
target_include_directories(cellguard_dataset PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${PCL_INCLUDE_DIRS} ${PROJECT_BINARY_DIR}/app/generated)
target_link_libraries(cellguard_dataset
  PUBLIC cellguard_config cellguard_geometry cellguard_perception
  PRIVATE opencv_core opencv_imgcodecs pcl_io pcl_common cellguard_warnings)
