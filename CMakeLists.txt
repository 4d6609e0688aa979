cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's PCL config pulls in VTK, whose MPI target needs MPI::MPI_C.
project(cellguard VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Float results must not depend on whether the target has FMA: the fused raster pass is checked
# bit for bit against the Deprojector, and both must round alike.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CELLGUARD_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(CELLGUARD_BUILD_TESTS "Build the unit and scenario tests" ON)
option(CELLGUARD_SANITIZE
       "Build everything with AddressSanitizer and UBSan, in its own folder (scripts/test --sanitize)"
       OFF)
option(CELLGUARD_FUZZ
       "Build the libFuzzer harnesses of tests/fuzz with clang, in its own folder (scripts/fuzz)"
       OFF)
set(CELLGUARD_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Third-party test data (see ../shared/data/SOURCES.md); tests that need it skip when absent")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# The sanitizers apply to every target (libraries, tests, tools, the executable), so that a bad
# access is caught whichever of our files it happens in; any report ends the process with an error
# (-fno-sanitize-recover=all), which fails its test. The benchmark stays out of this build.
if(CELLGUARD_SANITIZE)
  set(CELLGUARD_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                               -fno-omit-frame-pointer)
  add_compile_options(${CELLGUARD_SANITIZE_FLAGS})
  add_link_options(${CELLGUARD_SANITIZE_FLAGS})
endif()

# The fuzz build (scripts/fuzz, build-fuzz/): libFuzzer's coverage instrumentation with ASan and
# UBSan on every library; only the harnesses (target cellguard_fuzz) and the libraries they link
# are built there. The harness executables add -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
if(CELLGUARD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CELLGUARD_FUZZ needs clang (CC=clang-14 CXX=clang++-14, scripts/fuzz)")
  endif()
  set(CELLGUARD_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
  add_compile_options(${CELLGUARD_FUZZ_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings apply to our own targets only, through this interface target.
add_library(cellguard_warnings INTERFACE)
target_compile_options(cellguard_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor)
if(CELLGUARD_SANITIZE)
  # GCC's flow analysis under -fsanitize at -O1 reports maybe-uninitialized inside libstdc++
  # (std::regex's std::function states); GCC documents that sanitizers make it unreliable.
  # The normal build keeps the warning.
  target_compile_options(cellguard_warnings INTERFACE -Wno-maybe-uninitialized)
endif()
if(CELLGUARD_WERROR)
  target_compile_options(cellguard_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# The plain config structs that config fills and the libraries take, header-only (no classes, no
# .cpp): geometry's camera_config, grid_config, robot_config and zone_config headers, and
# perception's button_config, change_detection_config, separation_config and monitor_config
# headers (MonitorConfig, MonitorSetup). cellguard_config builds on them, not on perception.
add_library(cellguard_config_types INTERFACE)
target_include_directories(cellguard_config_types INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_config_types INTERFACE Eigen3::Eigen)

add_subdirectory(geometry)
add_subdirectory(perception)
add_subdirectory(calib)
add_subdirectory(config)
add_subdirectory(app)

if(CELLGUARD_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(CELLGUARD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
