// fake_ur's own contract, as the link's tests and the end-to-end tests rely on it.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/robot/ur/rtde_protocol.hpp"
#include "app/robot/ur/tcp_socket.hpp"
#include "tests/robot/fake_ur_process.hpp"

namespace cellguard::robot {
namespace {

using test::FakeUr;
using test::TempDir;
using Json = nlohmann::json;

/// Sends one request on a raw socket and returns the reply package of `type`.
rtde::Package ask(const Socket& s, const rtde::Bytes& request, rtde::PackageType type) {
  EXPECT_TRUE(writeAll(s.fd(), request.data(), request.size(), 1.0));
  rtde::StreamParser parser;
  rtde::Package p;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < end) {
    while (parser.next(p) == rtde::StreamParser::Status::kPackage) {
      if (p.type == static_cast<std::uint8_t>(type)) return p;
    }
    std::uint8_t buf[1024];
    if (waitReadable(s.fd(), 0.1) <= 0) continue;
    const long n = readSome(s.fd(), buf, sizeof buf);
    if (n <= 0 && n != -2) break;
    if (n > 0) parser.feed(buf, static_cast<std::size_t>(n));
  }
  ADD_FAILURE() << "no reply of type " << static_cast<char>(type);
  return {};
}

TEST(FakeUr, AnswersNotFoundForUnknownOutputs) {
  TempDir dir;
  FakeUr ur(dir.path());
  Socket s = connectTcp("127.0.0.1", ur.rtdePort(), 1.0);
  std::string error;
  const auto ok =
      ask(s, rtde::encodeRequestProtocolVersion(2), rtde::PackageType::kRequestProtocolVersion);
  EXPECT_EQ(rtde::decodeAccepted(ok.payload, error), true);
  const auto reply = ask(s, rtde::encodeSetupOutputs(2, 125, {"timestamp", "no_such_field"}),
                         rtde::PackageType::kSetupOutputs);
  const auto setup = rtde::decodeSetupReply(true, reply.payload, error);
  ASSERT_TRUE(setup) << error;
  EXPECT_EQ(setup->types, (std::vector<std::string>{"DOUBLE", "NOT_FOUND"}));
  const auto start = ask(s, rtde::encodeStart(), rtde::PackageType::kStart);
  EXPECT_EQ(rtde::decodeAccepted(start.payload, error), false);  // no valid output recipe
}

TEST(FakeUr, GarbageDropsOnlyThatSession) {
  TempDir dir;
  FakeUr ur(dir.path());
  {
    Socket s = connectTcp("127.0.0.1", ur.rtdePort(), 1.0);
    const rtde::Bytes junk = {0, 1, 'U', 0xde, 0xad};
    writeAll(s.fd(), junk.data(), junk.size(), 1.0);
    ASSERT_FALSE(ur.waitFor([](const Json& j) { return j["kind"] == "disconnect"; }, 2).is_null());
  }
  Socket s = connectTcp("127.0.0.1", ur.rtdePort(), 1.0);
  std::string error;
  const auto ok =
      ask(s, rtde::encodeRequestProtocolVersion(2), rtde::PackageType::kRequestProtocolVersion);
  EXPECT_EQ(rtde::decodeAccepted(ok.payload, error), true);
}

TEST(FakeUr, ExitsCleanlyOnSigtermAndAfterItsDuration) {
  TempDir dir;
  FakeUr ur(dir.path());
  EXPECT_EQ(ur.terminate(), 0);
  const auto lines = ur.log();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back()["kind"], "exit");
  EXPECT_EQ(lines.back()["reason"], "signal");
  FakeUr timed(dir.path(), {"--duration", "0.3"});
  const Json exit = timed.waitFor([](const Json& j) { return j["kind"] == "exit"; }, 3);
  ASSERT_FALSE(exit.is_null());
  EXPECT_EQ(exit["reason"], "duration");
  EXPECT_NEAR(exit["t"].get<double>(), 0.3, 0.1);
}

}  // namespace
}  // namespace cellguard::robot
