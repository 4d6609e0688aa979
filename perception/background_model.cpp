#include "perception/background_model.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geometry/identity.hpp"
#include "perception/octomap_file.hpp"

namespace cellguard::perception {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

struct BackgroundModel::Tree {
  explicit Tree(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
};

BackgroundModel::BackgroundModel(const geometry::WorkspaceGrid& grid, double table_height,
                                 double max_height)
    : grid_(grid),
      z_lo_(table_height - kBelowTableMargin),
      z_hi_(table_height + max_height),
      tree_(std::make_unique<Tree>(grid.cellSize())),
      heights_(static_cast<size_t>(grid.size()), kNaN),
      observed_(static_cast<size_t>(grid.size()), 1) {}

BackgroundModel::~BackgroundModel() = default;
BackgroundModel::BackgroundModel(BackgroundModel&&) noexcept = default;
BackgroundModel& BackgroundModel::operator=(BackgroundModel&&) noexcept = default;

BackgroundModel BackgroundModel::fromHeights(const geometry::WorkspaceGrid& grid,
                                             double table_height, double max_height,
                                             const std::vector<float>& heights,
                                             const std::vector<std::uint8_t>& observed) {
  const size_t cells = static_cast<size_t>(grid.size());
  if (heights.size() != cells || !(observed.empty() || observed.size() == cells)) {
    throw std::invalid_argument("BackgroundModel::fromHeights: one height (and flag) per cell");
  }
  BackgroundModel model(grid, table_height, max_height);
  for (size_t c = 0; c < cells; ++c) {
    model.writeColumn(static_cast<int>(c), heights[c], observed.empty() || observed[c] != 0);
  }
  model.heights_ = model.renderAll(&model.observed_);
  return model;
}

namespace {

// The line after the .bt header that carries the identity; OctoMap skips '#' lines when it
// reads the header, so octovis and other OctoMap tools still read the file.
const std::string kIdentityLine = "# cellguard identity: ";

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the background file");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string identityIn(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // OctoMap's header
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
    if (line.rfind(kIdentityLine, 0) == 0) return line.substr(kIdentityLine.size());
  }
  return {};
}

}  // namespace

std::string BackgroundModel::savedIdentity(const std::filesystem::path& path) {
  return identityIn(readAll(path));
}

BackgroundModel BackgroundModel::load(const std::filesystem::path& path,
                                      const geometry::WorkspaceGrid& grid, double table_height,
                                      double max_height, const std::string& identity) {
  const std::string bytes = readAll(path);
  // OctoMap's reader trusts its input (a truncated file can make it build billions of nodes):
  // the file is checked first, and OctoMap reads only the checked bytes.
  OctomapFileInfo info;
  const std::string why = checkOctomapFile(bytes, info);
  if (!why.empty()) {
    throw std::runtime_error(path.string() + ": not a readable OctoMap .bt file: " + why);
  }
  const std::string saved = identityIn(bytes);
  if (saved.empty()) {
    throw std::runtime_error(path.string() +
                             ": the background carries no cell identity (it was not saved by "
                             "cellguard's monitor, or by an older one): learn it again");
  }
  if (saved != identity) {
    throw std::runtime_error(path.string() + ": the background was learnt for another cell: " +
                             geometry::identityDifference(saved, identity) +
                             " differ (file: " + saved + ", this cell: " + identity +
                             "); learn it again for this cell");
  }
  if (std::abs(info.resolution - grid.cellSize()) > 1e-9) {
    throw std::runtime_error(path.string() + ": resolution " + std::to_string(info.resolution) +
                             " m differs from the grid's cell size " +
                             std::to_string(grid.cellSize()) + " m");
  }
  BackgroundModel model(grid, table_height, max_height);
  std::istringstream data(bytes);
  if (!model.tree_->tree.readBinary(data)) {
    throw std::runtime_error(path.string() + ": not a readable OctoMap .bt file");
  }
  model.heights_ = model.renderAll(&model.observed_);
  return model;
}

void BackgroundModel::save(const std::filesystem::path& path, const std::string& identity) const {
  std::ostringstream tree;
  if (!tree_->tree.writeBinaryConst(tree))
    throw std::runtime_error(path.string() + ": cannot write the OctoMap background");
  std::string text = tree.str();
  const auto eol = text.find('\n');
  if (eol == std::string::npos) throw std::runtime_error("OctoMap wrote no header");
  text.insert(eol + 1, kIdentityLine + identity + "\n");
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(path.string() + ": cannot write the background");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error(path.string() + ": cannot write the background: " + ec.message());
}

