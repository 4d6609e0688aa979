#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/ui/ui_frame.hpp"

namespace cellguard::ui::web {

/// The dashboard's messages (JSON text over the WebSocket; app/ui/web/page/dashboard.js reads
/// them). Masks are run-length coded, heights quantised to one byte per cell and base64 coded,
/// so that a 160 x 160 grid costs a few tens of kB per frame.

/// Run lengths of a 0/1 mask, alternating and starting with a run of zeros (possibly 0 long):
/// {0,0,1,1,1,0} -> [2, 3, 1]. Any non-zero value counts as 1.
std::vector<std::uint32_t> runLengths(const std::vector<std::uint8_t>& mask);

/// Heights [m] as bytes: (h - table_height) in steps of kHeightStep from kHeightBelow below the
/// table, clamped to [0, 254]; 255: unseen (NaN).
inline constexpr double kHeightStep = 0.01;  ///< [m]
inline constexpr double kHeightBelow = 0.2;  ///< [m] below the table that byte 0 stands for
std::vector<std::uint8_t> quantiseHeights(const std::vector<float>& heights, double table_height);

std::string base64(const std::vector<std::uint8_t>& bytes);

/// What does not change during a connection: {"type":"cell", grid, table_height, buttons: [{name,
/// kind, x, y, radius}]}. Sent once when a client connects (and again if the grid changed).
nlohmann::json cellMessage(const UiFrame& frame);

/// The AR view's registration markers as the cell message carries them ("markers"): [{x, y, z}]
/// [m, robot frame], in their numbering's order (ui::registrationMarkers).
nlohmann::json markersJson(const std::vector<Eigen::Vector3d>& markers);

/// One snapshot without its events: {"type":"frame", seq, frame, time, state, reasons, ...,
/// masks: {danger, robot, changes, hidden: run lengths}, heights: {below, step, data},
/// clusters, confirm: [{cluster, pressed, cells: run lengths}], buttons: [{look, coverage}],
/// camera, links}.
nlohmann::json frameMessage(const UiFrame& frame);

/// One event as the page lists it: {from, to, reason, frame, time, detail}.
nlohmann::json eventJson(const perception::Event& event);

/// A link's health: {name, connected, detail, rate_hz, last_message, reconnects}.
nlohmann::json healthJson(const live::LinkHealth& health);

}  // namespace cellguard::ui::web
