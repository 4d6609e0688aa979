#pragma once

#include <cstdint>

namespace cellguard::perception {

/// Flags the mixed ("flying") pixels of one image row. A time-of-flight pixel that straddles a
/// depth edge reports a depth between the two surfaces; deprojected, it is a point in mid-air
/// beside the nearer object, which would read as a change (Fankhauser et al. 2015, "mixed
/// pixels"; Sarbolandi et al. 2015, "flying pixels"). A pixel is flagged when, among the two
/// pixels either side of it in its row or in its column (a 5-pixel window), there is a depth
/// more than `gap_mm` nearer and another more than `gap_mm` farther than its own: it lies
/// between two surfaces, on neither. The nearest surface at an edge (a hand, a finger, the robot
/// over the table) is never flagged: nothing is nearer than it. Windows are clipped at the image
/// border; 0 means "no depth" and is ignored.
///
/// `depth` is the whole image (row-major, width × height, mm; 32768 or more counts as no depth,
/// like 0, for the pixels around it). Writes `width` flags for row `v` into `flags` (1 = mixed).
/// gap_mm = 0 flags nothing.
void flagMixedPixels(const std::uint16_t* depth, int width, int height, int v, std::uint16_t gap_mm,
                     std::uint8_t* flags);

/// As above, but judges only the pixels u in [first, last] of row v (their windows still reach
/// outside the range, clipped to the image); the other flags of the row are set to 0.
void flagMixedPixels(const std::uint16_t* depth, int width, int height, int v, std::uint16_t gap_mm,
                     int first, int last, std::uint8_t* flags);

}  // namespace cellguard::perception
