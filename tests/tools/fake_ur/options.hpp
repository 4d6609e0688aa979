#pragma once

#include <string>

#include "app/robot/ur/rtde_protocol.hpp"

namespace cellguard::fake_ur {

/// Command line of fake_ur (see main.cpp for the usage text).
struct Options {
  int rtde_port = 30004;       ///< 0: pick a free port
  int dashboard_port = 29999;  ///< 0: pick a free port
  std::string trajectory;      ///< joints.csv to play
  std::string log;             ///< JSON-lines log of everything received
  robot::rtde::ControllerVersion version{5, 11, 0, 0};
  double rate = 0.0;                 ///< [Hz] output rate; 0: 125 for CB3 (major < 5), else 500
  double watchdog_hz = 10.0;         ///< the heartbeat must change within 1/watchdog_hz [s]
  double duration = 0.0;             ///< [s] exit after this long; 0: run until SIGTERM/SIGINT
  double protective_stop_at = -1.0;  ///< [s, trajectory time] inject a protective stop; <0 never
  int max_protocol = 2;         ///< highest RTDE protocol version accepted (1 tests the fallback)
  int halt_register = 24;       ///< input_int_register_N the URScript treats as HALT when != 0
  int heartbeat_register = 25;  ///< input_int_register_N the watchdog watches
  int permit_bit = 64;          ///< input_bit_register_N: 1 = may move
  /// The controller runs another program than cellguard's URScript (a calibration session):
  /// the trajectory plays whatever the permit, the heartbeat and the halt register say.
  bool own_program = false;
};

/// Parses argv; throws std::invalid_argument with the usage on a bad command line.
Options parseOptions(int argc, char** argv);
const char* usage();

}  // namespace cellguard::fake_ur
