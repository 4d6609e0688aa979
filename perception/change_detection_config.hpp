#pragma once

// Change detection's configuration, plain data (cellguard_config_types):
// perception/change_detection.hpp holds the steps that use it.

namespace cellguard::perception {

/// How a change is told from sensor noise (paper, section 3.4).
struct ChangeDetectionConfig {
  double change_threshold = 0.04;   ///< τ: |I_S − I| at or above this marks a changed cell [m]
  double cluster_tolerance = 0.04;  ///< largest 3-D gap between neighbouring changed cells' points
                                    ///< that joins them into one cluster [m]
  int min_cluster_size = 15;        ///< clusters with fewer changed cells are noise [cells]
  double min_change_width = 0.03;   ///< changes that hold no square this wide are dropped [m]
                                    ///< (the flicker of single cells along an edge); 0 keeps all
};

}  // namespace cellguard::perception
