#include "app/robot/ur/rtde_wire.hpp"

namespace cellguard::robot::rtde {

namespace {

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

template <class T, std::size_t N, class F>
std::array<T, N> readArray(F&& read) {
  std::array<T, N> a{};
  for (auto& x : a) x = read();
  return a;
}

}  // namespace

namespace wire {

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

}  // namespace wire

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

}  // namespace cellguard::robot::rtde
