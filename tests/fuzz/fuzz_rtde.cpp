// Fuzzes the RTDE wire format (app/robot/ur/rtde_wire.cpp, rtde_packages.cpp): the input is a
// byte stream from the controller (or, for the request decoders, from a client), fed to the
// StreamParser in chunks as the socket delivers it; each package goes to the decoders of its
// type as RtdeClient and fake_ur call them. The decoders never throw: they answer nullopt with
// an error text, and whatever they return must be consistent with the bytes.
#include <cstdlib>

#include "app/robot/ur/rtde_protocol.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

namespace {

using namespace cellguard::robot::rtde;

// Decoded values must have the recipe's types, one each.
void checkData(const std::optional<DataPackage>& d, const std::vector<ValueType>& types) {
  if (!d) return;
  if (d->values.size() != types.size()) std::abort();
  for (size_t i = 0; i < types.size(); ++i) {
    if (valueType(d->values[i]) != types[i]) std::abort();
  }
}

void decodeReplies(const Package& p, int protocol, std::vector<ValueType>& recipe) {
  std::string why;
  switch (static_cast<PackageType>(p.type)) {
    case PackageType::kRequestProtocolVersion:
    case PackageType::kStart:
    case PackageType::kPause:
      (void)decodeAccepted(p.payload, why);
      (void)decodeRequestProtocolVersion(p.payload, why);
      break;
    case PackageType::kGetUrControlVersion:
      if (const auto v = decodeVersionReply(p.payload, why)) (void)maxRate(*v), (void)toString(*v);
      break;
    case PackageType::kTextMessage:
      (void)decodeTextMessage(protocol, p.payload, why);
      break;
    case PackageType::kSetupOutputs:
    case PackageType::kSetupInputs: {
      const bool outputs = p.type == static_cast<std::uint8_t>(PackageType::kSetupOutputs);
      (void)decodeSetupRequest(outputs, protocol, p.payload, why);
      const auto reply = decodeSetupReply(!outputs || protocol >= 2, p.payload, why);
      if (!reply) break;
      std::vector<std::string> names;
      for (size_t i = 0; i < reply->types.size(); ++i) names.push_back("f" + std::to_string(i));
      if (const auto types = recipeTypes(names, *reply, why)) recipe = *types;
      break;
    }
    case PackageType::kDataPackage:
      checkData(decodeData(protocol >= 2, recipe, p.payload, why), recipe);
      checkData(decodeData(false, recipe, p.payload, why), recipe);
      break;
  }
}

}  // namespace

CELLGUARD_FUZZ_TARGET(rtde) {
  if (size < 1) return 0;
  // First byte: the protocol version (bit 0) and the socket's chunk size (the rest).
  const int protocol = (data[0] & 1) ? 2 : 1;
  const std::size_t chunk = 1 + (data[0] >> 1);
  ++data;
  --size;
  StreamParser parser;
  std::vector<ValueType> recipe = {ValueType::kDouble, ValueType::kVector6d, ValueType::kInt32};
  Package p;
  for (std::size_t at = 0; at < size; at += chunk) {
    parser.feed(data + at, std::min(chunk, size - at));
    StreamParser::Status s;
    while ((s = parser.next(p)) == StreamParser::Status::kPackage) {
      if (!isKnownType(p.type)) std::abort();  // the parser lets only known types through
      decodeReplies(p, protocol, recipe);
    }
    if (s == StreamParser::Status::kError && parser.error().empty()) std::abort();
  }
  (void)splitNames(cellguard::fuzz::asText(data, size));
  return 0;
}
