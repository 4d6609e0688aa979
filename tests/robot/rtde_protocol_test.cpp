#include "app/robot/ur/rtde_protocol.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cellguard::robot::rtde {
namespace {

Package parseOne(const Bytes& bytes) {
  StreamParser parser;
  parser.feed(bytes.data(), bytes.size());
  Package p;
  EXPECT_EQ(parser.next(p), StreamParser::Status::kPackage) << parser.error();
  EXPECT_EQ(parser.buffered(), 0u);
  return p;
}

TEST(RtdeProtocol, HeaderIsBigEndianSizeWithHeaderThenType) {
  const Bytes b = encodeRequestProtocolVersion(2);
  ASSERT_EQ(b, (Bytes{0x00, 0x05, 'V', 0x00, 0x02}));
  std::string error;
  EXPECT_EQ(decodeRequestProtocolVersion(parseOne(b).payload, error), 2);
}

TEST(RtdeProtocol, EmptyRequestsAreThreeBytes) {
  EXPECT_EQ(encodeGetUrControlVersion(), (Bytes{0, 3, 'v'}));
  EXPECT_EQ(encodeStart(), (Bytes{0, 3, 'S'}));
  EXPECT_EQ(encodePause(), (Bytes{0, 3, 'P'}));
}

TEST(RtdeProtocol, VersionAndAcceptedRoundTrip) {
  std::string error;
  const auto p = parseOne(encodeVersionReply({5, 11, 3, 108}));
  ASSERT_EQ(p.type, 'v');
  const auto v = decodeVersionReply(p.payload, error);
  ASSERT_TRUE(v);
  EXPECT_EQ(toString(*v), "5.11.3.108");
  EXPECT_EQ(maxRate(*v), 500.0);
  EXPECT_EQ(maxRate({3, 15, 0, 0}), 125.0);
  EXPECT_EQ(decodeAccepted(parseOne(encodeAccepted(PackageType::kStart, true)).payload, error),
            true);
  EXPECT_EQ(decodeAccepted(parseOne(encodeAccepted(PackageType::kStart, false)).payload, error),
            false);
  EXPECT_FALSE(decodeAccepted({}, error));
  EXPECT_FALSE(decodeVersionReply(Bytes(15, 0), error));
}

TEST(RtdeProtocol, SetupOutputsCarriesFrequencyOnlyInV2) {
  std::string error;
  const std::vector<std::string> names = {"timestamp", "actual_q"};
  const auto v2 = parseOne(encodeSetupOutputs(2, 125.0, names));
  const auto r2 = decodeSetupRequest(true, 2, v2.payload, error);
  ASSERT_TRUE(r2) << error;
  EXPECT_EQ(r2->frequency, 125.0);
  EXPECT_EQ(r2->names, names);
  const auto v1 = parseOne(encodeSetupOutputs(1, 125.0, names));
  EXPECT_EQ(v1.payload.size(), std::string("timestamp,actual_q").size());
  const auto r1 = decodeSetupRequest(true, 1, v1.payload, error);
  ASSERT_TRUE(r1);
  EXPECT_EQ(r1->names, names);
  const auto in = decodeSetupRequest(false, 2, parseOne(encodeSetupInputs(names)).payload, error);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->names, names);
  EXPECT_TRUE(encodeSetupInputs({std::string(3000, 'x')}).empty());  // over the 2048 limit
}

TEST(RtdeProtocol, SetupReplyHasNoRecipeIdForV1Outputs) {
  std::string error;
  const SetupReply reply{7, {"DOUBLE", "VECTOR6D"}};
  const auto v2 = decodeSetupReply(
      true, parseOne(encodeSetupReply(PackageType::kSetupOutputs, 2, reply)).payload, error);
  ASSERT_TRUE(v2);
  EXPECT_EQ(v2->recipe_id, 7);
  EXPECT_EQ(v2->types, reply.types);
  const auto out_v1 = parseOne(encodeSetupReply(PackageType::kSetupOutputs, 1, reply));
  EXPECT_EQ(out_v1.payload.front(), 'D');
  EXPECT_EQ(decodeSetupReply(false, out_v1.payload, error)->types, reply.types);
  const auto in_v1 = parseOne(encodeSetupReply(PackageType::kSetupInputs, 1, reply));
  EXPECT_EQ(decodeSetupReply(true, in_v1.payload, error)->recipe_id, 7);
  EXPECT_FALSE(decodeSetupReply(true, {}, error));
  EXPECT_FALSE(decodeSetupReply(true, {3}, error));
}

