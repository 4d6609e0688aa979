file(GLOB CONFIG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
cellguard_add_test(cellguard_config_tests LABEL fast SOURCES ${CONFIG_TEST_SOURCES} LIBS cellguard_config)