void BackgroundModel::writeColumn(int cell, float height, bool measured) {
  octomap::OcTree& tree = tree_->tree;
  const Eigen::Vector2d xy = grid_.center(grid_.cellAt(cell));
  const double res = tree.getResolution();
  const float free_log = tree.getClampingThresMinLog();
  std::vector<octomap::OcTreeKey> occupied;
  const octomap::point3d lo(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                            static_cast<float>(z_lo_));
  const octomap::point3d hi(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                            static_cast<float>(z_hi_));
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    // A pruned leaf spans several voxels: free each voxel of this column inside it.
    const double half = 0.5 * it.getSize();
    for (double z = it.getZ() - half + 0.5 * res; z < it.getZ() + half; z += res) {
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(xy.x(), xy.y(), z, key)) occupied.push_back(key);
    }
  }
  for (const auto& key : occupied) tree.setNodeValue(key, free_log);
  octomap::OcTreeKey key;
  if (!std::isnan(height) && tree.coordToKeyChecked(xy.x(), xy.y(), height, key)) {
    tree.setNodeValue(key, tree.getClampingThresMaxLog());
    if (!measured && tree.coordToKeyChecked(xy.x(), xy.y(), markerZ(), key)) {
      tree.setNodeValue(key, tree.getClampingThresMaxLog());
    }
  }
  ++column_writes_;
}

float BackgroundModel::renderColumn(int cell) const {
  const octomap::OcTree& tree = tree_->tree;
  const Eigen::Vector2d xy = grid_.center(grid_.cellAt(cell));
  const octomap::point3d lo(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                            static_cast<float>(z_lo_));
  const octomap::point3d hi(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                            static_cast<float>(z_hi_));
  const double res = tree.getResolution();
  float best = kNaN;
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const float top = static_cast<float>(it.getZ() + 0.5 * it.getSize() - 0.5 * res);
    if (std::isnan(best) || top > best) best = top;
  }
  return best;
}

void BackgroundModel::acceptColumns(const std::vector<int>& cells,
                                    const std::vector<float>& heights) {
  if (cells.size() != heights.size()) {
    throw std::invalid_argument("acceptColumns: cells and heights differ in size");
  }
  for (size_t i = 0; i < cells.size(); ++i) writeColumn(cells[i], heights[i]);
  for (const int c : cells) {
    heights_[static_cast<size_t>(c)] = renderColumn(c);
    observed_[static_cast<size_t>(c)] = 1;
  }
}

double BackgroundModel::markerZ() const { return z_lo_ + 0.5 * tree_->tree.getResolution(); }

std::vector<float> BackgroundModel::renderAll(std::vector<std::uint8_t>* observed) const {
  std::vector<float> out(static_cast<size_t>(grid_.size()), kNaN);
  std::vector<std::uint8_t> marker(out.size(), 0);
  const octomap::OcTree& tree = tree_->tree;
  const double res = tree.getResolution();
  const double z_m = markerZ(), eps = 0.25 * res;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = 0.5 * it.getSize();
    const double z_top = it.getZ() + half - 0.5 * res, z_bottom = it.getZ() - half + 0.5 * res;
    if (z_top < z_lo_ || it.getZ() - half > z_hi_) continue;
    const bool has_marker = z_bottom <= z_m + eps && z_m <= z_top + eps;
    // Cells whose centres lie inside the leaf's footprint.
    const Eigen::Vector2d lo = grid_.toGrid(it.getX() - half, it.getY() - half);
    const Eigen::Vector2d hi = grid_.toGrid(it.getX() + half, it.getY() + half);
    const int ix0 = std::max(0, static_cast<int>(std::ceil(lo.x() - 0.5)));
    const int iy0 = std::max(0, static_cast<int>(std::ceil(lo.y() - 0.5)));
    const int ix1 = std::min(grid_.width() - 1, static_cast<int>(std::ceil(hi.x() - 0.5)) - 1);
    const int iy1 = std::min(grid_.height() - 1, static_cast<int>(std::ceil(hi.y() - 0.5)) - 1);
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        const size_t c = static_cast<size_t>(grid_.index({ix, iy}));
        marker[c] |= has_marker ? 1 : 0;
        float& h = out[c];
        if (std::isnan(h) || z_top > h) h = static_cast<float>(z_top);
      }
    }
  }
  if (observed) {
    observed->assign(out.size(), 1);
    // A marker under a higher surface flags an assumed column; alone, it is a measured surface
    // at the bottom of the column.
    for (size_t c = 0; c < out.size(); ++c)
      (*observed)[c] = marker[c] && out[c] > z_m + eps ? 0 : 1;
  }
  return out;
}

