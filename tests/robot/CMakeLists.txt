# The Universal Robots link: protocol unit tests, and the clients and the link against fake_ur
# started as a real process on 127.0.0.1 (tests/tools/fake_ur).
# Slow: the tests that start fake_ur; the protocol and address parsing tests are fast.
cellguard_add_test(cellguard_ur_tests LABEL slow EXCEPT RtdeProtocol.* UrAddress.*
  SOURCES rtde_protocol_test.cpp fake_ur_process.cpp fake_ur_test.cpp rtde_client_test.cpp
          dashboard_client_test.cpp ur_link_test.cpp
  LIBS cellguard_ur cellguard_fake_ur_path nlohmann_json::nlohmann_json)

# The Modbus link against a real libmodbus client (optional at build time, see app/CMakeLists.txt).
if(TARGET cellguard_modbus)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBMODBUS_CLIENT REQUIRED IMPORTED_TARGET libmodbus)
  # In process and fast, but for the stalled-heartbeat test, which waits out the PLC timeout.
  cellguard_add_test(cellguard_modbus_tests LABEL fast EXCEPT ModbusLinkTest.StalledPlcHeartbeatHolds
    SOURCES modbus_link_test.cpp modbus_map_test.cpp
    LIBS cellguard_modbus PkgConfig::LIBMODBUS_CLIENT Threads::Threads)
endif()
