# Robot link tests; each needs its library (optional at build time, see app/CMakeLists.txt).
if(TARGET cellguard_modbus)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBMODBUS_CLIENT REQUIRED IMPORTED_TARGET libmodbus)
  cellguard_add_test(cellguard_modbus_tests
    SOURCES modbus_link_test.cpp modbus_map_test.cpp
    LIBS cellguard_modbus PkgConfig::LIBMODBUS_CLIENT Threads::Threads)
endif()
