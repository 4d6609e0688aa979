find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
file(GLOB PROJECTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# Slow: the tests that run the cellguard executable, an X server or a simulation.
cellguard_add_test(cellguard_ui_projector_tests LABEL fast EXCEPT ProjectorCommand.* ProjectorWindow.* ProjectorRoundTrip.*
                   SOURCES ${PROJECTOR_TEST_SOURCES}
                   LIBS cellguard_ui_projector cellguard_run_sim cellguard_run cellguard_sim cellguard_config cellguard_geometry opencv_core
                        opencv_imgproc opencv_imgcodecs)
add_dependencies(cellguard_ui_projector_tests cellguard)
target_compile_definitions(cellguard_ui_projector_tests PRIVATE
                           CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
