find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library keeps link time and the binary count modest.
#
#   cellguard_add_test(name LABEL fast|slow [SERIAL] [EXCEPT pattern...]
#                      [ASAN_OPTIONS options] SOURCES ... LIBS ...)
#
# Every test the binary holds gets the CTest label LABEL (docs/testing.md): `fast` for unit tests
# that run in well under a second each, `slow` for scenario runs, simulations of seconds, and
# tests that start processes (fake_ur, the cellguard executable, roscore). EXCEPT lists the
# GoogleTest filter patterns (Suite.Name, `*` allowed) of the tests that get the other label.
# The targets cellguard_tests_fast and cellguard_tests_slow build the binaries that hold tests of
# that label (scripts/test --sanitize -L fast builds only the first). ASAN_OPTIONS are added to
# scripts/test's for this binary's tests in the sanitizer build (say why where you use it).
# SERIAL makes CTest run each of the binary's tests alone (RUN_SERIAL), for tests that must
# keep real time on the 2 shared cores.
function(cellguard_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "LABEL;ASAN_OPTIONS" "SOURCES;LIBS;EXCEPT" ${ARGN})
  if(ARG_LABEL STREQUAL "fast")
    set(other slow)
  elseif(ARG_LABEL STREQUAL "slow")
    set(other fast)
  else()
    message(FATAL_ERROR "cellguard_add_test(${name}): LABEL must be fast or slow")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} cellguard_test_support GTest::gmock
                        GTest::gtest_main cellguard_warnings)
  set(env "")
  if(CELLGUARD_SANITIZE AND ARG_ASAN_OPTIONS)
    set(env ENVIRONMENT_MODIFICATION ASAN_OPTIONS=string_append::${ARG_ASAN_OPTIONS})
  endif()
  # SERIAL: the binary's tests run alone (ctest -j runs nothing beside them): real-time loops.
  if(ARG_SERIAL)
    list(APPEND env RUN_SERIAL TRUE)
  endif()
  if(ARG_EXCEPT)
    list(JOIN ARG_EXCEPT ":" except_filter)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${except_filter}"
                         PROPERTIES LABELS ${ARG_LABEL} ${env})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${except_filter}"
                         PROPERTIES LABELS ${other} ${env})
    set_property(GLOBAL APPEND PROPERTY CELLGUARD_TESTS_${other} ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL} ${env})
  endif()
  set_property(GLOBAL APPEND PROPERTY CELLGUARD_TESTS_${ARG_LABEL} ${name})
endfunction()

# The benchmark (tests/bench) stays out of the sanitizer build: it is a timing tool, PCL and
# OctoMap under ASan would take long, and its smoke test checks decisions the unit tests cover.
set(test_dirs support geometry config calib perception app run scenarios bench tools live robot
              sensors ros1 ros2 ui browser fuzz study)
if(CELLGUARD_SANITIZE)
  list(REMOVE_ITEM test_dirs bench)
endif()
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

foreach(label fast slow)
  get_property(binaries GLOBAL PROPERTY CELLGUARD_TESTS_${label})
  add_custom_target(cellguard_tests_${label})
  if(binaries)
    add_dependencies(cellguard_tests_${label} ${binaries})
  endif()
endforeach()
