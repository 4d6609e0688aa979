#pragma once

#include <string>

namespace cellguard::run::fmt {

/// Text for HTML or SVG element content and attribute values: & < > " ' escaped. Header-only, so
/// that pages outside the run library (the study's) use the same escaping.
inline std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace cellguard::run::fmt
