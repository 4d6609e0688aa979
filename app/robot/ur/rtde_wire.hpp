#pragma once

// Private to cellguard_ur: the RTDE wire format's building blocks (big-endian numbers, the typed
// values of data packages), shared by the framing code (rtde_wire.cpp) and the package
// encoders and decoders (rtde_packages.cpp). The public interface is rtde_protocol.hpp.

#include <cstring>
#include <optional>
#include <string>

#include "app/robot/ur/rtde_protocol.hpp"

namespace cellguard::robot::rtde::wire {

/// Appends big-endian numbers.
class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { uint(v, 2); }
  void u32(std::uint32_t v) { uint(v, 4); }
  void u64(std::uint64_t v) { uint(v, 8); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void text(const std::string& s) { out_.insert(out_.end(), s.begin(), s.end()); }
  Bytes take() { return std::move(out_); }

 private:
  void uint(std::uint64_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  Bytes out_;
};

/// Reads big-endian numbers; reading past the end yields 0 and clears ok().
class Reader {
 public:
  explicit Reader(const Bytes& b) : b_(b) {}
  bool ok() const { return ok_; }
  std::size_t left() const { return b_.size() - pos_; }
  std::uint8_t u8() { return static_cast<std::uint8_t>(uint(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(uint(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(uint(4)); }
  std::uint64_t u64() { return uint(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string text(std::size_t n) {
    if (n > left()) {
      ok_ = false;
      pos_ = b_.size();
      return {};
    }
    std::string s(b_.begin() + static_cast<std::ptrdiff_t>(pos_),
                  b_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
    pos_ += n;
    return s;
  }
  std::string rest() { return text(left()); }

 private:
  std::uint64_t uint(int bytes) {
    if (left() < static_cast<std::size_t>(bytes)) {
      ok_ = false;
      pos_ = b_.size();
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | b_[pos_++];
    return v;
  }
  const Bytes& b_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

/// Appends `value` in its RTDE encoding (its ValueType's size, big-endian).
void writeValue(Writer& w, const Value& value);
/// Reads one value of `type`; a short payload clears r.ok().
Value readValue(Reader& r, ValueType type);

/// The package of `type` whose payload `w` holds.
inline Bytes package(PackageType type, Writer& w) { return encodePackage(type, w.take()); }

/// Sets `error` and returns no value: the decoders' failure path.
template <class T>
std::optional<T> fail(std::string& error, const std::string& why) {
  error = why;
  return std::nullopt;
}

}  // namespace cellguard::robot::rtde::wire
