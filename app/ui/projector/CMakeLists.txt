# The projected table UI (docs/operator-ui.md): renders a UiFrame into projector pixels with the
# projector calibration, and shows it as PNGs or in a full-screen GLFW window (optional: without
# GLFW the window output is left out and cellguard says so).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET)
set(window_source window_output_none.cpp)
if(glfw3_FOUND AND TARGET OpenGL::GL)
  set(window_source window_output_glfw.cpp)
else()
  message(STATUS "cellguard: built without GLFW: no projector window (Debian libglfw3-dev)")
endif()
add_library(cellguard_ui_projector
  projector_calibration.cpp
  table_contours.cpp
  table_text.cpp
  projector_renderer.cpp
  projector_sink.cpp
  projector_options.cpp
  ${window_source}
)
target_include_directories(cellguard_ui_projector PUBLIC ${PROJECT_SOURCE_DIR} ${CLI11_INCLUDE_DIR})
target_link_libraries(cellguard_ui_projector
  PUBLIC cellguard_ui cellguard_calib cellguard_config opencv_core
  PRIVATE opencv_imgproc opencv_imgcodecs cellguard_warnings)
if(window_source STREQUAL window_output_glfw.cpp)
  target_link_libraries(cellguard_ui_projector PRIVATE glfw OpenGL::GL)
  target_compile_definitions(cellguard_ui_projector PUBLIC CELLGUARD_HAVE_GLFW)
endif()
