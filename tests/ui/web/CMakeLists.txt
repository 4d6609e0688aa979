# The web dashboard's server with a real Beast client on 127.0.0.1 (free ports).
# The slow-client test streams for 3 s: slow.
cellguard_add_test(cellguard_ui_web_tests LABEL fast EXCEPT WebServer.SlowClient*
  SOURCES web_auth_test.cpp web_server_test.cpp recording_test.cpp web_client.cpp
  LIBS cellguard_ui_web)
