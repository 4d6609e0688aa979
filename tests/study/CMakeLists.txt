# The study's runs: the simulator, the operator model and the monitor in closed loop (slow).
cellguard_add_test(cellguard_study_tests LABEL slow
  SOURCES study_run_test.cpp
  LIBS cellguard_study)
