configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)

add_subdirectory(dataset)

# The workcell simulator (docs/simulator.md).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_library(cellguard_sim
  sim/scene.cpp
  sim/stl.cpp
  sim/robot_meshes.cpp
  sim/renderer.cpp
  sim/depth_noise.cpp
  sim/fast_random.cpp
  sim/ik.cpp
  sim/robot_motion.cpp
  sim/person.cpp
  sim/person_script.cpp
  sim/truth.cpp
  sim/truth_csv.cpp
  sim/scripted_trajectory.cpp
  sim/simulator.cpp
  sim/simulator_render.cpp
  sim/standin_controller.cpp
  sim/safety_chain.cpp
  sim/sim_dataset_writer.cpp
  sim/ir_image.cpp
  sim/projector_light.cpp
)
target_include_directories(cellguard_sim PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${OpenCV_INCLUDE_DIRS}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cellguard_sim PUBLIC cellguard_dataset cellguard_config cellguard_geometry cellguard_perception
                      PRIVATE opencv_core opencv_imgcodecs cellguard_warnings)

add_subdirectory(ui)
add_subdirectory(coverage)
add_subdirectory(run)
add_subdirectory(study)

add_executable(cellguard
  main.cpp
  cmd_config.cpp
  cmd_simulate.cpp
  cmd_calibrate.cpp
  calibrate/intrinsics_cmd.cpp
  calibrate/extrinsics_cmd.cpp
  calibrate/projector_cmd.cpp
  calibrate/check_cmd.cpp
  calibrate/cameras_cmd.cpp
  calibrate/wizard_cmd.cpp
  calibrate/live_capture.cpp
  calibrate/board_capture.cpp
  calibrate/source_wizard.cpp
  calibrate/wizard_session.cpp
  calibrate/wizard_feed.cpp
  calibrate/wizard_projector.cpp
  calibrate/projected_pattern.cpp
  calibrate/capture_preview.cpp
  cmd_process.cpp
  cmd_demo.cpp
  cmd_evaluate.cpp
  cmd_monitor.cpp
  cmd_study.cpp
  live/factory.cpp
)
target_include_directories(cellguard PRIVATE ${PROJECT_SOURCE_DIR} ${CLI11_INCLUDE_DIR}
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cellguard PRIVATE cellguard_coverage cellguard_study cellguard_ui_web cellguard_live cellguard_run cellguard_run_sim cellguard_sim cellguard_config cellguard_geometry cellguard_perception
                      cellguard_calib cellguard_ui_projector opencv_highgui opencv_videoio spdlog::spdlog cellguard_warnings)
# The executable sits at the top of the build tree: build/cellguard.
set_target_properties(cellguard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The live app's sources and robot links (docs/live.md, docs/integration.md); each folder is
# optional so that a build without a library (libmodbus, roscpp, Cyclone DDS, OpenNI2) still has the rest.
foreach(dir live robot/ur robot/modbus ros_common ros1 ros2 sensors/openni2)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The optional sources and links the monitor command can use (app/live/factory.cpp).
foreach(part ur modbus ros1 ros2 openni2)
  string(TOUPPER ${part} PART)
  if(TARGET cellguard_${part})
    target_link_libraries(cellguard PRIVATE cellguard_${part})
    target_compile_definitions(cellguard PRIVATE CELLGUARD_HAVE_${PART})
  else()
    message(STATUS "cellguard: built without ${part} support")
  endif()
endforeach()
