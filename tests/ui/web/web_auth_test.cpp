#include "app/ui/web/web_auth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "app/ui/web/frame_json.hpp"
#include "app/ui/web/web_server.hpp"

namespace cellguard::ui::web {
namespace {

TEST(WebAuth, RandomTokenIs128BitsOfHexAndNeverRepeats) {
  const std::string a = randomToken();
  const std::string b = randomToken();
  EXPECT_EQ(a.size(), 32u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_NE(a, b);
}

TEST(WebAuth, ConstantTimeEqual) {
  EXPECT_TRUE(constantTimeEqual("abcdef", "abcdef"));
  EXPECT_FALSE(constantTimeEqual("abcdef", "abcdeg"));
  EXPECT_FALSE(constantTimeEqual("abcdef", "abcde"));
  EXPECT_FALSE(constantTimeEqual("", "a"));
  EXPECT_TRUE(constantTimeEqual("", ""));
}

TEST(WebAuth, TokenFromHeaderQueryOrCookie) {
  Presented p = presentedToken("Bearer abc", "/", "");
  EXPECT_EQ(p.token, "abc");
  EXPECT_EQ(p.via, Presented::Via::kBearer);
  p = presentedToken("", "/ws?x=1&token=def", "");
  EXPECT_EQ(p.token, "def");
  EXPECT_EQ(p.via, Presented::Via::kQuery);
  p = presentedToken("", "/", "a=1; cellguard_token=ghi; b=2");
  EXPECT_EQ(p.token, "ghi");
  EXPECT_EQ(p.via, Presented::Via::kCookie);
  p = presentedToken("Basic xyz", "/?tok=1", "other=1");
  EXPECT_EQ(p.via, Presented::Via::kNone);
  EXPECT_EQ(targetPath("/ws?token=1"), "/ws");
}

TEST(WebAuth, OriginMustNameTheHost) {
  EXPECT_TRUE(originMatchesHost("http://127.0.0.1:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(originMatchesHost("http://evil.example", "127.0.0.1:8080"));
  EXPECT_FALSE(originMatchesHost("http://127.0.0.1:8081", "127.0.0.1:8080"));
  EXPECT_FALSE(originMatchesHost("null", "127.0.0.1:8080"));
  EXPECT_FALSE(originMatchesHost("http://127.0.0.1:8080", ""));
}

TEST(WebAuth, TokenFile) {
  const std::string path = ::testing::TempDir() + "/web_token.txt";
  std::ofstream(path) << "  0123456789abcdef0123  \nsecond line\n";
  EXPECT_EQ(readTokenFile(path), "0123456789abcdef0123");
  std::ofstream(path) << "short\n";
  EXPECT_THROW(readTokenFile(path), std::runtime_error);
  EXPECT_THROW(readTokenFile(path + ".missing"), std::runtime_error);
}

TEST(WebAuth, HttpAddressIsLoopbackUnlessGiven) {
  WebOptions o;
  parseHttpAddress("9000", o);
  EXPECT_EQ(o.address, "127.0.0.1");
  EXPECT_EQ(o.port, 9000);
  // An address given explicitly is kept as given (here another loopback address).
  parseHttpAddress("127.0.0.2:8081", o);
  EXPECT_EQ(o.address, "127.0.0.2");
  EXPECT_EQ(o.port, 8081);
  EXPECT_THROW(parseHttpAddress("localhost:80", o), std::invalid_argument);
  EXPECT_THROW(parseHttpAddress("127.0.0.1:99999", o), std::invalid_argument);
  EXPECT_THROW(parseHttpAddress("127.0.0.1:", o), std::invalid_argument);
}

TEST(FrameJson, RunLengthsStartWithZeros) {
  EXPECT_EQ(runLengths({0, 0, 1, 1, 1, 0}), (std::vector<std::uint32_t>{2, 3, 1}));
  EXPECT_EQ(runLengths({1, 1, 0}), (std::vector<std::uint32_t>{0, 2, 1}));
  EXPECT_EQ(runLengths({}), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(runLengths({0, 0}), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(runLengths({0, 5, 0}), (std::vector<std::uint32_t>{1, 1, 1}));
}

TEST(FrameJson, Base64) {
  EXPECT_EQ(base64({}), "");
  EXPECT_EQ(base64({'f'}), "Zg==");
  EXPECT_EQ(base64({'f', 'o'}), "Zm8=");
  EXPECT_EQ(base64({'f', 'o', 'o'}), "Zm9v");
  EXPECT_EQ(base64({'f', 'o', 'o', 'b', 'a', 'r'}), "Zm9vYmFy");
}

TEST(FrameJson, HeightsQuantisedFromBelowTheTable) {
  const auto q = quantiseHeights({0.5f, 0.53f, NAN, 0.0f, 9.0f}, 0.5);
  EXPECT_EQ(q[0], 20);  // the table: 0.2 m above byte 0 at 1 cm steps
  EXPECT_EQ(q[1], 23);
  EXPECT_EQ(q[2], 255);
  EXPECT_EQ(q[3], 0);
  EXPECT_EQ(q[4], 254);
}

TEST(FrameJson, FrameMessageHoldsTheMasksCoded) {
  UiFrame f;
  f.grid.width = 4;
  f.grid.height = 2;
  f.danger = {0, 1, 1, 0, 0, 0, 0, 0};
  f.robot.assign(8, 0);
  f.changes.assign(8, 0);
  f.hidden.assign(8, 0);
  f.heights.assign(8, 0.0f);
  f.state = perception::SafetyState::kRun;
  f.confirm.push_back({0, {5, 6}, true});
  const nlohmann::json j = frameMessage(f);
  EXPECT_EQ(j["state"], "RUN");
  EXPECT_EQ(j["masks"]["danger"], nlohmann::json({1, 2, 5}));
  EXPECT_EQ(j["confirm"][0]["cells"], nlohmann::json({5, 2, 1}));
  EXPECT_TRUE(j["confirm"][0]["pressed"].get<bool>());
  EXPECT_TRUE(j["min_distance"].is_null());
  EXPECT_EQ(j["heights"]["data"].get<std::string>().size(), 12u);
}

}  // namespace
}  // namespace cellguard::ui::web
