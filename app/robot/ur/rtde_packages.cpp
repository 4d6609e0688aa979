#include <sstream>

#include "app/robot/ur/rtde_wire.hpp"

// The RTDE packages: each encoder with its decoder (the client uses one side, fake_ur the other).
namespace cellguard::robot::rtde {

using wire::fail;
using wire::package;
using wire::Reader;
using wire::readValue;
using wire::Writer;
using wire::writeValue;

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