TEST(RtdeProtocol, EveryValueTypeRoundTrips) {
  const std::vector<Value> values = {true,
                                     std::uint8_t{200},
                                     std::int32_t{-123456},
                                     std::uint32_t{4000000000u},
                                     std::uint64_t{0x0123456789abcdefull},
                                     -1.5e-3,
                                     std::array<double, 3>{1, -2, 3.25},
                                     std::array<double, 6>{0.1, 0.2, 0.3, -0.4, 0.5, 6e10},
                                     std::array<std::int32_t, 6>{-1, 2, -3, 4, -5, 6},
                                     std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, 0xffffffffu}};
  std::vector<ValueType> types;
  std::size_t size = 1;
  for (const auto& v : values) {
    types.push_back(valueType(v));
    size += typeSize(valueType(v));
    EXPECT_EQ(parseTypeName(typeName(valueType(v))), valueType(v));
  }
  EXPECT_EQ(size, 1u + 1 + 1 + 4 + 4 + 8 + 8 + 24 + 48 + 24 + 24);
  const auto p = parseOne(encodeInputData(9, values));
  EXPECT_EQ(p.payload.size(), size);
  std::string error;
  const auto d = decodeData(true, types, p.payload, error);
  ASSERT_TRUE(d) << error;
  EXPECT_EQ(d->recipe_id, 9);
  EXPECT_EQ(d->values, values);
  const auto no_id =
      decodeData(false, types, parseOne(encodeOutputData(false, 0, values)).payload, error);
  ASSERT_TRUE(no_id);
  EXPECT_EQ(no_id->values, values);
  EXPECT_FALSE(parseTypeName("FLOAT"));
}

TEST(RtdeProtocol, DataNotMatchingTheRecipeIsAnError) {
  std::string error;
  const auto p = parseOne(encodeOutputData(true, 1, {1.0, std::int32_t{7}}));
  EXPECT_FALSE(decodeData(true, {ValueType::kDouble}, p.payload, error));
  EXPECT_NE(error.find("recipe needs 9"), std::string::npos) << error;
  EXPECT_FALSE(decodeData(true, {ValueType::kDouble, ValueType::kVector6d}, p.payload, error));
  EXPECT_FALSE(decodeData(true, {ValueType::kDouble}, {}, error));
}

TEST(RtdeProtocol, TextMessagesRoundTripInBothVersions) {
  std::string error;
  const TextMessage m{"hello", "cellguard", 2};
  const auto v2 = decodeTextMessage(2, parseOne(encodeTextMessage(2, m)).payload, error);
  ASSERT_TRUE(v2) << error;
  EXPECT_EQ(v2->message, "hello");
  EXPECT_EQ(v2->source, "cellguard");
  EXPECT_EQ(v2->level, 2);
  const auto v1 = decodeTextMessage(1, parseOne(encodeTextMessage(1, m)).payload, error);
  ASSERT_TRUE(v1);
  EXPECT_EQ(v1->message, "hello");
  EXPECT_FALSE(decodeTextMessage(2, {10, 'a'}, error));  // says 10 bytes, has 1
  EXPECT_FALSE(decodeTextMessage(2, {}, error));
}

TEST(RtdeProtocol, RecipeTypesNameTheFieldAtFault) {
  std::string error;
  const std::vector<std::string> names = {"timestamp", "input_int_register_24"};
  EXPECT_TRUE(recipeTypes(names, {1, {"DOUBLE", "INT32"}}, error));
  EXPECT_FALSE(recipeTypes(names, {0, {"DOUBLE", "IN_USE"}}, error));
  EXPECT_EQ(error.rfind("input_int_register_24: IN_USE", 0), 0u) << error;
  EXPECT_FALSE(recipeTypes(names, {0, {"NOT_FOUND", "INT32"}}, error));
  EXPECT_EQ(error.rfind("timestamp: NOT_FOUND", 0), 0u) << error;
  EXPECT_FALSE(recipeTypes(names, {1, {"DOUBLE"}}, error));
  EXPECT_FALSE(recipeTypes(names, {1, {"DOUBLE", "FLOAT"}}, error));
}

