#include "app/study/study_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cellguard::study {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string meanSd(const Summary& s, int digits) {
  if (s.n == 0) return "–";
  return fixed(s.mean, digits) + " ± " + fixed(s.sd, digits);
}

std::string interval(const Summary& s, int digits) {
  if (!std::isfinite(s.ci_low) || !std::isfinite(s.ci_high)) return "–";
  return "[" + fixed(s.ci_low, digits) + ", " + fixed(s.ci_high, digits) + "]";
}

std::string rangeText(const PaperRange& r) { return fixed(r.low, 2) + "–" + fixed(r.high, 2); }

const char* modeDescription(Mode mode) {
  switch (mode) {
    case Mode::kFenced:
      return "the paper's baseline: the operator stays 4 m away while the robot moves and holds "
             "a dead man's switch; Task 4 is done by hand after the robot brings the shaft";
    case Mode::kShared:
      return "cellguard's monitor in the loop: the operator works beside the moving robot, which "
             "halts when the monitor sees someone in the danger zone";
    case Mode::kSharedIdeal:
      return "the same shared workspace with a perfect monitor (the simulator's ground truth), "
             "the best the shared cell could do";
  }
  return "";
}

std::string seedList(const std::vector<int>& seeds) {
  std::string out;
  for (size_t k = 0; k < seeds.size(); ++k) out += (k ? ", " : "") + std::to_string(seeds[k]);
  return out.empty() ? "none" : out;
}

namespace {

size_t codePoints(const std::string& s) {
  return static_cast<size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string row(const std::vector<std::string>& cells, const std::vector<size_t>& widths) {
  std::string line = "|";
  for (size_t c = 0; c < widths.size(); ++c) {
    const std::string cell = c < cells.size() ? cells[c] : "";
    line += " " + cell + std::string(widths[c] - codePoints(cell), ' ') + " |";
  }
  return line + "\n";
}

}  // namespace

std::string markdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> widths(header.size(), 3);
  for (size_t c = 0; c < header.size(); ++c) widths[c] = std::max(widths[c], codePoints(header[c]));
  for (const auto& r : rows) {
    for (size_t c = 0; c < r.size() && c < widths.size(); ++c) {
      widths[c] = std::max(widths[c], codePoints(r[c]));
    }
  }
  std::string out = row(header, widths) + "|";
  for (size_t w : widths) out += std::string(w + 2, '-') + "|";
  out += "\n";
  for (const auto& r : rows) out += row(r, widths);
  return out;
}

}  // namespace cellguard::study
