# The operator's views: the snapshot of what they show (ui_frame) and the feed that hands it
# from the monitor loop to each view. The views themselves (projected table UI, web dashboard)
# live in their own folders below.
add_library(cellguard_ui ui_frame.cpp ui_feed.cpp registration_markers.cpp)
target_include_directories(cellguard_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellguard_ui PUBLIC cellguard_perception cellguard_config_types
                      PRIVATE cellguard_warnings)
add_subdirectory(projector)
add_subdirectory(web)
