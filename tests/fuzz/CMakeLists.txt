# Fuzz harnesses of every reader of outside bytes (docs/testing.md, "Fuzzing").
#
# CELLGUARD_FUZZ=ON (clang only, build-fuzz/, scripts/fuzz): one libFuzzer executable per harness,
# fuzz_<name>, all under the target cellguard_fuzz. The libraries they link are compiled with
# -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt).
# Normal build: cellguard_fuzz_replay_tests (label fast) compiles every harness into one gtest
# binary that feeds it each file of corpus/<name>/ and regressions/<name>/, so that every crash
# found stays fixed without clang.

# harness name -> the libraries it needs
set(fuzz_harnesses pcd depth_png depth_tiff frames_csv joints_csv truth_csv live_inputs_csv
                   dataset_yaml cell_yaml scenario_yaml camera_file extrinsics visp_xml
                   background_bt rtde)
set(fuzz_libs_pcd cellguard_dataset)
set(fuzz_libs_depth_png cellguard_dataset)
set(fuzz_libs_depth_tiff cellguard_dataset)
set(fuzz_libs_frames_csv cellguard_dataset)
set(fuzz_libs_joints_csv cellguard_dataset)
set(fuzz_libs_truth_csv cellguard_dataset)
set(fuzz_libs_live_inputs_csv cellguard_dataset)
set(fuzz_libs_dataset_yaml cellguard_config)
set(fuzz_libs_cell_yaml cellguard_config)
set(fuzz_libs_scenario_yaml cellguard_config)
set(fuzz_libs_camera_file cellguard_config)
set(fuzz_libs_extrinsics cellguard_config)
set(fuzz_libs_background_bt cellguard_perception)
set(fuzz_libs_rtde cellguard_ur)
# The ViSP reader is one file of cellguard_calib, which otherwise needs most of OpenCV: the fuzz
# build compiles that file alone into its harness.
set(fuzz_libs_visp_xml cellguard_geometry)
set(fuzz_extra_visp_xml ${PROJECT_SOURCE_DIR}/calib/visp_camera.cpp)
if(TARGET cellguard_modbus)
  # libmodbus's imported target is local to the folder that found it: find it here too.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBMODBUS_FUZZ REQUIRED IMPORTED_TARGET libmodbus)
  list(APPEND fuzz_harnesses modbus)
  set(fuzz_libs_modbus cellguard_modbus PkgConfig::LIBMODBUS_FUZZ)
endif()

if(CELLGUARD_FUZZ)
  add_custom_target(cellguard_fuzz)
  foreach(name ${fuzz_harnesses})
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_support.cpp ${fuzz_extra_${name}})
    target_compile_definitions(fuzz_${name} PRIVATE CELLGUARD_FUZZ_LIBFUZZER)
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libs_${name}} cellguard_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(cellguard_fuzz fuzz_${name})
  endforeach()
  return()
endif()

set(replay_sources fuzz_replay_test.cpp fuzz_support.cpp)
set(replay_libs "")
foreach(name ${fuzz_harnesses})
  list(APPEND replay_sources fuzz_${name}.cpp)
  list(APPEND replay_libs ${fuzz_libs_${name}})
endforeach()
list(REMOVE_DUPLICATES replay_libs)
cellguard_add_test(cellguard_fuzz_replay_tests LABEL fast SOURCES ${replay_sources}
                   LIBS ${replay_libs} cellguard_calib)
target_compile_definitions(cellguard_fuzz_replay_tests PRIVATE
                           CELLGUARD_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                           $<$<NOT:$<TARGET_EXISTS:cellguard_modbus>>:CELLGUARD_FUZZ_NO_MODBUS>)
