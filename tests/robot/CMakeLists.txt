# The Universal Robots link: protocol unit tests, and the clients and the link against fake_ur
# started as a real process on 127.0.0.1 (tests/tools/fake_ur).
cellguard_add_test(cellguard_ur_tests
  SOURCES rtde_protocol_test.cpp fake_ur_process.cpp fake_ur_test.cpp rtde_client_test.cpp
          dashboard_client_test.cpp ur_link_test.cpp
  LIBS cellguard_ur cellguard_fake_ur_path nlohmann_json::nlohmann_json)
