file(GLOB LIVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(LIVE_TEST_LIBS cellguard_live cellguard_run)
list(REMOVE_ITEM LIVE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ur_loop_test.cpp)
# The end-to-end UR tests need fake_ur (tests/tools), built with the UR link. Each runs the
# monitor and fake_ur in real time for 40-45 s: run alone (SERIAL), since two of them side by
# side on 2 cores fall behind real time and the scenario no longer fits its --duration.
if(TARGET cellguard_fake_ur_path)
  cellguard_add_test(cellguard_ur_loop_tests LABEL slow SERIAL SOURCES ur_loop_test.cpp
                     live_support.cpp LIBS ${LIVE_TEST_LIBS} cellguard_fake_ur_path)
  add_dependencies(cellguard_ur_loop_tests cellguard)
  target_compile_definitions(cellguard_ur_loop_tests PRIVATE
                             CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
endif()
# Slow: the live loop runs and the tests that start the executable; the inputs CSV tests are fast.
cellguard_add_test(cellguard_live_tests LABEL slow EXCEPT LiveInputs.* Recorder.* SOURCES ${LIVE_TEST_SOURCES} live_support.cpp
                   LIBS ${LIVE_TEST_LIBS})
if(TARGET cellguard_openni2)
  target_compile_definitions(cellguard_live_tests PRIVATE CELLGUARD_TEST_OPENNI2)
endif()
# The command-line tests run the real executable.
add_dependencies(cellguard_live_tests cellguard)
target_compile_definitions(cellguard_live_tests PRIVATE CELLGUARD_EXE="$<TARGET_FILE:cellguard>")

# The hour-long run (label `long`: scripts/test leaves it out unless asked, `scripts/test -L long`).
add_executable(cellguard_long_tests long/long_run_test.cpp live_support.cpp)
target_include_directories(cellguard_long_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_long_tests PRIVATE cellguard_live cellguard_test_support
                      GTest::gtest_main nlohmann_json::nlohmann_json cellguard_warnings)
add_dependencies(cellguard_long_tests cellguard)
target_compile_definitions(cellguard_long_tests PRIVATE CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
add_test(NAME LongRun.MonitorKeepsMemoryFlatAndTheEventLogComplete COMMAND cellguard_long_tests)
set_tests_properties(LongRun.MonitorKeepsMemoryFlatAndTheEventLogComplete PROPERTIES
                     LABELS long TIMEOUT 10800)
