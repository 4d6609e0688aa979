#include "app/dataset/pcd_header.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

namespace cellguard::dataset {
namespace {

constexpr long kMaxSide = 100000;  // [points] far above any depth camera

template <class T>
bool readAll(std::istringstream& line, std::vector<T>& out) {
  out.clear();
  for (T v; line >> v;) out.push_back(v);
  return line.eof() && !out.empty();
}

// One header line (without its keyword); returns the reason or "".
std::string keyword(const std::string& key, std::istringstream& in, PcdHeader& h,
                    std::vector<std::string>& fields, std::vector<std::string>& types,
                    std::vector<long>& sizes, std::vector<long>& counts, long& points) {
  if (key == "FIELDS") return readAll(in, fields) ? "" : "bad FIELDS";
  if (key == "TYPE") {
    if (!readAll(in, types)) return "bad TYPE";
    for (const std::string& t : types) {
      if (t != "F" && t != "I" && t != "U") return "TYPE '" + t + "' (F, I or U)";
    }
    return "";
  }
  if (key == "SIZE") {
    if (!readAll(in, sizes)) return "bad SIZE";
    for (long s : sizes) {
      if (s != 1 && s != 2 && s != 4 && s != 8) return "SIZE " + std::to_string(s);
    }
    return "";
  }
  if (key == "COUNT") {
    if (!readAll(in, counts)) return "bad COUNT";
    for (long c : counts) {
      if (c < 1 || c > 1024) return "COUNT " + std::to_string(c);
    }
    return "";
  }
  if (key == "WIDTH")
    return (in >> h.width) && h.width >= 1 && h.width <= kMaxSide ? "" : "bad WIDTH";
  if (key == "HEIGHT") {
    return (in >> h.height) && h.height >= 1 && h.height <= kMaxSide ? "" : "bad HEIGHT";
  }
  if (key == "POINTS") return (in >> points) && points >= 0 ? "" : "bad POINTS";
  if (key == "DATA") {
    in >> h.data;
    return h.data == "ascii" || h.data == "binary" || h.data == "binary_compressed"
               ? ""
               : "DATA '" + h.data + "' (ascii, binary or binary_compressed)";
  }
  if (key == "VERSION" || key == "VIEWPOINT") return "";
  return "unknown header line '" + key + "'";
}

// PCL's reader reads on past the DATA line: it skips empty lines and comments ('#') and takes a
// following line whose first word starts with a header keyword for a header line too, so a body
// that begins so is read as header (a "SIZE 1" there crashes it as one in the header does).
// Returns the reason when the body at `at` begins so, else "". (A comment changes nothing: PCL
// still reads the body from just after the DATA line.)
std::string bodyReadAsHeader(const std::string& bytes, std::size_t at) {
  static const char* const kKeywords[] = {"VERSION",   "FIELDS", "COLUMNS", "SIZE",
                                          "TYPE",      "COUNT",  "WIDTH",   "HEIGHT",
                                          "VIEWPOINT", "POINTS", "DATA"};
  while (at < bytes.size()) {
    std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) end = bytes.size();
    const std::string text = bytes.substr(at, end - at);
    at = end + 1;
    if (text.empty()) continue;  // an empty line: PCL reads the next
    std::istringstream line(text);
    std::string word;
    if (!(line >> word)) return "";  // blanks only: PCL stops there
    if (word[0] == '#') continue;    // a comment: PCL reads the next
    for (const char* k : kKeywords) {
      if (word.rfind(k, 0) == 0) {
        return "the data after DATA begins with '" + word.substr(0, std::strlen(k)) +
               "', which PCL's reader would take for a header line";
      }
    }
    return "";
  }
  return "";
}

// The body after the header: long enough for what the header declares.
std::string checkBody(const std::string& bytes, std::size_t at, const PcdHeader& h) {
  const std::uint64_t need = static_cast<std::uint64_t>(h.width) * h.height * h.point_bytes;
  const std::size_t left = bytes.size() - at;
  if (h.data == "binary" && left < need) {
    return "binary body has " + std::to_string(left) + " bytes, the header needs " +
           std::to_string(need);
  }
  if (h.data == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};  // compressed, uncompressed (little-endian, as PCL writes)
    if (left < sizeof sizes) return "binary_compressed body has no sizes";
    std::memcpy(sizes, bytes.data() + at, sizeof sizes);
    if (sizes[0] > left - sizeof sizes) return "binary_compressed body is truncated";
    if (sizes[1] != need) return "binary_compressed size differs from the header's points";
  }
  return "";
}

}  // namespace

std::string checkPcd(const std::string& bytes, PcdHeader& h) {
  h = {};
  if (bytes.empty()) return "empty file";
  std::vector<std::string> fields, types;
  std::vector<long> sizes, counts;
  long points = -1;
  std::size_t at = 0;
  while (h.data.empty()) {
    if (at >= bytes.size()) return "the header has no DATA line";
    std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) end = bytes.size();
    const std::string text = bytes.substr(at, end - at);
    at = std::min(end + 1, bytes.size());
    // PCL's reader skips an empty line but stops reading the header at one of blanks only,
    // and then reads the file with the header it has so far (found by fuzz_pcd: a SEGV).
    if (!text.empty() && text.find_first_not_of(" \t\r\v\f") == std::string::npos)
      return "a header line of blanks only, where PCL's reader stops reading the header";
    std::istringstream line(text);
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    const std::string why = keyword(key, line, h, fields, types, sizes, counts, points);
    if (!why.empty()) return why;
  }
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (fields.empty() || sizes.size() != fields.size() || counts.size() != fields.size()) {
    return "FIELDS, SIZE and COUNT differ in length";
  }
  if (types.size() != fields.size()) return "TYPE and FIELDS differ in length";
  // PCL reads a field by its TYPE and SIZE together and crashes on a float that is not 4 or 8
  // bytes long.
  for (size_t i = 0; i < types.size(); ++i) {
    if (types[i] == "F" && sizes[i] != 4 && sizes[i] != 8) {
      return "field '" + fields[i] + "' of TYPE F has SIZE " + std::to_string(sizes[i]) +
             " (4 or 8)";
    }
  }
  if (points >= 0 && points != h.width * h.height) return "POINTS is not WIDTH x HEIGHT";
  for (size_t i = 0; i < sizes.size(); ++i) h.point_bytes += sizes[i] * counts[i];
  if (std::string why = bodyReadAsHeader(bytes, at); !why.empty()) return why;
  return checkBody(bytes, at, h);
}

}  // namespace cellguard::dataset
