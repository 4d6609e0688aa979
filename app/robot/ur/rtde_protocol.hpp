#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

/// The byte layout of Universal Robots' RTDE protocol (TCP port 30004), as pure functions: no
/// sockets, no threads, no exceptions. The client (rtde_client.hpp) and the test controller
/// fake_ur both use it. Every decoder takes untrusted bytes: it never reads out of bounds and
/// reports a malformed input as an empty optional plus an error text.
///
/// Framing: each package is a 3-byte header, uint16 total size (header included) and uint8
/// type, then the payload; all numbers big-endian. Sources: UniversalRobots/
/// RTDE_Python_Client_Library rtde/rtde.py and serialize.py; UniversalRobots/
/// Universal_Robots_Client_Library src/rtde/*.
namespace cellguard::robot::rtde {

using Bytes = std::vector<std::uint8_t>;

/// Package types (ASCII codes).
enum class PackageType : std::uint8_t {
  kRequestProtocolVersion = 'V',
  kGetUrControlVersion = 'v',
  kTextMessage = 'M',
  kSetupOutputs = 'O',
  kSetupInputs = 'I',
  kStart = 'S',
  kPause = 'P',
  kDataPackage = 'U',
};
bool isKnownType(std::uint8_t type);

constexpr std::size_t kHeaderSize = 3;
constexpr std::size_t kMaxPackageSize = 65535;  ///< the uint16 size field's limit
constexpr std::size_t kMaxNamesLength = 2048;   ///< controller limit of a setup name list

/// One whole package: its type byte and the payload after the header.
struct Package {
  std::uint8_t type = 0;
  Bytes payload;
};

/// The bytes of one package: header + payload. Empty when the payload does not fit the
/// uint16 size field (more than kMaxPackageSize - 3 bytes).
Bytes encodePackage(PackageType type, const Bytes& payload);

/// Splits a byte stream (fed in arbitrary chunks) into whole packages. A size below 3, above
/// `max_size`, or an unknown type byte is a framing error: the stream cannot be resynchronised,
/// so the parser stays in error until reset(). Not thread-safe.
class StreamParser {
 public:
  enum class Status { kPackage, kNeedMore, kError };

  explicit StreamParser(std::size_t max_size = kMaxPackageSize) : max_size_(max_size) {}
  void feed(const std::uint8_t* data, std::size_t size);
  /// Extracts the next whole package into `out`. kNeedMore: wait for more bytes.
  Status next(Package& out);
  const std::string& error() const { return error_; }
  std::size_t buffered() const { return buffer_.size() - offset_; }
  void reset();

 private:
  std::size_t max_size_;
  Bytes buffer_;
  std::size_t offset_ = 0;
  std::string error_;
};

/// RTDE value types of recipes.
enum class ValueType {
  kBool,
  kUint8,
  kInt32,
  kUint32,
  kUint64,
  kDouble,
  kVector3d,
  kVector6d,
  kVector6Int32,
  kVector6Uint32,
};
/// "BOOL", "UINT8", ..., "VECTOR6UINT32": the names the controller uses.
const char* typeName(ValueType type);
std::optional<ValueType> parseTypeName(const std::string& name);
/// Bytes on the wire: 1, 1, 4, 4, 8, 8, 24, 48, 24, 24.
std::size_t typeSize(ValueType type);

/// One value; the variant index equals the ValueType's value.
using Value = std::variant<bool, std::uint8_t, std::int32_t, std::uint32_t, std::uint64_t, double,
                           std::array<double, 3>, std::array<double, 6>,
                           std::array<std::int32_t, 6>, std::array<std::uint32_t, 6>>;
inline ValueType valueType(const Value& v) { return static_cast<ValueType>(v.index()); }

/// URControl version (reply of 'v'). major < 5: CB3 (125 Hz), else e-Series (500 Hz).
struct ControllerVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
};
double maxRate(const ControllerVersion& version);  ///< [Hz]
std::string toString(const ControllerVersion& version);

/// 'O' / 'I' requests as the controller reads them.
struct SetupRequest {
  double frequency = 0.0;  ///< [Hz], outputs in protocol v2 only
  std::vector<std::string> names;
};
/// 'O' / 'I' replies: recipe id (absent for outputs in protocol v1) and one type name per
/// requested field: a ValueType name, or "NOT_FOUND" / "IN_USE".
struct SetupReply {
  std::uint8_t recipe_id = 0;
  std::vector<std::string> types;
};
/// A data package 'U': recipe id (absent for outputs in protocol v1) and the values.
struct DataPackage {
  std::uint8_t recipe_id = 0;
  std::vector<Value> values;
};
/// Text message 'M'. Protocol v1 carries level + message only.
struct TextMessage {
  std::string message;
  std::string source;
  std::uint8_t level = 0;  ///< 0 exception, 1 error, 2 warning, 3 info
};

// Requests (client -> controller).
Bytes encodeRequestProtocolVersion(std::uint16_t version);
Bytes encodeGetUrControlVersion();
/// Protocol v2 carries the output frequency; v1 does not. Empty if the names are too long.
Bytes encodeSetupOutputs(int protocol, double frequency, const std::vector<std::string>& names);
Bytes encodeSetupInputs(const std::vector<std::string>& names);
Bytes encodeStart();
Bytes encodePause();
/// An input data package: always with its recipe id.
Bytes encodeInputData(std::uint8_t recipe_id, const std::vector<Value>& values);

// Replies and stream (controller -> client).
Bytes encodeAccepted(PackageType type, bool accepted);  ///< replies to V, S, P
Bytes encodeVersionReply(const ControllerVersion& version);
Bytes encodeSetupReply(PackageType type, int protocol, const SetupReply& reply);
/// An output data package; `with_id` false for protocol v1.
Bytes encodeOutputData(bool with_id, std::uint8_t recipe_id, const std::vector<Value>& values);
Bytes encodeTextMessage(int protocol, const TextMessage& message);

// Decoders of payloads (the bytes after the header). Each returns nullopt and sets `error` on
// malformed input.
std::optional<bool> decodeAccepted(const Bytes& payload, std::string& error);
std::optional<std::uint16_t> decodeRequestProtocolVersion(const Bytes& payload, std::string& error);
std::optional<ControllerVersion> decodeVersionReply(const Bytes& payload, std::string& error);
/// `outputs`: an 'O' request (with a frequency in protocol v2); else an 'I' request.
std::optional<SetupRequest> decodeSetupRequest(bool outputs, int protocol, const Bytes& payload,
                                               std::string& error);
/// `with_id` false only for an 'O' reply in protocol v1.
std::optional<SetupReply> decodeSetupReply(bool with_id, const Bytes& payload, std::string& error);
/// Decodes values of `types` (the recipe); the payload must have exactly their size.
std::optional<DataPackage> decodeData(bool with_id, const std::vector<ValueType>& types,
                                      const Bytes& payload, std::string& error);
std::optional<TextMessage> decodeTextMessage(int protocol, const Bytes& payload,
                                             std::string& error);

/// Checks a setup reply against the requested names: one type per name, no NOT_FOUND or
/// IN_USE, every type known. On failure the error names the field, e.g.
/// "input_int_register_24: IN_USE (another RTDE client or a fieldbus owns this input)".
std::optional<std::vector<ValueType>> recipeTypes(const std::vector<std::string>& names,
                                                  const SetupReply& reply, std::string& error);

/// "a,b,c" <-> {"a","b","c"}.
std::string joinNames(const std::vector<std::string>& names);
std::vector<std::string> splitNames(const std::string& text);

}  // namespace cellguard::robot::rtde
