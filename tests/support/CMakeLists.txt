add_library(cellguard_test_support INTERFACE)
target_include_directories(cellguard_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cellguard_test_support INTERFACE
  CELLGUARD_DATA_DIR="${CELLGUARD_DATA_DIR}"
  CELLGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The PCL reference path of steps 1-3, for the tests and the benchmark only: the Deprojector's
# organized pcl::PointCloud and the Rasteriser's cloud entry point. The monitor never builds a
# cloud, so PCL stays out of cellguard_perception.
find_package(PCL 1.13 REQUIRED COMPONENTS common)
add_library(cellguard_test_pcl STATIC deprojector.cpp cloud_raster.cpp)
target_include_directories(cellguard_test_pcl PUBLIC ${PROJECT_SOURCE_DIR})
# pcl_common carries the headers of pcl::PointCloud, which deprojector.hpp exposes.
target_link_libraries(cellguard_test_pcl PUBLIC cellguard_perception pcl_common
                      PRIVATE cellguard_warnings)
