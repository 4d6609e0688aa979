# cellguard_bench: Google Benchmark of the per-frame path against the PCL and OctoMap baselines on
# the same simulator frames (docs/benchmark.md); not a ctest test. Run it with scripts/bench.
find_package(benchmark REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters octree kdtree search segmentation)
find_package(octomap REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_executable(cellguard_bench
  bench_main.cpp
  bench_frames.cpp
  bench_report.cpp
  monitor_bench.cpp
  result_dump.cpp
  baseline_common.cpp
  pcl_baseline.cpp
  octomap_baseline.cpp
  baseline_bench.cpp
)
target_include_directories(cellguard_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_bench PRIVATE cellguard_sim cellguard_perception cellguard_test_pcl cellguard_config
                      pcl_common pcl_filters pcl_octree pcl_kdtree pcl_search pcl_segmentation
                      octomap octomath nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                      benchmark::benchmark cellguard_warnings)
target_compile_definitions(cellguard_bench PRIVATE CELLGUARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The benchmark's smoke run in the test suite (about 15 s): it must run, and every timed frame of
# the cropped PCL and OctoMap baselines must reach cellguard's decision on the empty and changed
# sets (the reach set has one known, explained mismatch: docs/benchmark.md).
add_test(NAME Bench.BaselinesDecideAsCellguardOnTheEmptyAndChangedSets
         COMMAND cellguard_bench --quiet --fail-on-mismatch
                 "--benchmark_filter=^(cellguard|pcl_changed_only_cropped|octomap_cropped)/(empty|changed)/")
set_tests_properties(Bench.BaselinesDecideAsCellguardOnTheEmptyAndChangedSets PROPERTIES
                     ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 300 LABELS slow)