TEST(RtdeProtocol, ParserTakesOneByteAtATime) {
  Bytes stream = encodeStart();
  const Bytes data = encodeOutputData(true, 3, {2.5, std::int32_t{7}});
  stream.insert(stream.end(), data.begin(), data.end());
  StreamParser parser;
  std::vector<Package> got;
  Package p;
  for (std::uint8_t byte : stream) {
    parser.feed(&byte, 1);
    while (parser.next(p) == StreamParser::Status::kPackage) got.push_back(p);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].type, 'S');
  EXPECT_TRUE(got[0].payload.empty());
  EXPECT_EQ(got[1].type, 'U');
  EXPECT_EQ(got[1].payload.size(), 1u + 8 + 4);
}

TEST(RtdeProtocol, TruncatedPackageWaitsForMore) {
  const Bytes b = encodeOutputData(true, 1, {1.0});
  StreamParser parser;
  parser.feed(b.data(), b.size() - 1);
  Package p;
  EXPECT_EQ(parser.next(p), StreamParser::Status::kNeedMore);
  parser.feed(&b.back(), 1);
  EXPECT_EQ(parser.next(p), StreamParser::Status::kPackage);
}

StreamParser::Status statusOf(const Bytes& b, std::size_t max = kMaxPackageSize) {
  StreamParser parser(max);
  parser.feed(b.data(), b.size());
  Package p;
  return parser.next(p);
}

TEST(RtdeProtocol, BadSizesAndUnknownTypesAreErrorsThatStick) {
  EXPECT_EQ(statusOf({0, 0, 'U'}), StreamParser::Status::kError);              // zero size
  EXPECT_EQ(statusOf({0, 2, 'U', 0}), StreamParser::Status::kError);           // below the header
  EXPECT_EQ(statusOf({0, 3, 'X'}), StreamParser::Status::kError);              // unknown type
  EXPECT_EQ(statusOf({0xff, 0xff, 'U'}, 4096), StreamParser::Status::kError);  // oversize
  EXPECT_EQ(statusOf({0xff, 0xff, 'U'}), StreamParser::Status::kNeedMore);     // legal, short
  StreamParser parser;
  const Bytes bad = {0, 1, 'U'};
  parser.feed(bad.data(), bad.size());
  Package p;
  EXPECT_EQ(parser.next(p), StreamParser::Status::kError);
  EXPECT_NE(parser.error().find("size 1"), std::string::npos) << parser.error();
  const Bytes good = encodeStart();
  parser.feed(good.data(), good.size());
  EXPECT_EQ(parser.next(p), StreamParser::Status::kError);
  parser.reset();
  parser.feed(good.data(), good.size());
  EXPECT_EQ(parser.next(p), StreamParser::Status::kPackage);
}

TEST(RtdeProtocol, RandomGarbageNeverCrashesAnyDecoder) {
  std::mt19937 rng(42);
  std::string error;
  const std::vector<ValueType> types = {ValueType::kDouble, ValueType::kVector6d,
                                        ValueType::kInt32};
  for (int round = 0; round < 2000; ++round) {
    Bytes junk(rng() % 80);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    if (round % 2 == 0 && junk.size() >= 3) junk[2] = "VvMOISPU"[rng() % 8];
    StreamParser parser(256);
    std::size_t at = 0;
    Package p;
    while (at < junk.size()) {
      const std::size_t n = std::min<std::size_t>(1 + rng() % 7, junk.size() - at);
      parser.feed(junk.data() + at, n);
      at += n;
      while (parser.next(p) == StreamParser::Status::kPackage) {
        ASSERT_LE(p.payload.size() + kHeaderSize, 256u);
      }
    }
    decodeData(rng() % 2 == 0, types, junk, error);
    decodeSetupReply(true, junk, error);
    decodeSetupRequest(true, 2, junk, error);
    decodeTextMessage(2, junk, error);
    decodeTextMessage(1, junk, error);
    decodeVersionReply(junk, error);
  }
}

TEST(RtdeProtocol, NamesSplitAndJoin) {
  EXPECT_EQ(splitNames("a,b,,c"), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_TRUE(splitNames("").empty());
  EXPECT_EQ(joinNames({"x", "y"}), "x,y");
}

}  // namespace
}  // namespace cellguard::robot::rtde
