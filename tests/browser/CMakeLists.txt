# The report in a real browser (issue 21): a short `cellguard demo`, its report.html opened in
# headless Chromium through playwright-core (pinned in package-lock.json). Skipped (exit 77)
# with a message when node, Chromium or node_modules is missing.
add_test(NAME ReportBrowserTest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:cellguard>
                 ${CMAKE_CURRENT_BINARY_DIR}/report_demo --duration 10)
set_tests_properties(ReportBrowserTest PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 240)
# The slow tests' binaries include the program this test runs.
set_property(GLOBAL APPEND PROPERTY CELLGUARD_TESTS_slow cellguard)

# The live web dashboard (issue 16): `cellguard monitor` on the simulated intrusions at real time
# with --http; the page sees HALT within 200 ms, sends STOP, and is refused without the token.
# Real time on the 2 shared cores: run alone.
add_test(NAME DashboardBrowserTest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:cellguard>
                 ${CMAKE_CURRENT_BINARY_DIR}/dashboard)
set_tests_properties(DashboardBrowserTest PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 120
                     RUN_SERIAL TRUE ENVIRONMENT BROWSER_TEST=dashboard_test.mjs)

# The AR view (/ar) with the npm `iwer` WebXR emulator: an immersive-ar session on a live sim:
# monitor, registration by touching the markers, the fence on Z_d's border within one cell.
add_test(NAME ArBrowserTest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:cellguard>
                 ${CMAKE_CURRENT_BINARY_DIR}/ar)
set_tests_properties(ArBrowserTest PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 120
                     RUN_SERIAL TRUE ENVIRONMENT BROWSER_TEST=ar_test.mjs)

# The projector half of the combined run (issue 16, "Done when"): DashboardBrowserTest's monitor
# also writes the projected UI's PNGs; this gtest checks them afterwards (the border where the
# calibration puts Z_d's, no red inside it, the markers). It skips, saying why, when the browser
# test skipped; run alone it runs DashboardBrowserTest first (the fixture).
add_executable(cellguard_dashboard_projector_check dashboard_projector_check.cpp)
target_include_directories(cellguard_dashboard_projector_check PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_dashboard_projector_check PRIVATE
  cellguard_ui_projector cellguard_sim cellguard_config cellguard_geometry nlohmann_json::nlohmann_json
  opencv_core opencv_imgcodecs cellguard_test_support GTest::gtest_main cellguard_warnings)
add_test(NAME DashboardProjectorPngs COMMAND cellguard_dashboard_projector_check)
set_tests_properties(DashboardProjectorPngs PROPERTIES LABELS slow TIMEOUT 120
                     FIXTURES_REQUIRED dashboard_run SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
                     ENVIRONMENT CELLGUARD_DASHBOARD_OUT=${CMAKE_CURRENT_BINARY_DIR}/dashboard)
set_tests_properties(DashboardBrowserTest PROPERTIES FIXTURES_SETUP dashboard_run)
set_property(GLOBAL APPEND PROPERTY CELLGUARD_TESTS_slow cellguard_dashboard_projector_check)