BackgroundBuilder::BackgroundBuilder(int cells, const BackgroundConfig& config, double table_height)
    : cells_(cells),
      config_(config),
      table_height_(static_cast<float>(table_height)),
      hidden_(static_cast<size_t>(cells), 0) {
  samples_.reserve(static_cast<size_t>(cells) * static_cast<size_t>(std::max(1, config.frames)));
}

void BackgroundBuilder::add(const std::vector<float>& heights,
                            const std::vector<std::uint8_t>& hidden) {
  if (complete()) return;
  const size_t offset = static_cast<size_t>(frames_) * static_cast<size_t>(cells_);
  samples_.resize(offset + static_cast<size_t>(cells_));
  std::copy(heights.begin(), heights.begin() + cells_,
            samples_.begin() + static_cast<long>(offset));
  for (size_t c = 0; c < hidden.size() && c < hidden_.size(); ++c) hidden_[c] += hidden[c] ? 1 : 0;
  ++frames_;
}

void BackgroundBuilder::reset() {
  frames_ = 0;
  samples_.clear();
  std::fill(hidden_.begin(), hidden_.end(), 0);
}

void BackgroundBuilder::seenHeights(int c, std::vector<float>& column) const {
  column.clear();
  const float under = table_height_ - static_cast<float>(kUnderSurfaceDepth);
  int top = 0;
  for (int f = 0; f < frames_; ++f) {
    const float h =
        samples_[static_cast<size_t>(f) * static_cast<size_t>(cells_) + static_cast<size_t>(c)];
    if (std::isnan(h)) continue;
    column.push_back(h);
    top += h >= under ? 1 : 0;
  }
  // A surface at the table plane or above, seen in more than a stray frame or two, cannot be
  // seen lower than it is: readings far below the plane in the other frames are views under
  // it (a camera looking from the side, past the table's edge, under its top), not the cell's
  // surface. They count as unseen.
  const int n = static_cast<int>(column.size());
  if (top == n || 10 * top < n) return;
  column.erase(std::remove_if(column.begin(), column.end(), [under](float h) { return h < under; }),
               column.end());
}

std::vector<std::uint8_t> BackgroundBuilder::unstable(float threshold) const {
  std::vector<std::uint8_t> out(static_cast<size_t>(cells_), 0);
  std::vector<float> column;
  column.reserve(static_cast<size_t>(frames_));
  for (int c = 0; c < cells_; ++c) {
    seenHeights(c, column);
    if (column.size() < 2) continue;
    std::sort(column.begin(), column.end());
    const size_t lo = column.size() / 10, hi = column.size() - 1 - column.size() / 10;
    out[static_cast<size_t>(c)] = column[hi] - column[lo] >= threshold ? 1 : 0;
  }
  return out;
}

int BackgroundBuilder::neededFrames() const {
  return std::max(1, static_cast<int>(std::ceil(config_.min_valid_share * std::max(1, frames_))));
}

int BackgroundBuilder::seen(int c, std::vector<float>& column) const {
  seenHeights(c, column);
  return static_cast<int>(column.size());
}

std::vector<std::uint8_t> BackgroundBuilder::observed() const {
  std::vector<std::uint8_t> out(static_cast<size_t>(cells_), 0);
  const int needed = neededFrames();
  std::vector<float> column;
  for (int c = 0; c < cells_; ++c) out[static_cast<size_t>(c)] = seen(c, column) >= needed ? 1 : 0;
  return out;
}

std::vector<std::uint8_t> BackgroundBuilder::robotHidden() const {
  std::vector<std::uint8_t> out(static_cast<size_t>(cells_), 0);
  const int needed = neededFrames();
  std::vector<float> column;
  for (int c = 0; c < cells_; ++c) {
    const int seen_frames = seen(c, column);
    const int hidden = hidden_[static_cast<size_t>(c)];
    out[static_cast<size_t>(c)] =
        seen_frames < needed && hidden > 0 && 2 * hidden >= frames_ - seen_frames ? 1 : 0;
  }
  return out;
}

std::vector<float> BackgroundBuilder::heights() const {
  std::vector<float> out(static_cast<size_t>(cells_), table_height_);
  const int needed = neededFrames();
  std::vector<float> column;
  column.reserve(static_cast<size_t>(frames_));
  for (int c = 0; c < cells_; ++c) {
    seenHeights(c, column);
    if (static_cast<int>(column.size()) < needed) continue;
    auto mid = column.begin() + static_cast<long>(column.size() / 2);
    std::nth_element(column.begin(), mid, column.end());
    out[static_cast<size_t>(c)] = *mid;
  }
  return out;
}

}  // namespace cellguard::perception
