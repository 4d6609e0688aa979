#pragma once

#include <memory>
#include <string>

#include "app/ui/projector/projector_sink.hpp"

namespace cellguard::ui::projector {

/// True when cellguard was built with GLFW (Debian libglfw3-dev): the window output exists.
bool haveWindowOutput();

/// A full-screen window on one monitor of the X display in $DISPLAY (GLFW + OpenGL): each image
/// is uploaded as a texture and drawn over the whole framebuffer (stretched when the monitor's
/// mode differs from the projector calibration's size), then the buffers are swapped with swap
/// interval 0: the sink's clock paces it, not vsync. `monitor` is an index into GLFW's monitor
/// list ("0" = primary), a monitor name as GLFW reports it (e.g. "HDMI-1"), or "window" for an
/// ordinary window of the image's size (a desk check). GLFW runs entirely on the sink's render
/// thread (one window per process). open() throws std::runtime_error when there is no display,
/// no such monitor (naming those there are) or no GLFW in this build.
std::unique_ptr<ProjectorOutput> makeWindowOutput(const std::string& monitor, int width,
                                                  int height);

}  // namespace cellguard::ui::projector
