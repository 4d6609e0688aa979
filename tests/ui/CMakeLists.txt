# The operator views: the snapshot and feed here, each view in its own folder.
cellguard_add_test(cellguard_ui_tests LABEL fast SOURCES ui_feed_test.cpp
                   LIBS cellguard_ui cellguard_config)
foreach(view projector web)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${view}/CMakeLists.txt)
    add_subdirectory(${view})
  endif()
endforeach()
