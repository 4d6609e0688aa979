find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# Fast: the renderer, its contours, the sink and the calibration files, in memory.
cellguard_add_test(cellguard_ui_projector_tests LABEL fast
                   SOURCES projector_identity_test.cpp projector_renderer_test.cpp projector_sink_test.cpp
                           registration_markers_test.cpp
                   LIBS cellguard_ui_projector cellguard_config opencv_core opencv_imgproc
                        opencv_imgcodecs)

# Slow: the tests that run the cellguard executable, a simulation or an X server (Xvfb). In the
# sanitizer build, Mesa's and Xlib's allocations that outlive glfwTerminate() are not ours, so
# leak checking is off for this binary only.
cellguard_add_test(cellguard_ui_projector_slow_tests LABEL slow ASAN_OPTIONS detect_leaks=0
                   SOURCES projector_command_test.cpp projector_round_trip_test.cpp
                           projector_window_test.cpp
                   LIBS cellguard_ui_projector cellguard_run_sim cellguard_run cellguard_sim
                        cellguard_config cellguard_geometry opencv_core opencv_imgproc
                        opencv_imgcodecs)
add_dependencies(cellguard_ui_projector_slow_tests cellguard)
target_compile_definitions(cellguard_ui_projector_slow_tests PRIVATE
                           CELLGUARD_EXE="$<TARGET_FILE:cellguard>")
