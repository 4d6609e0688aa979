# Live camera source tests; each needs its library (optional at build time).
if(TARGET cellguard_openni2)
  cellguard_add_test(cellguard_openni2_tests LABEL fast SOURCES openni2_source_test.cpp LIBS cellguard_openni2)
endif()
