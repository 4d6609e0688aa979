#include "app/ui/web/web_auth.hpp"

#include <fstream>
#include <stdexcept>

namespace cellguard::ui::web {

std::string randomToken() {
  std::ifstream in("/dev/urandom", std::ios::binary);
  unsigned char bytes[16];
  if (!in.read(reinterpret_cast<char*>(bytes), sizeof(bytes))) {
    throw std::runtime_error("cannot read /dev/urandom for the dashboard's access token");
  }
  static const char kHex[] = "0123456789abcdef";
  std::string token;
  for (unsigned char b : bytes) {
    token += kHex[b >> 4];
    token += kHex[b & 15];
  }
  return token;
}

std::string readTokenFile(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) {
    throw std::runtime_error("cannot read the token file " + path);
  }
  const auto first = line.find_first_not_of(" \t\r\n");
  const auto last = line.find_last_not_of(" \t\r\n");
  const std::string token = first == std::string::npos ? "" : line.substr(first, last - first + 1);
  if (token.size() < 16) {
    throw std::runtime_error("the token in " + path + " is shorter than 16 characters");
  }
  return token;
}

bool constantTimeEqual(std::string_view a, std::string_view b) {
  // Every byte of the longer string is visited, so the time tells only the lengths.
  const std::size_t n = a.size() > b.size() ? a.size() : b.size();
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned>(x ^ y);
  }
  return diff == 0;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The value of `name` in a list "a=1<sep>b=2" (a query or a Cookie header); empty if absent.
std::string_view listValue(std::string_view list, std::string_view name, char sep) {
  while (!list.empty()) {
    const auto end = list.find(sep);
    const std::string_view item = trim(list.substr(0, end));
    const auto eq = item.find('=');
    if (eq != std::string_view::npos && item.substr(0, eq) == name) return item.substr(eq + 1);
    if (end == std::string_view::npos) break;
    list.remove_prefix(end + 1);
  }
  return {};
}

}  // namespace

std::string_view targetPath(std::string_view target) { return target.substr(0, target.find('?')); }

Presented presentedToken(std::string_view authorization, std::string_view target,
                         std::string_view cookie) {
  Presented p;
  authorization = trim(authorization);
  constexpr std::string_view kBearer = "Bearer ";
  if (authorization.substr(0, kBearer.size()) == kBearer) {
    p.token = std::string(trim(authorization.substr(kBearer.size())));
    p.via = Presented::Via::kBearer;
    return p;
  }
  const auto q = target.find('?');
  if (q != std::string_view::npos) {
    const std::string_view v = listValue(target.substr(q + 1), "token", '&');
    if (!v.empty()) {
      p.token = std::string(v);
      p.via = Presented::Via::kQuery;
      return p;
    }
  }
  const std::string_view c = listValue(cookie, kTokenCookie, ';');
  if (!c.empty()) {
    p.token = std::string(c);
    p.via = Presented::Via::kCookie;
  }
  return p;
}

bool originMatchesHost(std::string_view origin, std::string_view host) {
  constexpr std::string_view kHttp = "http://";
  constexpr std::string_view kHttps = "https://";
  if (origin.substr(0, kHttp.size()) == kHttp) {
    origin.remove_prefix(kHttp.size());
  } else if (origin.substr(0, kHttps.size()) == kHttps) {
    origin.remove_prefix(kHttps.size());
  } else {
    return false;
  }
  return !host.empty() && origin == host;
}

}  // namespace cellguard::ui::web
