#pragma once

// A virtual button's configuration, plain data (cellguard_config_types): perception/buttons.hpp
// holds the ButtonPanel that acts on it.

#include <string>

namespace cellguard::perception {

/// What a virtual button does (paper, section 4.1).
enum class ButtonKind { kGo, kStop, kConfirm, kEnable };

/// "go", "stop", "confirm", "enable"; false when the name is not one of them.
inline bool parseButtonKind(const std::string& name, ButtonKind& kind) {
  if (name == "go") {
    kind = ButtonKind::kGo;
  } else if (name == "stop") {
    kind = ButtonKind::kStop;
  } else if (name == "confirm") {
    kind = ButtonKind::kConfirm;
  } else if (name == "enable") {
    kind = ButtonKind::kEnable;
  } else {
    return false;
  }
  return true;
}

inline const char* toString(ButtonKind kind) {
  switch (kind) {
    case ButtonKind::kGo:
      return "go";
    case ButtonKind::kStop:
      return "stop";
    case ButtonKind::kConfirm:
      return "confirm";
    case ButtonKind::kEnable:
      return "enable";
  }
  return "?";
}

/// A virtual button: a disk on the table, pressed by a hand held within a height band above
/// the surface for the debounce time.
struct ButtonConfig {
  ButtonKind kind = ButtonKind::kGo;
  double x = 0.0;                 ///< centre in the robot frame [m]
  double y = 0.0;                 ///< centre in the robot frame [m]
  double radius = 0.05;           ///< [m], > 0
  double min_height = 0.01;       ///< lowest point of a press above the table surface [m]
  double max_height = 0.20;       ///< highest point of a press above the table surface [m]
  double debounce = 0.3;          ///< how long a press must be held [s]; STOP ignores it
  double min_coverage = 0.3;      ///< share of the button's cells a press must cover, (0, 1]
  double obstruction_time = 5.0;  ///< covered longer than this [s], the button is obstructed:
                                  ///< it gives no command (an obstructed STOP is a FAULT)
};

}  // namespace cellguard::perception
