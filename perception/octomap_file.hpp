#pragma once

#include <cstddef>
#include <string>

namespace cellguard::perception {

/// What a `.bt` file (OctoMap's binary OcTree format, octomap::AbstractOccupancyOcTree::
/// writeBinary) declares, checked before OctoMap reads it.
struct OctomapFileInfo {
  std::string id;           ///< tree type, "OcTree"
  double resolution = 0.0;  ///< [m] voxel edge
  std::size_t size = 0;     ///< nodes the header declares
  std::size_t nodes = 0;    ///< nodes the data holds
};

/// Checks the bytes of a `.bt` file the way OctoMap's reader walks them, without building the
/// tree: the header line, the `id`, `size`, `res` and `data` keywords, then the data, two bytes
/// per inner node whose 2-bit child codes say which children are leaves and which have children
/// of their own. OctoMap's reader trusts the data: past the end of a truncated file it keeps
/// expanding the last node codes it read, which for some inputs means building up to 8^16 nodes,
/// and no tree is deeper than 16 levels. Returns "" for a file OctoMap can read whole, else the
/// reason (e.g. "data ends inside node 12"). Never throws.
std::string checkOctomapFile(const std::string& bytes, OctomapFileInfo& info);

}  // namespace cellguard::perception
