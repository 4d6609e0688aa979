file(GLOB LIVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
cellguard_add_test(cellguard_live_tests SOURCES ${LIVE_TEST_SOURCES} live_support.cpp
                   LIBS cellguard_live cellguard_run)
# The command-line tests run the real executable.
add_dependencies(cellguard_live_tests cellguard)
target_compile_definitions(cellguard_live_tests PRIVATE CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
