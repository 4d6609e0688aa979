find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
set(projector_test_libs cellguard_ui_projector cellguard_run_sim cellguard_run cellguard_sim
                        cellguard_config cellguard_geometry opencv_core opencv_imgproc
                        opencv_imgcodecs)
file(GLOB PROJECTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM PROJECTOR_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/projector_window_test.cpp)
# Slow: the tests that run the cellguard executable or a simulation.
cellguard_add_test(cellguard_ui_projector_tests LABEL fast
                   EXCEPT ProjectorCommand.* ProjectorRoundTrip.*
                   SOURCES ${PROJECTOR_TEST_SOURCES} LIBS ${projector_test_libs})
add_dependencies(cellguard_ui_projector_tests cellguard)
target_compile_definitions(cellguard_ui_projector_tests PRIVATE
                           CELLGUARD_EXE="$<TARGET_FILE:cellguard>")

# The window under Xvfb, in a binary of its own: in the sanitizer build, Mesa's and Xlib's
# allocations that outlive glfwTerminate() are not ours, so leak checking is off for it only.
cellguard_add_test(cellguard_ui_projector_window_tests LABEL slow ASAN_OPTIONS detect_leaks=0
                   SOURCES projector_window_test.cpp LIBS ${projector_test_libs})
add_dependencies(cellguard_ui_projector_window_tests cellguard)
target_compile_definitions(cellguard_ui_projector_window_tests PRIVATE
                           CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
