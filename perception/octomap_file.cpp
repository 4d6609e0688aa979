#include "perception/octomap_file.hpp"

#include <cmath>
#include <sstream>

namespace cellguard::perception {
namespace {

constexpr const char* kHeader = "# Octomap OcTree binary file";
constexpr int kTreeDepth = 16;  // octomap::OcTree's fixed depth: leaves at depth 16

// Skips to the character after the next '\n' (or the end), as OctoMap's header reader does.
void skipLine(std::istream& s) {
  char c = 0;
  do {
    c = static_cast<char>(s.get());
  } while (s.good() && c != '\n');
}

// OctoMap's readHeader: whitespace-separated keywords until `data`; returns the reason or "".
std::string readHeader(std::istream& s, OctomapFileInfo& info) {
  bool have_size = false, have_res = false;
  std::string token;
  while (s >> token) {
    if (token == "data") {
      skipLine(s);
      if (info.id.empty()) return "the header has no id";
      if (!have_size) return "the header has no size";
      if (!have_res) return "the header has no res";
      return "";
    }
    if (token == "id") {
      s >> info.id;
    } else if (token == "size") {
      have_size = static_cast<bool>(s >> info.size);
      if (!have_size) return "size is not a count";
    } else if (token == "res") {
      have_res = static_cast<bool>(s >> info.resolution);
      if (!have_res) return "res is not a number";
    } else {
      skipLine(s);  // a comment (#) or an unknown keyword: OctoMap skips them too
    }
  }
  return "the header never reaches 'data'";
}

// Walks the nodes in OctoMap's order (a node's two code bytes, then its children with children,
// depth first); the recursion is at most kTreeDepth deep.
std::string walk(const std::string& bytes, std::size_t& at, int depth, std::size_t& nodes) {
  if (at + 2 > bytes.size()) return "the data ends inside node " + std::to_string(nodes + 1);
  const auto lo = static_cast<unsigned char>(bytes[at]);
  const auto hi = static_cast<unsigned char>(bytes[at + 1]);
  at += 2;
  ++nodes;
  const unsigned codes = lo | (hi << 8u);  // children 0..7, two bits each
  for (int child = 0; child < 8; ++child) {
    const unsigned code = (codes >> (2 * child)) & 3u;
    if (code == 0) continue;
    if (code != 3) {
      ++nodes;  // a leaf: occupied or free
      continue;
    }
    if (depth + 1 >= kTreeDepth) {
      return "node " + std::to_string(nodes) + " has children deeper than the tree's " +
             std::to_string(kTreeDepth) + " levels";
    }
  }
  for (int child = 0; child < 8; ++child) {
    if (((codes >> (2 * child)) & 3u) != 3u) continue;
    const std::string why = walk(bytes, at, depth + 1, nodes);
    if (!why.empty()) return why;
  }
  return "";
}

}  // namespace

std::string checkOctomapFile(const std::string& bytes, OctomapFileInfo& info) {
  info = {};
  std::istringstream s(bytes);
  std::string line;
  std::getline(s, line);
  if (line.compare(0, std::string(kHeader).size(), kHeader) != 0) {
    return std::string("the first line is not '") + kHeader + "'";
  }
  const std::string why = readHeader(s, info);
  if (!why.empty()) return why;
  if (info.id == "1") info.id = "OcTree";  // OctoMap's name for OcTree in old files
  if (info.id != "OcTree") return "id is '" + info.id + "', not OcTree";
  if (!std::isfinite(info.resolution) || !(info.resolution > 0)) {
    return "res " + std::to_string(info.resolution) + " is not a positive voxel size";
  }
  if (info.size == 0) return "";  // an empty tree: OctoMap reads no data
  std::size_t at = s.eof() ? bytes.size() : static_cast<std::size_t>(s.tellg());
  const std::string bad = walk(bytes, at, 0, info.nodes);
  if (!bad.empty()) return bad;
  if (info.nodes != info.size) {
    return "the data holds " + std::to_string(info.nodes) + " nodes, the header says " +
           std::to_string(info.size);
  }
  return "";
}

}  // namespace cellguard::perception
