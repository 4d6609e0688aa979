#pragma once

#include <string>
#include <string_view>

namespace cellguard::ui::web {

/// A new access token: 32 hex digits (128 bits) from /dev/urandom. Throws std::runtime_error
/// when /dev/urandom cannot be read (there is no weaker fallback).
std::string randomToken();

/// The token in `path`: its first line, surrounding white space removed. Throws
/// std::runtime_error when the file cannot be read or holds fewer than 16 characters.
std::string readTokenFile(const std::string& path);

/// Compares in time that depends only on the lengths, not on where the strings differ.
bool constantTimeEqual(std::string_view a, std::string_view b);

/// The name of the cookie that carries the token after the first load.
inline constexpr const char* kTokenCookie = "cellguard_token";

/// The token a request carries, and how. Empty when it carries none.
struct Presented {
  std::string token;
  enum class Via { kNone, kBearer, kQuery, kCookie } via = Via::kNone;
};

/// Looks for the token in the `Authorization: Bearer` header, then the `token` query parameter
/// of `target`, then the cookie header (in that order; the first found is the one used).
Presented presentedToken(std::string_view authorization, std::string_view target,
                         std::string_view cookie);

/// The target's path without its query ("/ws?token=x" -> "/ws").
std::string_view targetPath(std::string_view target);

/// True when `origin` (an Origin header, "http://host:port") names the same host and port as
/// `host` (the Host header).
bool originMatchesHost(std::string_view origin, std::string_view host);

}  // namespace cellguard::ui::web
