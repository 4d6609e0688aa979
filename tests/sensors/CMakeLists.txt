# Live camera source tests; each needs its library (optional at build time).
if(TARGET cellguard_openni2)
  # OpenNI2's drivers leak at load (tests/sanitizer/lsan.supp); the slow unwinder gives those
# reports the full stack through libOpenNI2 that the suppression needs.
cellguard_add_test(cellguard_openni2_tests LABEL fast ASAN_OPTIONS fast_unwind_on_malloc=0
                   SOURCES openni2_source_test.cpp LIBS cellguard_openni2)
endif()
