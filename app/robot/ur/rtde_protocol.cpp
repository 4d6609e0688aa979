#include "app/robot/ur/rtde_protocol.hpp"

#include <cstring>
#include <sstream>

namespace cellguard::robot::rtde {

namespace {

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

struct TypeInfo {
  ValueType type;
  const char* name;
  std::size_t size;
};
constexpr TypeInfo kTypes[] = {
    {ValueType::kBool, "BOOL", 1},
    {ValueType::kUint8, "UINT8", 1},
    {ValueType::kInt32, "INT32", 4},
    {ValueType::kUint32, "UINT32", 4},
    {ValueType::kUint64, "UINT64", 8},
    {ValueType::kDouble, "DOUBLE", 8},
    {ValueType::kVector3d, "VECTOR3D", 24},
    {ValueType::kVector6d, "VECTOR6D", 48},
    {ValueType::kVector6Int32, "VECTOR6INT32", 24},
    {ValueType::kVector6Uint32, "VECTOR6UINT32", 24},
};

void writeValue(Writer& w, const Value& value) {
  switch (valueType(value)) {
    case ValueType::kBool:
      w.u8(std::get<bool>(value) ? 1 : 0);
      break;
    case ValueType::kUint8:
      w.u8(std::get<std::uint8_t>(value));
      break;
    case ValueType::kInt32:
      w.i32(std::get<std::int32_t>(value));
      break;
    case ValueType::kUint32:
      w.u32(std::get<std::uint32_t>(value));
      break;
    case ValueType::kUint64:
      w.u64(std::get<std::uint64_t>(value));
      break;
    case ValueType::kDouble:
      w.f64(std::get<double>(value));
      break;
    case ValueType::kVector3d:
      for (double d : std::get<std::array<double, 3>>(value)) w.f64(d);
      break;
    case ValueType::kVector6d:
      for (double d : std::get<std::array<double, 6>>(value)) w.f64(d);
      break;
    case ValueType::kVector6Int32:
      for (std::int32_t i : std::get<std::array<std::int32_t, 6>>(value)) w.i32(i);
      break;
    case ValueType::kVector6Uint32:
      for (std::uint32_t u : std::get<std::array<std::uint32_t, 6>>(value)) w.u32(u);
      break;
  }
}

template <class T, std::size_t N, class F>
std::array<T, N> readArray(F&& read) {
  std::array<T, N> a{};
  for (auto& x : a) x = read();
  return a;
}

Value readValue(Reader& r, ValueType type) {
  switch (type) {
    case ValueType::kBool:
      return r.u8() != 0;
    case ValueType::kUint8:
      return r.u8();
    case ValueType::kInt32:
      return r.i32();
    case ValueType::kUint32:
      return r.u32();
    case ValueType::kUint64:
      return r.u64();
    case ValueType::kDouble:
      return r.f64();
    case ValueType::kVector3d:
      return readArray<double, 3>([&] { return r.f64(); });
    case ValueType::kVector6d:
      return readArray<double, 6>([&] { return r.f64(); });
    case ValueType::kVector6Int32:
      return readArray<std::int32_t, 6>([&] { return r.i32(); });
    case ValueType::kVector6Uint32:
      return readArray<std::uint32_t, 6>([&] { return r.u32(); });
  }
  return false;
}

Bytes package(PackageType type, Writer& w) { return encodePackage(type, w.take()); }

template <class T>
std::optional<T> fail(std::string& error, const std::string& why) {
  error = why;
  return std::nullopt;
}

}  // namespace

bool isKnownType(std::uint8_t type) {
  switch (static_cast<PackageType>(type)) {
    case PackageType::kRequestProtocolVersion:
    case PackageType::kGetUrControlVersion:
    case PackageType::kTextMessage:
    case PackageType::kSetupOutputs:
    case PackageType::kSetupInputs:
    case PackageType::kStart:
    case PackageType::kPause:
    case PackageType::kDataPackage:
      return true;
  }
  return false;
}

Bytes encodePackage(PackageType type, const Bytes& payload) {
  if (payload.size() > kMaxPackageSize - kHeaderSize) return {};
  Bytes out;
  out.reserve(kHeaderSize + payload.size());
  const std::size_t size = kHeaderSize + payload.size();
  out.push_back(static_cast<std::uint8_t>(size >> 8));
  out.push_back(static_cast<std::uint8_t>(size & 0xff));
  out.push_back(static_cast<std::uint8_t>(type));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void StreamParser::feed(const std::uint8_t* data, std::size_t size) {
  if (!error_.empty() || size == 0) return;
  // Drop consumed bytes before growing, so the buffer stays about one package long.
  if (offset_ > 0 && offset_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

StreamParser::Status StreamParser::next(Package& out) {
  if (!error_.empty()) return Status::kError;
  if (buffered() < kHeaderSize) return Status::kNeedMore;
  const std::uint8_t* p = buffer_.data() + offset_;
  const std::size_t size = (std::size_t{p[0]} << 8) | p[1];
  if (size < kHeaderSize || size > max_size_) {
    error_ =
        "RTDE package size " + std::to_string(size) + " outside 3.." + std::to_string(max_size_);
    return Status::kError;
  }
  if (!isKnownType(p[2])) {
    error_ = "RTDE package of unknown type " + std::to_string(p[2]);
    return Status::kError;
  }
  if (buffered() < size) return Status::kNeedMore;
  out.type = p[2];
  out.payload.assign(p + kHeaderSize, p + size);
  offset_ += size;
  return Status::kPackage;
}

void StreamParser::reset() {
  buffer_.clear();
  offset_ = 0;
  error_.clear();
}

const char* typeName(ValueType type) { return kTypes[static_cast<int>(type)].name; }

std::optional<ValueType> parseTypeName(const std::string& name) {
  for (const auto& t : kTypes) {
    if (name == t.name) return t.type;
  }
  return std::nullopt;
}

std::size_t typeSize(ValueType type) { return kTypes[static_cast<int>(type)].size; }

double maxRate(const ControllerVersion& version) { return version.major < 5 ? 125.0 : 500.0; }

std::string toString(const ControllerVersion& v) {
  std::ostringstream s;
  s << v.major << '.' << v.minor << '.' << v.bugfix << '.' << v.build;
  return s.str();
}

Bytes encodeRequestProtocolVersion(std::uint16_t version) {
  Writer w;
  w.u16(version);
  return package(PackageType::kRequestProtocolVersion, w);
}

Bytes encodeGetUrControlVersion() { return encodePackage(PackageType::kGetUrControlVersion, {}); }

Bytes encodeSetupOutputs(int protocol, double frequency, const std::vector<std::string>& names) {
  const std::string list = joinNames(names);
  if (list.size() > kMaxNamesLength) return {};
  Writer w;
  if (protocol >= 2) w.f64(frequency);
  w.text(list);
  return package(PackageType::kSetupOutputs, w);
}

Bytes encodeSetupInputs(const std::vector<std::string>& names) {
  const std::string list = joinNames(names);
  if (list.size() > kMaxNamesLength) return {};
  Writer w;
  w.text(list);
  return package(PackageType::kSetupInputs, w);
}

Bytes encodeStart() { return encodePackage(PackageType::kStart, {}); }
Bytes encodePause() { return encodePackage(PackageType::kPause, {}); }

Bytes encodeInputData(std::uint8_t recipe_id, const std::vector<Value>& values) {
  return encodeOutputData(true, recipe_id, values);
}

Bytes encodeAccepted(PackageType type, bool accepted) {
  Writer w;
  w.u8(accepted ? 1 : 0);
  return package(type, w);
}

Bytes encodeVersionReply(const ControllerVersion& v) {
  Writer w;
  w.u32(v.major);
  w.u32(v.minor);
  w.u32(v.bugfix);
  w.u32(v.build);
  return package(PackageType::kGetUrControlVersion, w);
}

Bytes encodeSetupReply(PackageType type, int protocol, const SetupReply& reply) {
  Writer w;
  if (type == PackageType::kSetupInputs || protocol >= 2) w.u8(reply.recipe_id);
  w.text(joinNames(reply.types));
  return package(type, w);
}

Bytes encodeOutputData(bool with_id, std::uint8_t recipe_id, const std::vector<Value>& values) {
  Writer w;
  if (with_id) w.u8(recipe_id);
  for (const auto& v : values) writeValue(w, v);
  return package(PackageType::kDataPackage, w);
}

Bytes encodeTextMessage(int protocol, const TextMessage& m) {
  Writer w;
  if (protocol < 2) {
    w.u8(m.level);
    w.text(m.message);
  } else {
    const std::string msg = m.message.substr(0, 255), src = m.source.substr(0, 255);
    w.u8(static_cast<std::uint8_t>(msg.size()));
    w.text(msg);
    w.u8(static_cast<std::uint8_t>(src.size()));
    w.text(src);
    w.u8(m.level);
  }
  return package(PackageType::kTextMessage, w);
}

std::optional<bool> decodeAccepted(const Bytes& payload, std::string& error) {
  if (payload.size() != 1) {
    return fail<bool>(error, "reply of " + std::to_string(payload.size()) + " bytes, expected 1");
  }
  return payload[0] != 0;
}

std::optional<std::uint16_t> decodeRequestProtocolVersion(const Bytes& payload,
                                                          std::string& error) {
  if (payload.size() != 2) return fail<std::uint16_t>(error, "protocol request is not 2 bytes");
  Reader r(payload);
  return r.u16();
}

std::optional<ControllerVersion> decodeVersionReply(const Bytes& payload, std::string& error) {
  if (payload.size() != 16) return fail<ControllerVersion>(error, "version reply is not 16 bytes");
  Reader r(payload);
  ControllerVersion v;
  v.major = r.u32();
  v.minor = r.u32();
  v.bugfix = r.u32();
  v.build = r.u32();
  return v;
}

std::optional<SetupRequest> decodeSetupRequest(bool outputs, int protocol, const Bytes& payload,
                                               std::string& error) {
  Reader r(payload);
  SetupRequest req;
  if (outputs && protocol >= 2) req.frequency = r.f64();
  if (!r.ok()) return fail<SetupRequest>(error, "setup request without a frequency");
  if (r.left() > kMaxNamesLength) return fail<SetupRequest>(error, "setup name list too long");
  req.names = splitNames(r.rest());
  if (req.names.empty()) return fail<SetupRequest>(error, "setup request without names");
  return req;
}

std::optional<SetupReply> decodeSetupReply(bool with_id, const Bytes& payload, std::string& error) {
  Reader r(payload);
  SetupReply reply;
  if (with_id) reply.recipe_id = r.u8();
  if (!r.ok()) return fail<SetupReply>(error, "setup reply without a recipe id");
  reply.types = splitNames(r.rest());
  if (reply.types.empty()) return fail<SetupReply>(error, "setup reply without types");
  return reply;
}

std::optional<DataPackage> decodeData(bool with_id, const std::vector<ValueType>& types,
                                      const Bytes& payload, std::string& error) {
  std::size_t expected = with_id ? 1 : 0;
  for (ValueType t : types) expected += typeSize(t);
  if (payload.size() != expected) {
    return fail<DataPackage>(error, "data package of " + std::to_string(payload.size()) +
                                        " bytes, the recipe needs " + std::to_string(expected));
  }
  Reader r(payload);
  DataPackage d;
  if (with_id) d.recipe_id = r.u8();
  d.values.reserve(types.size());
  for (ValueType t : types) d.values.push_back(readValue(r, t));
  return d;
}

std::optional<TextMessage> decodeTextMessage(int protocol, const Bytes& payload,
                                             std::string& error) {
  Reader r(payload);
  TextMessage m;
  if (protocol < 2) {
    m.level = r.u8();
    m.message = r.rest();
  } else {
    m.message = r.text(r.u8());
    m.source = r.text(r.u8());
    m.level = r.u8();
    if (r.left() != 0) return fail<TextMessage>(error, "text message with trailing bytes");
  }
  if (!r.ok()) return fail<TextMessage>(error, "truncated text message");
  return m;
}

std::optional<std::vector<ValueType>> recipeTypes(const std::vector<std::string>& names,
                                                  const SetupReply& reply, std::string& error) {
  if (reply.types.size() != names.size()) {
    return fail<std::vector<ValueType>>(
        error, "the controller answered " + std::to_string(reply.types.size()) + " types for " +
                   std::to_string(names.size()) + " fields");
  }
  std::vector<ValueType> types;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& t = reply.types[i];
    if (t == "NOT_FOUND") {
      return fail<std::vector<ValueType>>(
          error, names[i] + ": NOT_FOUND (this controller has no such field)");
    }
    if (t == "IN_USE") {
      return fail<std::vector<ValueType>>(
          error, names[i] + ": IN_USE (another RTDE client or a fieldbus owns this input)");
    }
    const auto type = parseTypeName(t);
    if (!type) return fail<std::vector<ValueType>>(error, names[i] + ": unknown type '" + t + "'");
    types.push_back(*type);
  }
  return types;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ',';
    out += n;
  }
  return out;
}

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace cellguard::robot::rtde
